#include "scenarios/params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"

namespace gyro::scenarios {

using core::ConfigError;

ParamReader::ParamReader(toml::table& table, std::string file, std::string prefix)
    : t_(table), file_(std::move(file)), prefix_(std::move(prefix)) {}

std::string ParamReader::where(const std::string& key) const {
  std::string w = file_;
  if (const toml::node* n = t_.get(key); n && n->source().begin.line > 0)
    w += core::fmt(":{}", n->source().begin.line);
  return w + ": key '" + prefix_ + key + "'";
}

void ParamReader::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(where(key) + " " + what);
}

double ParamReader::number(const std::string& key, double fallback, double min, double max) {
  seen_.insert(key);
  const toml::node* n = t_.get(key);
  if (!n) {
    t_.insert_or_assign(key, fallback);
    return fallback;
  }
  std::optional<double> v = n->value<double>();
  if (!v || !(n->is_floating_point() || n->is_integer())) fail(key, "must be a number");
  if (!std::isfinite(*v) || *v < min || *v > max)
    fail(key, core::fmt("= {}; allowed: {} … {}", *v, min, max));
  return *v;
}

int ParamReader::integer(const std::string& key, int fallback, int min, int max) {
  seen_.insert(key);
  const toml::node* n = t_.get(key);
  if (!n) {
    t_.insert_or_assign(key, fallback);
    return fallback;
  }
  if (!n->is_integer()) fail(key, "must be an integer");
  const auto v = *n->value<std::int64_t>();
  if (v < min || v > max) fail(key, core::fmt("= {}; allowed: {} … {}", v, min, max));
  return int(v);
}

bool ParamReader::boolean(const std::string& key, bool fallback) {
  seen_.insert(key);
  const toml::node* n = t_.get(key);
  if (!n) {
    t_.insert_or_assign(key, fallback);
    return fallback;
  }
  if (!n->is_boolean()) fail(key, "must be true or false");
  return *n->value<bool>();
}

std::string ParamReader::choice(const std::string& key, const std::string& fallback,
                                std::initializer_list<const char*> allowed) {
  seen_.insert(key);
  const toml::node* n = t_.get(key);
  std::string v = fallback;
  if (!n) {
    t_.insert_or_assign(key, fallback);
  } else {
    if (!n->is_string()) fail(key, "must be a string");
    v = *n->value<std::string>();
  }
  std::string list;
  for (const char* a : allowed) {
    if (v == a) return v;
    list += (list.empty() ? "" : ", ") + std::string("\"") + a + "\"";
  }
  fail(key, "= \"" + v + "\"; allowed: " + list);
}

std::string ParamReader::text(const std::string& key, const std::string& fallback) {
  seen_.insert(key);
  const toml::node* n = t_.get(key);
  if (!n) {
    t_.insert_or_assign(key, fallback);
    return fallback;
  }
  if (!n->is_string()) fail(key, "must be a string");
  return *n->value<std::string>();
}

std::vector<std::string> ParamReader::strings(const std::string& key, std::vector<std::string> fallback) {
  seen_.insert(key);
  const toml::node* n = t_.get(key);
  if (!n) {
    toml::array a;
    for (const std::string& x : fallback) a.push_back(x);
    t_.insert_or_assign(key, a);
    return fallback;
  }
  const toml::array* a = n->as_array();
  std::vector<std::string> out;
  if (!a) fail(key, "must be an array of strings");
  for (const auto& e : *a) {
    auto v = e.value<std::string>();
    if (!v) fail(key, "must be an array of strings");
    out.push_back(*v);
  }
  return out;
}

std::vector<std::string> ParamReader::choices(const std::string& key, std::vector<std::string> fallback,
                                              std::initializer_list<const char*> allowed) {
  std::vector<std::string> out = strings(key, std::move(fallback));
  std::string list;
  for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string("\"") + a + "\"";
  for (const std::string& v : out)
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* x) { return v == x; }))
      fail(key, "holds \"" + v + "\"; allowed: " + list);
  return out;
}

std::vector<double> ParamReader::numbers(const std::string& key, std::vector<double> fallback, double min,
                                         double max) {
  seen_.insert(key);
  const toml::node* n = t_.get(key);
  if (!n) {
    toml::array a;
    for (double x : fallback) a.push_back(x);
    t_.insert_or_assign(key, a);
    return fallback;
  }
  const toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of numbers");
  std::vector<double> out;
  for (const auto& e : *a) {
    auto v = e.value<double>();
    if (!v) fail(key, "must be an array of numbers");
    if (!std::isfinite(*v) || *v < min || *v > max)
      fail(key, core::fmt("holds {}; allowed: {} … {}", *v, min, max));
    out.push_back(*v);
  }
  return out;
}

