#pragma once
/// render/module.hpp — placeholder: this module's issue has not been taken up yet (DESIGN.md §2).
namespace gyro::render {
/// Name of the module, so the library target has a symbol and the dependency graph is in place.
const char* module_name();
}  // namespace gyro::render
