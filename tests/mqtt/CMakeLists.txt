# SPDX-License-Identifier: Apache-2.0
# The MQTT scenarios: the real rangefinderd against a real Mosquitto the tests start
# (tests/tools/broker), label mqtt. About a minute in all.
rangefinder_add_gtest(mqtt_scenarios_test SOURCES mqtt_scenarios_test.cpp
    LIBS rangefinder_history rangefinder_gpio rangefinder_test_broker LABELS mqtt)
target_compile_definitions(mqtt_scenarios_test PRIVATE RANGEFINDERD="$<TARGET_FILE:rangefinderd>")
add_dependencies(mqtt_scenarios_test rangefinderd)
