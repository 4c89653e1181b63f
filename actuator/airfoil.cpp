#include "actuator/airfoil.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace gyro::actuator {

namespace {
using core::kDeg;
using core::kPi;

double lerp(double a, double b, double t) { return a + (b - a) * t; }

SectionCoefficients lerp(const SectionCoefficients& a, const SectionCoefficients& b, double t) {
  return {lerp(a.cl, b.cl, t), lerp(a.cd, b.cd, t), lerp(a.cm, b.cm, t)};
}

double pg_beta(double mach) {
  const double m = std::min(std::abs(mach), 0.9);
  return std::sqrt(1.0 - m * m);
}
}  // namespace

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

double prandtl_glauert(double mach) { return 1.0 / pg_beta(mach); }

SectionCoefficients PolarTable::at(double a) const {
  a = wrap_angle(a);
  // Tables cover [−π, π]; clamp guards the end points against round-off.
  const auto it = std::upper_bound(alpha_rad.begin(), alpha_rad.end(), a);
  std::size_t hi = std::size_t(
      std::clamp<std::ptrdiff_t>(it - alpha_rad.begin(), 1, std::ptrdiff_t(alpha_rad.size()) - 1));
  const std::size_t lo = hi - 1;
  const double t = std::clamp((a - alpha_rad[lo]) / (alpha_rad[hi] - alpha_rad[lo]), 0.0, 1.0);
  return {lerp(cl[lo], cl[hi], t), lerp(cd[lo], cd[hi], t), lerp(cm[lo], cm[hi], t)};
}

AirfoilTable::AirfoilTable(std::string name, std::vector<PolarTable> tables)
    : name_(std::move(name)), tables_(std::move(tables)) {
  if (tables_.empty()) throw core::ConfigError("airfoil '" + name_ + "': no tables");
  std::map<double, std::vector<const PolarTable*>> by_mach;
  for (const auto& t : tables_) {
    if (t.reynolds <= 0) throw core::ConfigError("airfoil '" + name_ + "': Reynolds number must be > 0");
    by_mach[t.mach].push_back(&t);
  }
  for (auto& [mach, list] : by_mach) {
    std::sort(list.begin(), list.end(), [](auto* a, auto* b) { return a->reynolds < b->reynolds; });
    for (std::size_t i = 1; i < list.size(); ++i)
      if (list[i]->reynolds == list[i - 1]->reynolds)
        throw core::ConfigError("airfoil '" + name_ + "': two tables at the same Reynolds and Mach number");
    groups_.push_back({mach, list});
  }
}

SectionCoefficients AirfoilTable::in_group(const MachGroup& g, double a, double re) const {
  const auto& v = g.by_reynolds;
  if (v.size() == 1 || re <= v.front()->reynolds) return v.front()->at(a);
  if (re >= v.back()->reynolds) return v.back()->at(a);
  std::size_t hi = 1;
  while (v[hi]->reynolds < re) ++hi;
  const double t = (std::log(re) - std::log(v[hi - 1]->reynolds)) /
                   (std::log(v[hi]->reynolds) - std::log(v[hi - 1]->reynolds));
  return lerp(v[hi - 1]->at(a), v[hi]->at(a), t);
}

SectionCoefficients AirfoilTable::at(double a, double re, double mach) const {
  if (!std::isfinite(a) || !std::isfinite(re) || !std::isfinite(mach)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};  // garbage in stays visible (the caller's watchdog reports it)
  }
  mach = std::abs(mach);
  auto scaled = [&](const MachGroup& g) {
    SectionCoefficients c = in_group(g, a, re);
    const double f = pg_beta(g.mach) / pg_beta(mach);  // Prandtl–Glauert from the data's Mach number
    c.cl *= f;
    c.cm *= f;
    return c;
  };
  if (mach <= groups_.front().mach) return scaled(groups_.front());
  if (mach >= groups_.back().mach) return scaled(groups_.back());
  std::size_t hi = 1;
  while (groups_[hi].mach < mach) ++hi;
  const auto& g0 = groups_[hi - 1];
  const auto& g1 = groups_[hi];
  return lerp(in_group(g0, a, re), in_group(g1, a, re), (mach - g0.mach) / (g1.mach - g0.mach));
}

namespace {

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw core::ConfigError(path + ":" + std::to_string(line) + ": " + what);
}

