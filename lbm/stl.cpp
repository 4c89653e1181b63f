#include "lbm/stl.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"

namespace gyro::lbm {

namespace {
std::vector<Triangle> read_binary(const std::string& path, const std::string& bytes) {
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  std::vector<Triangle> out(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = bytes.data() + 84 + 50 * std::size_t(t) + 12;  // skip the normal
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 3; ++a) {
        float x;
        std::memcpy(&x, rec + 12 * v + 4 * a, 4);
        if (!std::isfinite(x))
          throw core::ConfigError(core::fmt("{}: triangle {} has a non-finite vertex", path, t));
        out[t].v[std::size_t(v)][std::size_t(a)] = x;
      }
  }
  return out;
}

std::vector<Triangle> read_ascii(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  std::vector<Triangle> out;
  std::string word;
  Triangle t{};
  int vertex = 0;
  long line_no = 0;
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    if (!(ls >> word)) continue;
    if (word == "vertex") {
      if (vertex > 2)
        throw core::ConfigError(core::fmt("{}:{}: more than three vertices in a facet", path, line_no));
      for (int a = 0; a < 3; ++a)
        if (!(ls >> t.v[std::size_t(vertex)][std::size_t(a)]))
          throw core::ConfigError(core::fmt("{}:{}: expected 'vertex x y z'", path, line_no));
      ++vertex;
    } else if (word == "endloop") {
      if (vertex != 3)
        throw core::ConfigError(core::fmt("{}:{}: a facet needs three vertices", path, line_no));
      out.push_back(t);
      vertex = 0;
    }
  }
  return out;
}
}  // namespace

std::vector<Triangle> load_stl(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw core::ConfigError(path +
                            (std::filesystem::exists(path, ec) ? ": not a regular file" : ": no such file") +
                            " (an STL file was expected)");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw core::ConfigError(path + ": cannot open the STL file");
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return parse_stl(bytes, path);
}

std::vector<Triangle> parse_stl(const std::string& bytes, const std::string& path) {
  std::vector<Triangle> tris;
  std::uint32_t n = 0;
  if (bytes.size() >= 84) std::memcpy(&n, bytes.data() + 80, 4);
  if (bytes.size() >= 84 && bytes.size() == 84 + 50 * std::size_t(n)) {
    tris = read_binary(path, bytes);
  } else if (bytes.rfind("solid", 0) == 0) {
    tris = read_ascii(path, bytes);
  } else {
    throw core::ConfigError(path +
                            ": neither a binary STL (84 + 50 n bytes) nor an ASCII one (starting 'solid')");
  }
  if (tris.size() < 4)
    throw core::ConfigError(
        core::fmt("{}: {} triangles; a closed surface needs at least 4", path, tris.size()));
  // every triangle has an area and every edge joins exactly two triangles: the inside test counts
  // crossings, which a hole or a sliver makes wrong
  std::map<std::pair<std::array<double, 3>, std::array<double, 3>>, int> edges;
  for (std::size_t m = 0; m < tris.size(); ++m) {
    const auto& v = tris[m].v;
    const std::array<double, 3> a{v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]},
        b{v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
    const double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2],
                 cz = a[0] * b[1] - a[1] * b[0];
    if (!(cx * cx + cy * cy + cz * cz > 0))
      throw core::ConfigError(
          core::fmt("{}: triangle {} is degenerate (zero area: two vertices coincide or all "
                    "three are on a line)",
                    path, m));
    for (int e = 0; e < 3; ++e) {
      const auto &p = v[std::size_t(e)], &q = v[std::size_t((e + 1) % 3)];
      ++edges[p < q ? std::pair{p, q} : std::pair{q, p}];
    }
  }
  std::size_t open = 0;
  const std::pair<std::array<double, 3>, std::array<double, 3>>* first = nullptr;
  for (const auto& [edge, count] : edges)
    if (count != 2) {
      if (!first) first = &edge;
      ++open;
    }
  if (open > 0)
    throw core::ConfigError(
        core::fmt("{}: not a closed surface: {} edge(s) do not join exactly two triangles, "
                  "one from ({}, {}, {}) to ({}, {}, {})",
                  path, open, first->first[0], first->first[1], first->first[2], first->second[0],
                  first->second[1], first->second[2]));
  return tris;
}

