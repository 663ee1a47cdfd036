# SPDX-License-Identifier: Apache-2.0
# Daemon: a long press (held 1.5 s >= long_press_ms) enters continuous mode: the ▶ glyph at
# the end of the LCD's first row and a live reading that follows the frames (45 then 30 cm);
# a second long press leaves it, freezing (and storing) the reading, which then stays.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# rig-dataset: tests/data/exp2
rig_check "the daemon runs" rig_daemon_up
rig_check "the cameras see exp2's 45 cm pairs" rig_feed_both --rows actual_cm=45.0 tests/data/exp2
rig_trace_mark "$RIG_SCENARIO_NAME on"
rig_press_for 1.5
rig_check "the daemon is in continuous mode (STATUS=Continuous)" \
    rig_wait_until 5 rig_daemon_notified ' STATUS=Continuous$'
rig_check "the LCD shows the live reading with ▶" \
    rig_daemon_shows '^4[4-6]\.[0-9] cm +▶$' '^±'
cat "$RIG_STATE/screen.txt"
rig_check "the cameras see exp2's 30 cm pairs" rig_feed_both --rows actual_cm=30.0 tests/data/exp2
rig_check "the live reading follows them: 30 cm within 1.5 %, still ▶" \
    rig_wait_until 10 rig_daemon_shows '^(29\.[6-9]|30\.[0-4]) cm +▶$'
cat "$RIG_STATE/screen.txt"
rig_daemon_timeline "$RIG_SCENARIO_NAME on" "$RIG_SCENARIO_DIR/timeline-on.txt"
live=$(grep -c '▶|' "$RIG_SCENARIO_DIR/timeline-on.txt")
rig_check "the LCD drew several live readings ($live screens with ▶)" test "$live" -ge 2

rig_daemon_mark
rig_trace_mark "$RIG_SCENARIO_NAME off"
rig_press_for 1.5
rig_check "a second long press leaves it (STATUS=Showing ok)" \
    rig_wait_until 5 rig_daemon_notified ' STATUS=Showing ok$'
rig_check "the frozen reading is logged and stored" rig_daemon_logged 'Appliance: reading ok ' frozen
rig_check "the LCD shows it with the saved tick, no ▶" \
    rig_daemon_shows '^(29\.[6-9]|30\.[0-4]) cm +✓$'
cat "$RIG_STATE/screen.txt"
cp "$RIG_STATE/screen.txt" "$RIG_SCENARIO_DIR/frozen.txt"
rig_check "the cameras see exp2's 45 cm pairs again" \
    rig_feed_both --rows actual_cm=45.0 tests/data/exp2
rig_daemon_screen "$RIG_SCENARIO_DIR/after.txt" >/dev/null
rig_check "the screen no longer follows the frames" cmp -s "$RIG_SCENARIO_DIR/frozen.txt" "$RIG_SCENARIO_DIR/after.txt"
rig_check "and the daemon stayed out of continuous mode" eval '! rig_daemon_notified " STATUS=Continuous$"'
