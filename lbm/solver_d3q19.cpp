/// lbm/solver_d3q19.cpp — lbm::Solver instantiated for D3Q19 on the host backend.
/// The device instantiation has a file of its own (solver_d3q19_device.cpp): each is among the
/// longest compiles of the project, and apart the two cores build them side by side.
#include "lbm/solver_impl.hpp"

namespace gyro::lbm {

template class Solver<D3Q19, core::Host>;

}  // namespace gyro::lbm