MeshInside::MeshInside(std::vector<Triangle> tris, int bins) : tris_(std::move(tris)), bins_(bins) {
  lo_ = {1e300, 1e300, 1e300};
  hi_ = {-1e300, -1e300, -1e300};
  for (const auto& t : tris_)
    for (const auto& v : t.v)
      for (int a = 0; a < 3; ++a) lo_[a] = std::min(lo_[a], v[a]), hi_[a] = std::max(hi_[a], v[a]);
  by_ = std::max((hi_[1] - lo_[1]) / bins_, 1e-12);
  bz_ = std::max((hi_[2] - lo_[2]) / bins_, 1e-12);
  bin_.assign(std::size_t(bins_) * bins_, {});
  auto clampi = [&](double x) { return std::clamp(int(std::floor(x)), 0, bins_ - 1); };
  for (int n = 0; n < int(tris_.size()); ++n) {
    const auto& t = tris_[std::size_t(n)].v;
    const double y0 = std::min({t[0][1], t[1][1], t[2][1]}), y1 = std::max({t[0][1], t[1][1], t[2][1]});
    const double z0 = std::min({t[0][2], t[1][2], t[2][2]}), z1 = std::max({t[0][2], t[1][2], t[2][2]});
    for (int kz = clampi((z0 - lo_[2]) / bz_); kz <= clampi((z1 - lo_[2]) / bz_); ++kz)
      for (int ky = clampi((y0 - lo_[1]) / by_); ky <= clampi((y1 - lo_[1]) / by_); ++ky)
        bin_[std::size_t(kz) * bins_ + ky].push_back(n);
  }
}

bool MeshInside::contains(const std::array<double, 3>& p) const {
  for (int a = 0; a < 3; ++a)
    if (p[a] < lo_[a] || p[a] > hi_[a]) return false;
  // The ray is nudged off (y, z) by fractions of a bin that no mesh vertex shares in practice, so it
  // does not run exactly through an edge or vertex (where a crossing would count twice or not at all).
  const double y = p[1] + 0.6180339887e-7 * by_, z = p[2] + 0.4142135623e-7 * bz_;
  const int ky = std::clamp(int(std::floor((y - lo_[1]) / by_)), 0, bins_ - 1);
  const int kz = std::clamp(int(std::floor((z - lo_[2]) / bz_)), 0, bins_ - 1);
  int crossings = 0;
  for (int n : bin_[std::size_t(kz) * bins_ + ky]) {
    const auto& t = tris_[std::size_t(n)].v;
    // barycentric coordinates of (y, z) in the triangle's (y, z) projection
    const double d = (t[1][1] - t[0][1]) * (t[2][2] - t[0][2]) - (t[2][1] - t[0][1]) * (t[1][2] - t[0][2]);
    if (std::abs(d) < 1e-300) continue;  // edge-on to the ray
    const double l1 = ((y - t[0][1]) * (t[2][2] - t[0][2]) - (t[2][1] - t[0][1]) * (z - t[0][2])) / d;
    const double l2 = ((t[1][1] - t[0][1]) * (z - t[0][2]) - (y - t[0][1]) * (t[1][2] - t[0][2])) / d;
    const double l0 = 1.0 - l1 - l2;
    if (l0 < 0 || l1 < 0 || l2 < 0) continue;
    const double x = l0 * t[0][0] + l1 * t[1][0] + l2 * t[2][0];
    if (x > p[0]) ++crossings;
  }
  return (crossings & 1) != 0;
}

}  // namespace gyro::lbm
