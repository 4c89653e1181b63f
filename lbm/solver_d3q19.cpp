/// lbm/solver_d3q19.cpp — lbm::Solver instantiated for D3Q19 (host, and the device with offload).
#include "lbm/solver_impl.hpp"

namespace gyro::lbm {

template class Solver<D3Q19, core::Host>;
#if defined(GYRO_OFFLOAD)
template class Solver<D3Q19, core::Device>;
#endif

}  // namespace gyro::lbm
