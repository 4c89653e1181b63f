#include "dynamics/module.hpp"

namespace gyro::dynamics {
const char* module_name() { return "dynamics"; }
}  // namespace gyro::dynamics
