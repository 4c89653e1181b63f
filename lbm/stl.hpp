#pragma once
/// lbm/stl.hpp — triangle meshes from STL files (binary or ASCII) and a fast inside test for
/// voxelizing them: a point is inside a closed mesh when a ray from it crosses the surface an odd
/// number of times. Rays run along +x; the triangles are binned over (y, z) so a query only tests the
/// few whose shadow covers it.
#include <array>
#include <string>
#include <vector>

namespace gyro::lbm {

struct Triangle {
  std::array<std::array<double, 3>, 3> v;
};

/// Reads an STL file; the format is told by the size (binary: 84 + 50 n bytes) or the leading "solid"
/// keyword. Throws core::ConfigError naming the file and what is wrong.
std::vector<Triangle> load_stl(const std::string& path);
/// The same from the file's bytes; `path` names it in errors (the fuzz target's entry).
std::vector<Triangle> parse_stl(const std::string& bytes, const std::string& path);

class MeshInside {
 public:
  /// `tris` should form a closed surface (watertight); `bins` per axis over the (y, z) bounds.
  explicit MeshInside(std::vector<Triangle> tris, int bins = 48);
  bool contains(const std::array<double, 3>& p) const;
  const std::array<double, 3>& lo() const { return lo_; }
  const std::array<double, 3>& hi() const { return hi_; }
  std::size_t size() const { return tris_.size(); }

 private:
  std::vector<Triangle> tris_;
  std::array<double, 3> lo_{}, hi_{};
  int bins_;
  double by_, bz_;                     // bin widths
  std::vector<std::vector<int>> bin_;  // triangle indices per (y, z) bin, y fastest
};

}  // namespace gyro::lbm
