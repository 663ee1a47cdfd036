# SPDX-License-Identifier: Apache-2.0
# rangefinderd: the daemon (a library of its parts, tested; a thin main) under systemd.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

add_library(rangefinder_daemon daemon.cpp daemon_settings.cpp scripted_press.cpp camera_worker.cpp event_loop.cpp
            history_store.cpp lcd_screen.cpp recorder.cpp service.cpp telemetry_part.cpp)
rangefinder_expose(rangefinder_daemon)
target_link_libraries(rangefinder_daemon
    PUBLIC rangefinder_appliance rangefinder_config rangefinder_devices rangefinder_history rangefinder_camera
           rangefinder_gpio rangefinder_lcd rangefinder_ui rangefinder_telemetry
    PRIVATE rangefinder_log rangefinder_version PkgConfig::SYSTEMD opencv_imgproc)

add_executable(rangefinderd main.cpp)
target_link_libraries(rangefinderd PRIVATE rangefinder_daemon rangefinder_version CLI11::CLI11)
rangefinder_layer_member(rangefinderd)
install(TARGETS rangefinderd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
