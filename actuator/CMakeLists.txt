add_library(gyro_actuator module.cpp)
target_link_libraries(gyro_actuator PUBLIC gyro_lbm)
