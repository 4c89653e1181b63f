# Offload compile checks (GYRO_LBM_ONLY): core + lbm + the benchmark, no scenario parsing.
add_executable(gyrosim-bench ../bench.cpp bench_main.cpp)
target_link_libraries(gyrosim-bench PRIVATE gyro_lbm)
set_target_properties(gyrosim-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
