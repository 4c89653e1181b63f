add_library(gyro_core units.cpp log.cpp atmosphere.cpp)
target_include_directories(gyro_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gyro_core PUBLIC gyro_options OpenMP::OpenMP_CXX Eigen3::Eigen fmt::fmt)
