/// lbm/solver_d3q27_device.cpp — lbm::Solver instantiated for D3Q27 on the device backend
/// (OpenMP target offload; built only with GYRO_OFFLOAD).
#include "lbm/solver_impl.hpp"

namespace gyro::lbm {

template class Solver<D3Q27, core::Device>;

}  // namespace gyro::lbm
