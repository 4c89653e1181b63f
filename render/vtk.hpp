#pragma once
/// render/vtk.hpp — results ParaView (and any VTK reader) opens: the flow as XML ImageData (.vti), the
/// aircraft's surface as XML PolyData (.vtp) and the time series of both as a collection (.pvd).
/// Binary data go in one raw appended block (header_type UInt64, little endian, no compression): the
/// cheapest layout to write and the one VTK reads without decoding. Every file is written under a
/// temporary name and renamed into place, so a reader never sees half a file and a run killed while
/// writing leaves the previous series intact.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "render/isosurface.hpp"

namespace gyro::render {

/// One Float32 array on the points (or cells) of a data set; components interleaved.
struct VtkArray {
  std::string name;
  int components = 1;
  std::vector<float> values;  // size = components × points
};

/// Points at origin + (i, j, k)·spacing, i fastest.
struct VtkImage {
  std::array<int, 3> dims{0, 0, 0};
  std::array<double, 3> origin{0, 0, 0};
  double spacing = 1;
  std::vector<VtkArray> point_data;
};

/// Triangles with shared points and an integer part number per triangle (cell data "part").
struct VtkSurface {
  std::vector<std::array<float, 3>> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> part;  // one per triangle
};

/// A triangle soup (the iso-surface's) with vertices closer than `merge_distance` merged (positions
/// rounded to that grid: give a small fraction of the grid spacing) and collapsed triangles dropped,
/// every triangle tagged `part`. Merging makes the surface's connectivity visible: a closed surface
/// has every edge in exactly two triangles.
VtkSurface surface_from_mesh(const Mesh& mesh, int part, double merge_distance);

/// Appends `b` to `a` (points renumbered).
void append_surface(VtkSurface& a, const VtkSurface& b);

/// A flat disc as a fan of `segments` triangles around its centre, in the plane of e1 and e2 (each a
/// radius vector).
VtkSurface disc_surface(const std::array<double, 3>& centre, const std::array<double, 3>& e1,
                        const std::array<double, 3>& e2, int segments, int part);

/// Throws core::ConfigError naming the file when it cannot be written completely (a full disk, a
/// folder that is not writable) and for arrays whose size does not match the points.
void write_vti(const std::filesystem::path& file, const VtkImage& image);
void write_vtp(const std::filesystem::path& file, const VtkSurface& surface);

/// One file of a time series; `part` tells the data sets of one time step apart.
struct PvdEntry {
  double time_s = 0;
  int part = 0;
  std::string file;  // relative to the .pvd
};
/// Checkpoints (core/archive.hpp).
template <class Ar>
void serialize(Ar& ar, PvdEntry& e) {
  ar(e.time_s, e.part, e.file);
}
void write_pvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries);

}  // namespace gyro::render
