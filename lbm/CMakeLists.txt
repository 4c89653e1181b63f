add_library(gyro_lbm solver.cpp solver_d3q19.cpp solver_d3q27.cpp bodies.cpp stl.cpp)
target_link_libraries(gyro_lbm PUBLIC gyro_core)
