# SPDX-License-Identifier: Apache-2.0
# The `rangefinder` command: a thin main over a library of subcommands (tested in-process).
add_library(rangefinder_cli cli.cpp output.cpp gnuplot.cpp solve_command.cpp measure_command.cpp
            config_command.cpp press_command.cpp list_cameras_command.cpp history_command.cpp
            measure_dataset.cpp report_command.cpp record_command.cpp calibrate_command.cpp
            calibrate_stereo_command.cpp)
rangefinder_expose(rangefinder_cli)
target_link_libraries(rangefinder_cli
    PUBLIC rangefinder_ranging rangefinder_vision rangefinder_camera rangefinder_config
    PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json rangefinder_gpio rangefinder_history
            rangefinder_devices rangefinder_version opencv_calib3d)

add_executable(rangefinder main.cpp)
target_link_libraries(rangefinder PRIVATE rangefinder_cli)
rangefinder_layer_member(rangefinder)
install(TARGETS rangefinder RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
