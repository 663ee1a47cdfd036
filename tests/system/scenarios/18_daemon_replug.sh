# SPDX-License-Identifier: Apache-2.0
# Daemon: a replug of both cameras with vivid reloaded under the running daemon. The left
# camera is unplugged (vivid's disconnect, its /dev/rangefinder link removed as udev does) and
# the right one streams on; then the right one goes too. vivid unloads, which it only does
# once every fd on its nodes is closed: the daemon closed both lost cameras. vivid is loaded
# again (the links come back), and both cameras return without a daemon restart.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# rig-dataset: tests/data/exp2
rig_check "the daemon runs" rig_daemon_up
rig_pid shared-daemon pid_before
rig_check "the cameras see exp2's 35 cm pairs" rig_feed_both --rows actual_cm=35.0 tests/data/exp2
rig_daemon_mark
rig_trace_mark "$RIG_SCENARIO_NAME unplug"
# Without the links the daemon's reopens fail (ENOENT) until the replug, so it cannot take a
# camera back between the unplug and the unload, as it does in 13_daemon_camera_lost.
rm -f /dev/rangefinder/left
rig_check "vivid takes the left disconnect" rig_camera_disconnect left
rig_check "the daemon logs the loss" rig_daemon_wait_for 'Camera: left camera lost: ' 10
rig_check "the appliance says so (STATUS=Left camera lost)" \
    rig_wait_until 10 rig_daemon_notified ' STATUS=Left camera lost$'
rig_check "its reopens fail while the link is gone" \
    rig_daemon_wait_for 'rangefinder/left: reopening failed: .*No such file or directory' 10
rig_check "the right camera streams on" eval '! rig_daemon_logged "right camera lost"'
rm -f /dev/rangefinder/right
rig_check "vivid takes the right disconnect" rig_camera_disconnect right
rig_check "the daemon logs that loss too" rig_daemon_wait_for 'Camera: right camera lost: ' 10
rig_check "the appliance says both are lost (STATUS=Cameras lost)" \
    rig_wait_until 10 rig_daemon_notified ' STATUS=Cameras lost$'
rig_check "and so does the LCD" \
    rig_daemon_showed "$RIG_SCENARIO_NAME unplug" '^Cameras lost' '^Check the cables'
rig_check "vivid unloads: the daemon closed every fd on both cameras" rig_vivid_unload 10
rig_check "the daemon is alive without its cameras" rig_alive shared-daemon
rig_trace_mark "$RIG_SCENARIO_NAME replug"
rig_check "vivid loads again, with the links" rig_vivid_load
for side in left right; do
    rig_check "the $side camera drops frames as before the reload" \
        rig_vivid_control "$side" percentage_of_dropped_buffers="$RIG_VIVID_DROPPED_PCT"
done
rig_check "the feeders loop the 35 cm pairs on the new nodes" \
    rig_feed_both --rows actual_cm=35.0 tests/data/exp2
for side in left right; do
    rig_check "the daemon reopens the $side camera: '$side camera is back'" \
        rig_daemon_wait_for "Camera: $side camera is back" 20
done
rig_check "the appliance is ready again (STATUS=Ready)" \
    rig_wait_until 10 rig_daemon_notified ' STATUS=Ready$'
rig_check "the LCD is back to Ready" rig_wait_until 10 rig_daemon_shows '^Ready         ▣▣$'
rig_pid shared-daemon pid_after
# shellcheck disable=SC2154 # pid_before, pid_after: set by rig_pid
rig_check "the same daemon process (no restart)" test "$pid_before" = "$pid_after"
rig_daemon_timeline "$RIG_SCENARIO_NAME unplug" "$RIG_SCENARIO_DIR/timeline.txt"
cat "$RIG_SCENARIO_DIR/timeline.txt"
rig_check "a press gives a reading again" rig_daemon_press
rig_check "35 cm within 1.5 % (${RIG_DISTANCE:-none})" rig_within "${RIG_DISTANCE:-0}" 35.0 1.5
rig_daemon_screen "$RIG_SCENARIO_DIR/screen.txt" >/dev/null
rig_screen_distance "$RIG_SCENARIO_DIR/screen.txt" lcd
rig_check "on the LCD too (${lcd:-none} cm)" rig_near "${lcd:-}" "${RIG_DISTANCE:-0}" 0.051
