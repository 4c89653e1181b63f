#pragma once
/// scenarios/bench_frames.hpp — the cost of a flow picture (issue 6: a 1280 × 720 slice frame at most
/// 0.5 s on 2 cores): reading the plane from the lattice, drawing it and writing the PNG.
namespace gyro::scenarios {

struct FrameCost {
  int width = 0, height = 0, plane_nx = 0, plane_nz = 0, repeats = 0;
  double read_s = 0.0;     // median: three lattice slices → SI fields and vorticity
  double picture_s = 0.0;  // median per picture: colour map, iso-lines, overlays, arrows, text, PNG
};

/// A D3Q19 flow past a box on a plane of (2·size) × size cells (the default takeoff grid's plane is
/// 80 × 41), one picture of the speed with arrows and one of the vorticity per repeat.
FrameCost measure_frame_cost(int size, int width, int height, int repeats);

}  // namespace gyro::scenarios