std::vector<std::vector<double>> ParamReader::rows(const std::string& key, std::size_t width, double min,
                                                   double max) {
  seen_.insert(key);
  const toml::node* n = t_.get(key);
  if (!n) fail(key, core::fmt("is missing: give rows of {} numbers, [[a, b], ...]", width));
  const toml::array* a = n->as_array();
  const std::string shape = core::fmt("must be an array of rows of {} numbers, [[a, b], ...]", width);
  if (!a || a->empty()) fail(key, shape);
  std::vector<std::vector<double>> out;
  for (const auto& row : *a) {
    const toml::array* r = row.as_array();
    if (!r || r->size() != width) fail(key, shape);
    std::vector<double> values;
    for (const auto& e : *r) {
      auto v = e.value<double>();
      if (!v) fail(key, shape);
      if (!std::isfinite(*v) || *v < min || *v > max)
        fail(key, core::fmt("holds {}; allowed: {} … {}", *v, min, max));
      values.push_back(*v);
    }
    out.push_back(std::move(values));
  }
  return out;
}

std::vector<toml::table*> ParamReader::tables(const std::string& key) {
  seen_.insert(key);
  toml::node* n = t_.get(key);
  if (!n) return {};
  toml::array* a = n->as_array();
  if (!a) fail(key, "must be an array of tables ([[" + prefix_ + key + "]] sections)");
  std::vector<toml::table*> out;
  for (auto& e : *a) {
    if (!e.is_table()) fail(key, "must be an array of tables ([[" + prefix_ + key + "]] sections)");
    out.push_back(e.as_table());
  }
  return out;
}

toml::table& ParamReader::table(const std::string& key) {
  seen_.insert(key);
  toml::node* n = t_.get(key);
  if (!n) {
    t_.insert_or_assign(key, toml::table{});
    n = t_.get(key);
  }
  if (!n->is_table()) fail(key, "must be a table");
  return *n->as_table();
}

void ParamReader::finish() {
  for (const auto& [k, v] : t_) {
    const std::string key(k.str());
    if (seen_.count(key)) continue;
    std::string allowed;
    for (const auto& s : seen_) allowed += (allowed.empty() ? "" : ", ") + prefix_ + s;
    fail(key, "is not a known key; allowed here: " + allowed);
  }
}

std::string path_beside(const std::string& file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

toml::table load_toml(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError(path + (std::filesystem::exists(path, ec) ? ": not a regular file" : ": no such file") +
                      " (a TOML file was expected)");
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw ConfigError(os.str());
  }
}

toml::table parse_toml(const std::string& text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw ConfigError(os.str());
  }
}

void apply_override(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("override '" + assignment + "': expected KEY=VALUE, e.g. params.ny=64");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // a bare word is a string
  }
  toml::table* t = &root;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw ConfigError("override '" + assignment + "': empty key part");
    if (dot == std::string::npos) {
      t->insert_or_assign(part, *parsed.get("v"));
      return;
    }
    toml::node* n = t->get(part);
    if (!n) {
      t->insert_or_assign(part, toml::table{});
      n = t->get(part);
    }
    start = dot + 1;
    if (toml::array* arr = n->as_array(); arr && arr->is_array_of_tables()) {
      // an array of tables ([[events]]): the next part is the 0-based index
      const auto dot2 = key.find('.', start);
      const std::string index =
          key.substr(start, dot2 == std::string::npos ? std::string::npos : dot2 - start);
      char* end = nullptr;
      const long k = std::strtol(index.c_str(), &end, 10);
      if (index.empty() || *end != '\0' || k < 0 || std::size_t(k) >= arr->size() ||
          dot2 == std::string::npos)
        throw ConfigError(core::fmt("override '{}': '{}' holds {} tables; give {}.<0…{}>.<key>", assignment,
                                    part, arr->size(), part, arr->size() == 0 ? 0 : arr->size() - 1));
      n = arr->get(std::size_t(k));
      start = dot2 + 1;
    }
    if (!n->is_table()) throw ConfigError("override '" + assignment + "': '" + part + "' is not a table");
    t = n->as_table();
  }
}

}  // namespace gyro::scenarios
