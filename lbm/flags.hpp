#pragma once
/// lbm/flags.hpp — a 32-bit word of cell flags per cell (4 B/cell of memory traffic in the bulk
/// kernel), of which 8 bits are used. A word, not a byte: the bulk loop reads each cell's flags, and
/// GCC 12 picks its vectorization factor from the narrowest type in the loop, so a byte made it 32
/// cells wide (4 AVX2 registers per population, spilled) with up to 31 cells of each row left to the
/// scalar copy; 128³ ran at 0.6× the speed of 130 × 128 × 128. With a word the loop is 8 cells wide
/// (docs/BENCHMARKS.md, "The flag word, the slot pad, whole vectors").
///   bits 0–1  type: fluid, solid (half-way bounce-back wall), open (domain-face far-field cell)
///   bit  2    near-solid: at least one neighbour is solid (bounce-back links to handle)
///   bit  3    forced: the cell is in the sparse force list this step
///   bit  4    x edge: first or last cell of an x row (its x neighbours wrap periodically)
///   bits 5–7  material of a solid cell (0 = fixed wall, 1–7 bodies with their own motion/loads);
///             for a non-solid cell bit 5 marks the sponge layer
/// A cell whose word is 0 is plain interior fluid and takes the vectorized bulk path, as does a fluid
/// cell whose only bits are the sponge bit (the bulk kernel relaxes it) and the near-solid bit (its
/// wall populations are put in place before the step, lbm/links.hpp). The x-edge cells are done by
/// the row-end kernel right after their row; every other non-solid cell is on the sparse "special"
/// list and takes the general path.
#include <cstdint>

namespace gyro::lbm {

using Flag = std::uint32_t;

inline constexpr Flag kNoFlags = 0x00;
inline constexpr Flag kTypeMask = 0x03;
inline constexpr Flag kFluid = 0x00;
inline constexpr Flag kSolid = 0x01;
inline constexpr Flag kOpen = 0x02;
inline constexpr Flag kNearSolid = 0x04;
inline constexpr Flag kForced = 0x08;
inline constexpr Flag kEdge = 0x10;
inline constexpr Flag kSponge = 0x20;  // non-solid cells only: inside the sponge layer
inline constexpr int kMaterialShift = 5;
inline constexpr int kMaxMaterials = 8;

constexpr Flag flag_type(Flag f) { return f & kTypeMask; }
constexpr int flag_material(Flag f) { return f >> kMaterialShift; }
constexpr Flag solid_flag(int material) { return Flag(kSolid | (material << kMaterialShift)); }
/// Bits that keep a cell from the collide-and-store path of the bulk and row-end kernels: all but the
/// per-step forced bit, the sponge bit, the near-solid bit and the x-edge bit (a cell with only those
/// is updated by the bulk kernel or the row-end kernel, or with the forced bit by the forced-list
/// pass). The static special list holds such cells that are not on an x edge.
constexpr bool is_static_special(Flag f) {
  return (f & Flag(~(kForced | kSponge | kNearSolid | kEdge))) != 0;
}

}  // namespace gyro::lbm
