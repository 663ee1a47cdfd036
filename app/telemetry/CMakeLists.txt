# SPDX-License-Identifier: Apache-2.0
# Telemetry: readings to an MQTT broker (libmosquitto), the history as the outbox.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)
find_package(Threads REQUIRED)

# The settings, their checks and the unit's drop-in alone, for app/config and app/cli (which
# do not link libmosquitto).
add_library(rangefinder_telemetry_settings settings.cpp unit_dropin.cpp)
rangefinder_expose(rangefinder_telemetry_settings HEADERS settings.h unit_dropin.h)
target_link_libraries(rangefinder_telemetry_settings PUBLIC tl::expected)

add_library(rangefinder_telemetry messages.cpp mqtt_connection.cpp outbox_pump.cpp publisher.cpp)
rangefinder_expose(rangefinder_telemetry)
target_link_libraries(rangefinder_telemetry PUBLIC rangefinder_history rangefinder_telemetry_settings
                      PRIVATE rangefinder_core rangefinder_log PkgConfig::MOSQUITTO Threads::Threads)
