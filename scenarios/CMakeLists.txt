add_library(gyro_scenarios params.cpp schedule.cpp aircraft.cpp flight_scenario.cpp simulation.cpp flight_frames.cpp flight_volume.cpp flight_checkpoint.cpp flight_metrics.cpp flight_movie.cpp flight_plots.cpp flight_run.cpp validation_cases.cpp ground_cases.cpp rotor_cases.cpp bench.cpp bench_actuator.cpp bench_frames.cpp run_output.cpp steady_flight.cpp tailplane_study.cpp tailplane_figures.cpp)
target_link_libraries(gyro_scenarios PUBLIC gyro_lbm gyro_actuator gyro_dynamics gyro_render
                                            tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
add_executable(gyrosim main.cpp)
target_link_libraries(gyrosim PRIVATE gyro_scenarios CLI11::CLI11)
set_target_properties(gyrosim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
