add_library(gyro_dynamics module.cpp)
target_link_libraries(gyro_dynamics PUBLIC gyro_core)
