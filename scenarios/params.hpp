#pragma once
/// scenarios/params.hpp — loud configuration (JSBSim habit): every key is checked for type and
/// range, a missing key takes a default that is recorded in the resolved scenario, and an unknown
/// key is an error that lists the keys allowed. Errors name the file, the line and the key.
#include <toml++/toml.h>

#include <initializer_list>
#include <set>
#include <string>
#include <vector>

namespace gyro::scenarios {

/// Reads one table of a scenario file. Keys are given relative to the table; `prefix` ("params.")
/// makes messages name the full key.
class ParamReader {
 public:
  ParamReader(toml::table& table, std::string file, std::string prefix);

  double number(const std::string& key, double fallback, double min, double max);
  int integer(const std::string& key, int fallback, int min, int max);
  bool boolean(const std::string& key, bool fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     std::initializer_list<const char*> allowed);
  std::string text(const std::string& key, const std::string& fallback);
  /// An array of strings.
  std::vector<std::string> strings(const std::string& key, std::vector<std::string> fallback);
  /// An array of strings, each one of `allowed`.
  std::vector<std::string> choices(const std::string& key, std::vector<std::string> fallback,
                                   std::initializer_list<const char*> allowed);
  std::vector<double> numbers(const std::string& key, std::vector<double> fallback, double min, double max);
  /// Rows of `width` numbers each ([[t, v], ...]); every number within [min, max]. Required.
  std::vector<std::vector<double>> rows(const std::string& key, std::size_t width, double min, double max);
  /// A nested table (created if missing), for a reader of its own.
  toml::table& table(const std::string& key);
  /// An array of tables ([[gear]]); empty when the key is missing.
  std::vector<toml::table*> tables(const std::string& key);
  bool has(const std::string& key) const { return t_.get(key) != nullptr; }
  bool has_table(const std::string& key) const {
    const toml::node* n = t_.get(key);
    return n && n->is_table();
  }
  const std::string& file() const { return file_; }
  const std::string& prefix() const { return prefix_; }
  /// Throws if the table holds a key nobody asked for.
  void finish();
  /// Throws ConfigError for `key` with the file, line and key in front of `why`.
  [[noreturn]] void reject(const std::string& key, const std::string& why) const { fail(key, why); }

 private:
  std::string where(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  toml::table& t_;
  std::string file_, prefix_;
  std::set<std::string> seen_;
};

/// A path written in `file` is relative to that file's folder (absolute paths stay as they are).
std::string path_beside(const std::string& file, const std::string& path);

/// Load a TOML file; parse errors become ConfigError with file:line:column.
toml::table load_toml(const std::string& path);
/// TOML text; `path` names it in errors (path:line:column: what).
toml::table parse_toml(const std::string& text, const std::string& path);
/// Apply "a.b.c=value" (value in TOML syntax; bare words are taken as strings) to a table.
void apply_override(toml::table& root, const std::string& assignment);

}  // namespace gyro::scenarios