/// Mirror a symmetric section's rows (α ≥ 0) to negative angles and check the range.
void finish_table(PolarTable& t, bool symmetric, const std::string& path, int line) {
  if (t.alpha_rad.size() < 2) fail(path, line, "a table needs at least two rows");
  if (symmetric) {
    if (t.alpha_rad.front() != 0.0) fail(path, line, "a symmetric table starts at alpha = 0");
    PolarTable m = t;
    const std::size_t n = t.alpha_rad.size();
    m.alpha_rad.clear(), m.cl.clear(), m.cd.clear(), m.cm.clear();
    for (std::size_t i = n; i-- > 1;) {
      m.alpha_rad.push_back(-t.alpha_rad[i]);
      m.cl.push_back(-t.cl[i]);
      m.cd.push_back(t.cd[i]);
      m.cm.push_back(-t.cm[i]);
    }
    for (std::size_t i = 0; i < n; ++i) {
      m.alpha_rad.push_back(t.alpha_rad[i]);
      m.cl.push_back(t.cl[i]);
      m.cd.push_back(t.cd[i]);
      m.cm.push_back(t.cm[i]);
    }
    t = std::move(m);
  }
  const double tol = 1e-9;
  if (t.alpha_rad.front() > -kPi + tol || t.alpha_rad.back() < kPi - tol)
    fail(path, line,
         "table at Re " + std::to_string(t.reynolds) + " does not cover -180..180 degrees" +
             (symmetric ? " (symmetric: rows must reach 180)" : ""));
}

}  // namespace

AirfoilTable load_airfoil_table(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw core::ConfigError(path +
                            (std::filesystem::exists(path, ec) ? ": not a regular file" : ": no such file") +
                            " (an airfoil table was expected)");
  std::ifstream in(path);
  if (!in) throw core::ConfigError(path + ": cannot open airfoil table");
  return parse_airfoil_table(in, path);
}

AirfoilTable parse_airfoil_table(std::istream& in, const std::string& path) {
  std::string name, line;
  bool symmetric = false;
  std::vector<PolarTable> tables;
  int line_no = 0, table_line = 0;
  auto close_table = [&] {
    if (!tables.empty()) finish_table(tables.back(), symmetric, path, table_line);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream ss(line);
    std::string word;
    if (!(ss >> word)) continue;
    if (word == "name") {
      std::getline(ss >> std::ws, name);
    } else if (word == "symmetric") {
      std::string v;
      ss >> v;
      if (v != "true" && v != "false") fail(path, line_no, "symmetric must be true or false");
      if (!tables.empty()) fail(path, line_no, "'symmetric' must come before the first table");
      symmetric = v == "true";
    } else if (word == "table") {
      close_table();
      PolarTable t;
      std::string k1, k2;
      if (!(ss >> k1 >> t.reynolds >> k2 >> t.mach) || k1 != "reynolds" || k2 != "mach")
        fail(path, line_no, "expected 'table reynolds <Re> mach <M>'");
      if (t.reynolds <= 0 || t.mach < 0 || t.mach >= 1)
        fail(path, line_no, "Reynolds number must be > 0 and Mach number in [0, 1)");
      tables.push_back(std::move(t));
      table_line = line_no;
    } else {
      if (tables.empty()) fail(path, line_no, "data row before the first 'table' line");
      std::istringstream row(line);
      double a = 0, cl = 0, cd = 0, cm = 0;
      if (!(row >> a >> cl >> cd)) fail(path, line_no, "expected 'alpha_deg cl cd [cm]'");
      if (!(row >> cm)) cm = 0.0;
      std::string extra;
      if (row >> extra) fail(path, line_no, "more than four numbers on a row");
      auto& t = tables.back();
      if (!t.alpha_rad.empty() && a * kDeg <= t.alpha_rad.back())
        fail(path, line_no, "alpha must increase strictly within a table");
      if (a < -180 || a > 180) fail(path, line_no, "alpha must lie in -180..180 degrees");
      if (cd < 0) fail(path, line_no, "cd must not be negative");
      t.alpha_rad.push_back(a * kDeg);
      t.cl.push_back(cl);
      t.cd.push_back(cd);
      t.cm.push_back(cm);
    }
  }
  close_table();
  if (tables.empty()) throw core::ConfigError(path + ": no 'table' in the file");
  if (name.empty()) name = path;
  try {
    return AirfoilTable(name, std::move(tables));
  } catch (const core::ConfigError& e) {  // the table's own checks know no file: name it
    throw core::ConfigError(path + ": " + e.what());
  }
}

AnalyticPolar::AnalyticPolar(AnalyticPolarParams p, std::string name) : p_(p), name_(std::move(name)) {
  if (p_.lift_slope_per_rad <= 0 || p_.cl_max <= 0)
    throw core::ConfigError("analytic polar '" + name_ + "': lift slope and cl_max must be > 0");
}

SectionCoefficients AnalyticPolar::at(double alpha, double /*reynolds*/, double mach) const {
  const double ae = wrap_angle(alpha - p_.zero_lift_alpha_rad);
  const double slope = p_.lift_slope_per_rad * (p_.compressible ? prandtl_glauert(mach) : 1.0);
  const double stall = p_.cl_max / slope;
  const double polar_cd = p_.delta0 + p_.delta1 * ae + p_.delta2 * ae * ae;
  if (std::abs(ae) <= stall) return {slope * ae, polar_cd, 0.0};
  // Past stall: flat plate; drag held at least at its value at the stall angle.
  const double as = std::copysign(stall, ae);
  const double s = std::sin(ae);
  const double stall_cd = p_.delta0 + p_.delta1 * as + p_.delta2 * as * as;
  return {std::sin(2.0 * ae), std::max(stall_cd, p_.delta0 + 2.0 * s * s), 0.0};
}

}  // namespace gyro::actuator
