#pragma once
/// core/format.hpp — string formatting through {fmt} (Debian's libfmt), one spelling project-wide.
#include <fmt/format.h>

#include <string>
#include <utility>

namespace gyro::core {
template <class... Args>
std::string fmt(fmt::format_string<Args...> f, Args&&... args) {
  return fmt::format(f, std::forward<Args>(args)...);
}
}  // namespace gyro::core
