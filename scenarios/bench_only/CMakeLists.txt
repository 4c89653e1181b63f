# Offload compile checks (GYRO_LBM_ONLY): core + lbm + the benchmark, no scenario parsing.
add_library(gyrosim-bench-objects OBJECT ../bench.cpp bench_main.cpp)
target_link_libraries(gyrosim-bench-objects PRIVATE gyro_lbm)

# gyro_bench_executable(NAME [LINK_FLAG...]): the benchmark linked from those objects.
function(gyro_bench_executable name)
  add_executable(${name} $<TARGET_OBJECTS:gyrosim-bench-objects>)
  target_link_libraries(${name} PRIVATE gyro_lbm)
  target_link_options(${name} PRIVATE ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

if(GYRO_OFFLOAD_LINKS)
  # one benchmark per offload target, from the same objects: gyrosim-bench-<name>
  foreach(name IN LISTS GYRO_OFFLOAD_LINKS)
    if(NOT DEFINED GYRO_OFFLOAD_LINK_FLAGS_${name})
      message(FATAL_ERROR "GYRO_OFFLOAD_LINKS names '${name}' but GYRO_OFFLOAD_LINK_FLAGS_${name} is not set")
    endif()
    separate_arguments(_flags UNIX_COMMAND "${GYRO_OFFLOAD_LINK_FLAGS_${name}}")
    gyro_bench_executable(gyrosim-bench-${name} ${_flags})
  endforeach()
else()
  gyro_bench_executable(gyrosim-bench)
endif()
