add_library(gyro_dynamics rigid_body.cpp landing_gear.cpp linearisation.cpp longitudinal.cpp)
target_link_libraries(gyro_dynamics PUBLIC gyro_core)
