add_library(gyro_render module.cpp)
target_link_libraries(gyro_render PUBLIC gyro_core)
