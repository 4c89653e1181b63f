# The solver's explicit instantiations are the project's longest compiles, one file per lattice and
# backend. An offload build runs everything on the device backend (core::DefaultBackend); of the host
# kernels it builds only D3Q19's, which the host-against-device test (HostDevice.*) compares with the
# device's: Solver<D3Q27, Host> there was 110 s of compiling that nothing linked (offload-host,
# 2026-12-21). The GPU compile checks (GYRO_LBM_ONLY) build the device ones only: their benchmark
# runs on the device backend, and the host kernels are compiled by every other build.
add_library(gyro_lbm solver.cpp bodies.cpp stl.cpp)
if(NOT GYRO_OFFLOAD)
  target_sources(gyro_lbm PRIVATE solver_d3q19.cpp solver_d3q27.cpp)
elseif(NOT GYRO_LBM_ONLY)
  target_sources(gyro_lbm PRIVATE solver_d3q19.cpp)
endif()
if(GYRO_OFFLOAD)
  target_sources(gyro_lbm PRIVATE solver_d3q19_device.cpp solver_d3q27_device.cpp)
  gyro_offload_sources(solver_d3q19_device.cpp solver_d3q27_device.cpp)
endif()
target_link_libraries(gyro_lbm PUBLIC gyro_core)
if(GYRO_FEW_KERNELS)
  target_compile_definitions(gyro_lbm PRIVATE GYRO_FEW_KERNELS=1)  # lbm/solver_impl.hpp
endif()
# Never a unity build (CMAKE_UNITY_BUILD): the solver files are the longest compiles, and kept apart
# they run on both cores side by side.
set_target_properties(gyro_lbm PROPERTIES UNITY_BUILD OFF)
