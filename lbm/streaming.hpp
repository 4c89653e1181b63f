#pragma once
/// lbm/streaming.hpp — in-place "esoteric pull" streaming (Lehmann, Computation 10(6) 92, 2022;
/// after Geier & Schönherr's esoteric twist, Computation 5(2) 19, 2017).
///
/// One array of Q slots of N floats each (N = Grid::slot: the cell count and a pad), no second
/// copy. For each opposite pair (i, i+1), i odd, a cell n touches exactly two slots at itself and two
/// at its neighbour n + c_i, reading and writing the same slots in one step; the role of the slots
/// alternates with the parity of the step. So every slot is read and written by exactly one cell per
/// step: cells can be processed in any order and in separate launches (the bulk and the special-cell
/// kernels), with no race.
///
///   odd step:  load  fs[i] ← (n, i),      fs[i+1] ← (n+c_i, i+1)
///              store fs[i] → (n+c_i, i+1), fs[i+1] → (n, i)
///   even step: the slot indices i and i+1 swap.
///
/// Half-way bounce-back: if n + c_i is solid, the population f_{i+1} arriving at n is the f_i that n
/// stored there in the previous step, which sits in the *other* slot of the pair at n + c_i (and
/// likewise for a solid at n − c_i, with the other own slot). Solid cells never run.
#include <cstdint>

#include "core/backend.hpp"

namespace gyro::lbm {

using core::Index;

template <bool Odd>
constexpr int own_slot(int i) {
  return Odd ? i : i + 1;
}  // slot at n holding the incoming f_i
template <bool Odd>
constexpr int nb_slot(int i) {
  return Odd ? i + 1 : i;
}  // slot at n + c_i holding incoming f_{i+1}

/// Where the post-collision f_i (odd i) and f_{i+1} of cell n were stored in a step of parity Odd:
/// f_i at (n + c_i, nb_slot), f_{i+1} at (n, own_slot). The momentum exchange reads them there.

}  // namespace gyro::lbm
