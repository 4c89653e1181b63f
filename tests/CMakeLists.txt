find_package(GTest REQUIRED)
include(GoogleTest)

# GYRO_TESTS_FLAGS: the tests' own code spends little time (their time is in the libraries' loops,
# which keep the build type's flags), so the release preset compiles it at -O1.
separate_arguments(_gyro_tests_flags UNIX_COMMAND "${GYRO_TESTS_FLAGS}")
add_compile_options(${_gyro_tests_flags})

# `unit_tests` and `validation_tests` build only what `ctest -L unit` and `-L validation` run (the
# sanitizer and offload-host stages of CI build just those, not the slow tests and benchmarks).
add_custom_target(unit_tests)
add_dependencies(unit_tests gyrosim)
add_custom_target(validation_tests)
add_dependencies(validation_tests gyrosim)

# The headers most test files include, precompiled once for every test executable (REUSE_FROM in
# gyro_test): a test file parsed 105 000 to 234 000 preprocessed lines (units_test.cpp,
# flight_test.cpp) before compiling any of its own code. The owner is a library of one empty file
# with the test executables' flags.
add_library(gyro_test_pch OBJECT support/pch.cpp)
target_link_libraries(gyro_test_pch PRIVATE gyro_scenarios GTest::gtest_main)
target_include_directories(gyro_test_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_precompile_headers(gyro_test_pch PRIVATE
  <gtest/gtest.h> <nlohmann/json.hpp> <algorithm> <cmath> <filesystem> <fstream> <map> <sstream> <string>
  <vector> <core/error.hpp> <lbm/solver.hpp> <scenarios/aircraft.hpp> <scenarios/flight_scenario.hpp>)

# gyro_test(NAME LABEL [COST c] SOURCES...): one GoogleTest executable, its tests registered with
# CTest. The test presets run two tests at a time, longest first by the times of the last run; a fresh
# build has none, and COST (default 10 for validation tests, 0 otherwise) stands in for them so that a
# long validation case does not start last and run on alone.
function(gyro_test name label)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "COST" "")
  if(NOT DEFINED arg_COST)
    set(arg_COST 0)
    if(label STREQUAL "validation")
      set(arg_COST 10)
    endif()
  endif()
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE gyro_scenarios GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
  target_precompile_headers(${name} REUSE_FROM gyro_test_pch)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} COST ${arg_COST} DISCOVERY_TIMEOUT 60)
  if(label STREQUAL "unit")
    add_dependencies(unit_tests ${name})
  elseif(label STREQUAL "validation")
    add_dependencies(validation_tests ${name})
  endif()
endfunction()

gyro_test(core_test unit core/units_test.cpp core/atmosphere_test.cpp core/backend_test.cpp core/frames_test.cpp)
gyro_offload_sources(core/backend_test.cpp)  # its Device cases launch target regions themselves
gyro_test(lbm_test unit lbm/lattice_test.cpp lbm/collision_test.cpp lbm/streaming_test.cpp lbm/boundary_test.cpp
          lbm/bodies_test.cpp lbm/sampling_test.cpp lbm/watchdog_test.cpp lbm/forcing_test.cpp lbm/ground_test.cpp
          lbm/stl_test.cpp lbm/checkpoint_test.cpp)
gyro_test(actuator_test unit actuator/airfoil_test.cpp actuator/rotor_speed_test.cpp actuator/spreading_test.cpp
          actuator/propeller_test.cpp actuator/monitoring_test.cpp
          actuator/hub_pose_test.cpp actuator/lifting_surface_test.cpp)
target_compile_definitions(actuator_test PRIVATE GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gyro_test(actuator_validation_test validation actuator/blade_element_test.cpp)
gyro_test(dynamics_test unit dynamics/landing_gear_test.cpp dynamics/linearisation_test.cpp)
gyro_test(dynamics_validation_test validation dynamics/rigid_body_test.cpp)
gyro_test(render_test unit render/render_test.cpp render/vtk_test.cpp)
gyro_test(scenarios_test unit scenarios/params_test.cpp scenarios/cli_test.cpp scenarios/flight_test.cpp
          scenarios/frames_test.cpp scenarios/metrics_test.cpp scenarios/tailplane_test.cpp
          scenarios/volume_test.cpp scenarios/reliability_test.cpp scenarios/bench_test.cpp)
target_compile_definitions(scenarios_test PRIVATE GYRO_TEST_BAD_TOML="${PROJECT_SOURCE_DIR}/tests/scenarios/data/bad.toml")
target_compile_definitions(scenarios_test PRIVATE GYROSIM_EXE="$<TARGET_FILE:gyrosim>"
                                                  GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gyro_test(validation_test validation lbm/validation_test.cpp)
target_compile_definitions(validation_test PRIVATE GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gyro_test(tailplane_validation_test validation COST 40 scenarios/tailplane_validation_test.cpp)  # 37–53 s
target_compile_definitions(tailplane_validation_test PRIVATE GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gyro_test(validation_slow_test slow lbm/validation_slow_test.cpp)
target_compile_definitions(validation_slow_test PRIVATE GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gyro_test(takeoff_slow_test slow scenarios/takeoff_slow_test.cpp)
target_compile_definitions(takeoff_slow_test PRIVATE GYROSIM_EXE="$<TARGET_FILE:gyrosim>"
                                                     GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Fuzz targets (issue 9): the scenario/aircraft TOML reader, the STL reader, the airfoil-table reader.
# With GYRO_FUZZ (preset `fuzz`, tools/fuzz.sh) libFuzzer executables; otherwise each replays its
# corpus (tests/fuzz/corpus/<target>, findings included) as a `unit` test, under the debug preset's
# sanitizers in CI.
foreach(target scenario stl airfoil)
  if(GYRO_FUZZ)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
    add_test(NAME FuzzReplay.${target} COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
    set_tests_properties(FuzzReplay.${target} PROPERTIES LABELS unit)
    add_dependencies(unit_tests fuzz_${target})
  endif()
  target_link_libraries(fuzz_${target} PRIVATE gyro_scenarios)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(fuzz_${target} PRIVATE GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
