# SPDX-License-Identifier: Apache-2.0
# Daemon: the LCD's I2C adapter goes away (i2c-stub unloaded between two updates: the driver
# opens /dev/i2c-N per update, so nothing pins it) -> a press still measures, the daemon logs
# "LCD/I2C error" and goes on; once i2c-stub is back its retry initialises the LCD again and
# the screen shows the reading.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# rig-dataset: tests/data/exp2
rig_check "the daemon runs" rig_daemon_up
rig_check "the cameras see exp2's 40 cm pairs" rig_feed_both --rows actual_cm=40.0 tests/data/exp2
bus=$RIG_I2C_DEV
rig_check "i2c-stub unloads while the daemon runs (it holds no $bus between updates)" \
    rig_wait_until 5 modprobe -r i2c-stub
rig_check "$bus is gone" test ! -e "$bus"
rig_daemon_mark
rig_check "a press still gives a reading" rig_daemon_press
rig_check "it is ok (${RIG_STATUS:-none})" test "${RIG_STATUS:-none}" = ok
rig_check "40 cm within 1.5 % (${RIG_DISTANCE:-none})" rig_within "${RIG_DISTANCE:-0}" 40.0 1.5
rig_check "the daemon logs the LCD/I2C error" rig_daemon_wait_for "Lcd: LCD/I2C error: hd44780 $bus" 5
rig_check "the daemon is alive" rig_alive shared-daemon
rig_trace_mark "$RIG_SCENARIO_NAME reload"
rig_check "i2c-stub is back" rig_i2c_setup
rig_check "at the same $bus" test "$RIG_I2C_DEV" = "$bus"
rig_check "the daemon's retry brings the LCD back" rig_daemon_wait_for 'display works again' 10
rig_check "and the LCD shows the reading again, with the saved tick" \
    rig_daemon_shows ' cm +✓$' '^±'
cat "$RIG_STATE/screen.txt"
rig_screen_distance "$RIG_STATE/screen.txt" lcd
rig_check "the logged one (${lcd:-none} cm)" rig_near "${lcd:-}" "${RIG_DISTANCE:-0}" 0.051
