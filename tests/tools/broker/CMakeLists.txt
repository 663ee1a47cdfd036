# SPDX-License-Identifier: Apache-2.0
# The MQTT test harness: a real Mosquitto with generated users, ACL and certificates, a
# silent listener, and a subscriber of the tests' own (for tests/unit/telemetry and the bench).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET libmosquitto)
add_library(rangefinder_test_broker broker.cpp subscriber.cpp)
target_include_directories(rangefinder_test_broker PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rangefinder_test_broker PUBLIC rangefinder_test_support
                      PRIVATE PkgConfig::MOSQUITTO)
