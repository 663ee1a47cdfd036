# SPDX-License-Identifier: Apache-2.0
# Daemon: rangefinderd starts on the rig's devices (both vivid cameras, the gpio-sim trigger,
# the i2c-stub LCD), says READY=1 over sd_notify, and its LCD, decoded from the I2C bus, goes
# from the splash to the Ready screen. It is the shared daemon the later 1?_daemon_ scenarios use.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# rig-dataset: tests/data/exp2
rig_check "both feeders loop exp2's 40 cm pairs" rig_feed_both --rows actual_cm=40.0 tests/data/exp2
rig_check "the daemon says READY=1 over sd_notify" rig_daemon_up
now=$EPOCHREALTIME
echo "  READY=1 came $(((${now/./} - ${RIG_DAEMON_STARTED_US:-${now/./}}) / 1000)) ms after the start"
rig_check "with STATUS=Starting beside it" rig_daemon_notified ' READY=1 STATUS=Starting$'
rig_check "it holds the trigger line" rig_wait_until 10 rig_gpio_line_used rangefinder
rig_check "it initialised the LCD ($RIG_I2C_DEV, 16x2)" \
    rig_daemon_logged "Lcd: hd44780 $RIG_I2C_DEV 0x27: 16x2 ready"
rig_check "the trigger is the gpio-sim line" rig_daemon_logged "Button: trigger: gpio "
rig_check "both cameras stream YUYV 640x480" rig_daemon_wait_for 'Camera: cameras streaming' 20
for side in left right; do
    rig_check "the $side camera streams from vivid" \
        rig_daemon_logged "/dev/rangefinder/$side: streaming YUYV 640x480 at [0-9.]+ fps from /dev/video[0-9]+ \\(vivid"
done
rig_check "STATUS=Ready follows" rig_wait_until 20 rig_daemon_notified ' STATUS=Ready$'
rig_check "the LCD shows the Ready screen (decoded strictly: no protocol violation)" \
    rig_wait_until 10 rig_daemon_shows '^Ready         ▣▣$' '^Aim, press      $'
rig_daemon_screen "$RIG_SCENARIO_DIR/screen.txt"
rig_daemon_timeline "daemon start" "$RIG_SCENARIO_DIR/timeline.txt"
cat "$RIG_SCENARIO_DIR/timeline.txt"
rig_check "the splash with the version came first" \
    rig_line_after "$RIG_SCENARIO_DIR/timeline.txt" 0 '^[0-9.]+\|rangefinder +\|v[0-9]'
rig_check "the daemon logged no error" eval '! rig_daemon_logged " (error|critical) "'
