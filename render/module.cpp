#include "render/module.hpp"

namespace gyro::render {
const char* module_name() { return "render"; }
}  // namespace gyro::render
