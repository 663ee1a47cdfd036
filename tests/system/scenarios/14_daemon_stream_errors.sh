# SPDX-License-Identifier: Apache-2.0
# Daemon: vivid's inject_fatal_streaming_error kills the left camera's stream, and the reopen
# that follows meets inject_vidioc_streamon_error (armed beforehand): the daemon shows the loss,
# retries through the failed VIDIOC_STREAMON, streams again without a restart, and a reading
# works again.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# rig-dataset: tests/data/exp2
rig_check "the daemon runs" rig_daemon_up
rig_pid shared-daemon pid_before
rig_check "the cameras see exp2's 35 cm pairs" rig_feed_both --rows actual_cm=35.0 tests/data/exp2
rig_daemon_mark
rig_trace_mark "$RIG_SCENARIO_NAME inject"
# The STREAMON error fires at the instance's next STREAMON, whichever node makes it: arm it
# while both streams run, then break them (the fatal error hits the feeder's output queue too).
rig_check "vivid arms a VIDIOC_STREAMON error on the left camera" \
    rig_vivid_control left inject_vidioc_streamon_error=1
rig_check "and takes a fatal streaming error" rig_vivid_control left inject_fatal_streaming_error=1
rig_check "the daemon sees the stream die (POLLERR)" \
    rig_daemon_wait_for 'rangefinder/left: camera lost: .*POLLERR' 10
rig_check "the appliance says the camera is lost" \
    rig_wait_until 10 rig_daemon_notified ' STATUS=Left camera lost$'
rig_check "and so does the LCD" rig_daemon_showed "$RIG_SCENARIO_NAME inject" '^Left camera lost$'
rig_check "its reopen meets the injected error (VIDIOC_STREAMON: Invalid argument)" \
    rig_daemon_wait_for 'rangefinder/left: reopening failed: .*VIDIOC_STREAMON: Invalid argument' 10
rig_check "the next reopen streams" rig_daemon_wait_for 'rangefinder/left: camera back after a loss' 10
rig_check "'left camera is back'" rig_daemon_wait_for 'Camera: left camera is back' 10
rig_check "the appliance is ready again (STATUS=Ready)" \
    rig_wait_until 10 rig_daemon_notified ' STATUS=Ready$'
rig_check "the LCD is back to Ready" rig_daemon_shows '^Ready         ▣▣$'
rig_pid shared-daemon pid_after
# shellcheck disable=SC2154 # pid_before, pid_after: set by rig_pid
rig_check "the same daemon process (no restart)" test "$pid_before" = "$pid_after"
rig_daemon_timeline "$RIG_SCENARIO_NAME inject" "$RIG_SCENARIO_DIR/timeline.txt"
cat "$RIG_SCENARIO_DIR/timeline.txt"
rig_feeder_stop left
rig_check "the left feeder restarts" rig_feeder_start left --rows actual_cm=35.0 tests/data/exp2
rig_daemon_settle
rig_check "a press gives a reading again" rig_daemon_press
rig_check "35 cm within 1.5 % (${RIG_DISTANCE:-none})" rig_within "${RIG_DISTANCE:-0}" 35.0 1.5
rig_check "the right camera never stopped" eval '! rig_daemon_logged "right camera lost"'
