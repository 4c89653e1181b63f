// Fuzz target: the STL reader (binary and ASCII) and the inside test built on what it accepts.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_target.hpp"
#include "lbm/stl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  gyro::fuzz::expect_clear_rejection("fuzz.stl", [&] {
    const auto tris = gyro::lbm::parse_stl(bytes, "fuzz.stl");
    if (tris.size() > 4096)
      return;  // the inside test's cost grows with the mesh; the reader is what is fuzzed
    const gyro::lbm::MeshInside inside(tris, 8);
    (void)inside.contains({0.1, 0.2, 0.3});
  });
  return 0;
}
