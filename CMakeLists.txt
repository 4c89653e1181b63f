cmake_minimum_required(VERSION 3.25)
project(gyrosim VERSION 0.1.0 LANGUAGES CXX)

# gyrosim: lattice-Boltzmann flight simulator for rotorcraft near the ground.
# Module graph (DESIGN.md §2): core <- lbm <- actuator <- scenarios; core <- dynamics, render.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GYRO_OFFLOAD "Build kernels for OpenMP target offload (device backend)" OFF)
set(GYRO_OFFLOAD_FLAGS "" CACHE STRING "Compiler/linker flags that select the offload target")
set(GYRO_OFFLOAD_LINKS "" CACHE STRING
    "GCC: link the benchmark once per name listed, with GYRO_OFFLOAD_LINK_FLAGS_<name> (see cmake/GyroOptions.cmake)")
option(GYRO_NATIVE "Compile for the build machine's CPU (-march=native)" ON)
option(GYRO_WERROR "Treat warnings as errors" OFF)
option(GYRO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GYRO_FEW_KERNELS
       "Compile only the solver's step variants with LES and forcing on (6 per lattice, not 16): the sanitizer build and the GPU compile check (presets debug, offload-gpus)"
       OFF)
set(GYRO_SCENARIOS_TESTS_FLAGS "" CACHE STRING
    "Compile flags added for scenarios/ and tests/ only (presets debug and offload-host: -O0)")
set(GYRO_TESTS_FLAGS "" CACHE STRING
    "Compile flags added for tests/ only, after GYRO_SCENARIOS_TESTS_FLAGS (preset release: -O1)")
option(GYRO_FUZZ "Build the libFuzzer targets (clang; everything instrumented, ASan + UBSan)" OFF)
option(GYRO_BUILD_TESTS "Build the test suite" ON)
option(GYRO_LBM_ONLY "Build only core + lbm + the benchmark (offload compile checks)" OFF)

# Unity builds: CMake compiles up to 8 sources of a target as one file, so the headers they share
# (Eigen, nlohmann/json, the solver's) are parsed once. A fresh build, as the README's commands and
# CI make, took 298 s instead of 448 s here (release, 2026-12-21); the solver's files stay apart
# (lbm/CMakeLists.txt). For edit-and-rebuild work, configure with -DCMAKE_UNITY_BUILD=OFF: one
# changed file then recompiles alone, and a missing #include that a batch-mate hid shows up.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

find_package(OpenMP REQUIRED)
include(cmake/GyroOptions.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)

add_subdirectory(core)
add_subdirectory(lbm)
if(GYRO_LBM_ONLY)
  add_subdirectory(scenarios/bench_only)
  return()
endif()

find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(actuator)
add_subdirectory(dynamics)
add_subdirectory(render)
# From here on (the scenario layer, gyrosim and the tests) compile with GYRO_SCENARIOS_TESTS_FLAGS too;
# the libraries above keep the build type's flags. The sanitizer and offload-host builds use it for
# -O0: the optimiser is most of their compile (the scenarios' first unity batch: sanitized, 62 s at
# -O1 and 32 s at -O0; clang 45 s at -O2 and 18 s at -O0), while the tests spend their time in the
# libraries' loops, which keep their flags (the debug unit tests: 149 and 164 s against 159 s; 568 s
# with every library at -O0; 2026-12-21).
separate_arguments(_gyro_outer_flags UNIX_COMMAND "${GYRO_SCENARIOS_TESTS_FLAGS}")
add_compile_options(${_gyro_outer_flags})
add_subdirectory(scenarios)

if(GYRO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
