/// lbm/solver_d3q27.cpp — lbm::Solver instantiated for D3Q27 (host, and the device with offload).
#include "lbm/solver_impl.hpp"

namespace gyro::lbm {

template class Solver<D3Q27, core::Host>;
#if defined(GYRO_OFFLOAD)
template class Solver<D3Q27, core::Device>;
#endif

}  // namespace gyro::lbm
