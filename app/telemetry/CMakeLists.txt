# SPDX-License-Identifier: Apache-2.0
# Telemetry: readings to an MQTT broker (libmosquitto), the history as the outbox.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)
find_package(Threads REQUIRED)

# The settings and their checks alone, for app/config (which must not link libmosquitto).
add_library(rangefinder_telemetry_settings settings.cpp unit_dropin.cpp)
target_link_libraries(rangefinder_telemetry_settings PUBLIC tl::expected)
target_include_directories(rangefinder_telemetry_settings PUBLIC ${PROJECT_SOURCE_DIR})

add_library(rangefinder_telemetry messages.cpp mqtt_connection.cpp outbox_pump.cpp publisher.cpp)
target_include_directories(rangefinder_telemetry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rangefinder_telemetry PUBLIC rangefinder_history rangefinder_telemetry_settings
                      PRIVATE rangefinder_log PkgConfig::MOSQUITTO Threads::Threads)
