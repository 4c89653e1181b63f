#pragma once
/// core/select.hpp — a branch-free select on floats, for the kernels' loops.
#include <bit>

#include "core/pragma.hpp"

namespace gyro::core {

/// `a` where the mask is all ones, `b` where it is zero, bit by bit: a select that GCC vectorizes
/// where `mask ? a : b` on floats stays a branch (GCC 12 reports "control flow in loop" and leaves
/// the loop scalar, even when the condition is the same on every iteration). A function, not a
/// lambda: a lambda defined inside a target region crashes GCC's offload compilers (DESIGN.md §9).
GYRO_INLINE float select_bits(unsigned mask, float a, float b) {
  return std::bit_cast<float>((std::bit_cast<unsigned>(a) & mask) | (std::bit_cast<unsigned>(b) & ~mask));
}

/// All ones where `c`, zero elsewhere: the mask of select_bits.
GYRO_INLINE unsigned mask_of(bool c) { return 0u - unsigned(c); }

}  // namespace gyro::core
