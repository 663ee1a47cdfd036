# SPDX-License-Identifier: Apache-2.0
# Tests of app/telemetry: messages and the outbox pump in-process; the publisher against a
# real Mosquitto (tests/tools/broker), label mqtt as well.
rangefinder_add_gtest(telemetry_test SOURCES messages_test.cpp outbox_pump_test.cpp
    LIBS rangefinder_telemetry rangefinder_test_support)
rangefinder_add_gtest(publisher_test SOURCES publisher_test.cpp
    LIBS rangefinder_telemetry rangefinder_log rangefinder_test_broker LABELS "unit;mqtt")
