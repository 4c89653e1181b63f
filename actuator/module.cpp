#include "actuator/module.hpp"

namespace gyro::actuator {
const char* module_name() { return "actuator"; }
}  // namespace gyro::actuator
