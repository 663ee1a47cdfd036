# SPDX-License-Identifier: Apache-2.0
# Daemon: a press with no red disc in the frames (the negatives without a target: an empty
# scene, orange only, dim light) shows the no-target screen and logs a no_target reading.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# rig-dataset: tests/data/negatives
rig_check "the daemon runs" rig_daemon_up
rig_check "the cameras see the no-target negatives" \
    rig_feed_both --rows expect=no_target tests/data/negatives
rig_check "a press gives a reading" rig_daemon_press
# shellcheck disable=SC2016 # eval expands it
rig_check "it is no_target ('${RIG_READING#*Appliance: }')" eval '[[ $RIG_READING == *"reading no_target "* ]]'
rig_check "the LCD says so" rig_daemon_shows '^No red target   $' '^Aim at the disc $'
cat "$RIG_STATE/screen.txt"
rig_check "the daemon is alive" rig_alive shared-daemon
