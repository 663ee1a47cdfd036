# SPDX-License-Identifier: Apache-2.0
# Daemon: the left camera unplugged (vivid's disconnect control) -> "Left camera lost" on the
# LCD and in the log, the daemon alive; it closes the lost camera, so vivid reconnects it, and
# the daemon takes it back without a restart: the Ready screen, then a reading works again.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# rig-dataset: tests/data/exp2
rig_check "the daemon runs" rig_daemon_up
rig_pid shared-daemon pid_before
rig_check "the cameras see exp2's 35 cm pairs" rig_feed_both --rows actual_cm=35.0 tests/data/exp2
rig_daemon_mark
rig_trace_mark "$RIG_SCENARIO_NAME unplug"
rig_check "vivid takes the disconnect" rig_camera_disconnect left
rig_check "the daemon logs the loss" rig_daemon_wait_for 'Camera: left camera lost: ' 10
rig_check "the appliance says so (STATUS=Left camera lost)" \
    rig_wait_until 10 rig_daemon_notified ' STATUS=Left camera lost$'
rig_check "and so does the LCD" \
    rig_daemon_showed "$RIG_SCENARIO_NAME unplug" '^Left camera lost$' '^Check USB cable'
rig_check "the daemon is alive" rig_alive shared-daemon
rc=0
rig_wait feeder-left 10 || rc=$?
rig_check "the left feeder lost its output node too (exit 3; got $rc)" test $rc -eq 3
rig_check "with every fd closed vivid reconnects the left camera" \
    rig_wait_until 20 rig_node_works "$RIG_LEFT_CAP"
rig_check "the daemon reopens it: 'left camera is back'" \
    rig_daemon_wait_for 'Camera: left camera is back' 20
rig_check "the appliance is ready again (STATUS=Ready)" \
    rig_wait_until 10 rig_daemon_notified ' STATUS=Ready$'
rig_check "the LCD is back to Ready" rig_daemon_shows '^Ready         ▣▣$'
rig_pid shared-daemon pid_after
# shellcheck disable=SC2154 # pid_before, pid_after: set by rig_pid
rig_check "the same daemon process (no restart)" test "$pid_before" = "$pid_after"
rig_daemon_timeline "$RIG_SCENARIO_NAME unplug" "$RIG_SCENARIO_DIR/timeline.txt"
cat "$RIG_SCENARIO_DIR/timeline.txt"
rig_check "the left feeder restarts on the reconnected node" \
    rig_feeder_start left --rows actual_cm=35.0 tests/data/exp2
rig_daemon_settle
rig_check "a press gives a reading again" rig_daemon_press
rig_check "35 cm within 1.5 % (${RIG_DISTANCE:-none})" rig_within "${RIG_DISTANCE:-0}" 35.0 1.5
rig_daemon_screen "$RIG_SCENARIO_DIR/screen.txt" >/dev/null
rig_screen_distance "$RIG_SCENARIO_DIR/screen.txt" lcd
rig_check "on the LCD too (${lcd:-none} cm)" rig_near "${lcd:-}" "${RIG_DISTANCE:-0}" 0.051
