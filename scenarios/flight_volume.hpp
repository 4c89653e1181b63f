#pragma once
/// scenarios/flight_volume.hpp — the flow of a flight for ParaView (issue 9): at every
/// [outputs] volume_every_s the whole lattice as VTK ImageData (volume/flow_NNNN.vti: velocity,
/// vorticity, pressure coefficient, Q, fluid and fuselage masks, SI units, picture axes — x ahead of the
/// c.g., y to its left, z the height above the runway), the aircraft's surface as PolyData
/// (volume/aircraft_NNNN.vtp: the voxelised fuselage's iso-surface, part 0, and the rotor and propeller
/// discs, parts 1 and 2), and flow.pvd listing both with their times, rewritten after every output so
/// that a run stopped at any moment leaves a series ParaView opens.
#include <filesystem>
#include <string>
#include <vector>

#include "render/vtk.hpp"
#include "scenarios/flight_frames.hpp"

namespace gyro::scenarios {

/// The ImageData of a flow volume. Solid cells carry 0 in the flow arrays (VTK filters such as
/// stream tracers do not cope with NaN) and 0 in `fluid`.
render::VtkImage vtk_image(const FlowVolume& v);

/// The fuselage's surface (the iso-surface ½ of its 0/1 cell mask) and the discs.
render::VtkSurface aircraft_surface(const FlowVolume& v, const std::vector<DiscOutline>& discs);

class VolumeSeries {
 public:
  /// Writes into dir/volume and dir/flow.pvd.
  explicit VolumeSeries(std::filesystem::path dir) : dir_(std::move(dir)) {}
  /// Writes one time's two files and the updated collection. Returns the wall time it took (s).
  double write(double time_s, const FlowVolume& v, const std::vector<DiscOutline>& discs);
  /// The files written so far, relative to dir.
  std::vector<std::string> files() const;
  /// Checkpoints (core/archive.hpp): the series so far.
  template <class Ar>
  void serialize(Ar& ar) {
    ar(entries_);
  }

 private:
  std::filesystem::path dir_;
  std::vector<render::PvdEntry> entries_;
};

}  // namespace gyro::scenarios
