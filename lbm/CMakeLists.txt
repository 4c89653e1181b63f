# The solver's explicit instantiations are the project's longest compiles, one file per lattice and
# backend. The GPU compile checks (GYRO_OFFLOAD with GYRO_LBM_ONLY) build the device ones only: their
# benchmark runs on the device backend, and the host kernels are compiled by every other build.
add_library(gyro_lbm solver.cpp bodies.cpp stl.cpp)
if(NOT (GYRO_OFFLOAD AND GYRO_LBM_ONLY))
  target_sources(gyro_lbm PRIVATE solver_d3q19.cpp solver_d3q27.cpp)
endif()
if(GYRO_OFFLOAD)
  target_sources(gyro_lbm PRIVATE solver_d3q19_device.cpp solver_d3q27_device.cpp)
  gyro_offload_sources(solver_d3q19_device.cpp solver_d3q27_device.cpp)
endif()
target_link_libraries(gyro_lbm PUBLIC gyro_core)
# Never a unity build (CMAKE_UNITY_BUILD): the solver files are the longest compiles, and kept apart
# they run on both cores side by side.
set_target_properties(gyro_lbm PROPERTIES UNITY_BUILD OFF)
