/// lbm/solver_d3q19_device.cpp — lbm::Solver instantiated for D3Q19 on the device backend
/// (OpenMP target offload; built only with GYRO_OFFLOAD).
#include "lbm/solver_impl.hpp"

namespace gyro::lbm {

template class Solver<D3Q19, core::Device>;

}  // namespace gyro::lbm
