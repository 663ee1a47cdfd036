# SPDX-License-Identifier: Apache-2.0
# Daemon: the latency of a press, three times (40, 30, 40 cm: a result that draws the screen
# already shown writes no LCD byte, so each press differs from the last), from the trigger's
# edge interrupt to the last LCD byte of the result, from the kernel's own timestamps (the
# trace), beside the daemon's own figure for the same press (its log line: the edge event's
# timestamp to the end of its LCD update). Both run on CLOCK_MONOTONIC, so they must agree;
# under TCG both are inflated, and are printed as regression figures (rig-latency lines of the
# rig's summary).
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# shellcheck disable=SC2016 # the checks in single quotes are eval's to expand
# rig-dataset: tests/data/exp2
rig_check "the daemon runs" rig_daemon_up
i=0
for cm in 40.0 30.0 40.0; do
    i=$((i + 1))
    rig_check "the cameras see exp2's $cm cm pairs" rig_feed_both --rows actual_cm=$cm tests/data/exp2
    rig_check "press $i gives a reading" rig_daemon_press
    rig_check "press $i: the trace has its edge and the result's LCD bytes (kernel $RIG_KERNEL_MS ms)" \
        test "$RIG_KERNEL_MS" != none
    rig_check "press $i: under 10 s" rig_within "$RIG_KERNEL_MS" 5000 100
    # The daemon takes its figure after its last LCD write returned: a little later than
    # the trace's last byte, never earlier (1 ms for the two clocks' rounding).
    rig_check "press $i: the daemon's figure ($RIG_DAEMON_MS ms) is the kernel's or a little more" \
        awk -v k="$RIG_KERNEL_MS" -v d="$RIG_DAEMON_MS" 'BEGIN { exit !(d >= k - 1 && d <= k + 200) }'
    lcd=
    rig_daemon_screen "$RIG_SCENARIO_DIR/screen-$i.txt" >/dev/null
    rig_screen_distance "$RIG_SCENARIO_DIR/screen-$i.txt" lcd
    rig_check "press $i: the LCD shows $cm cm within 1.5 % (${lcd:-none}), saved" \
        eval 'rig_within "${lcd:-0}" $cm 1.5 && rig_daemon_shows " cm +✓$" "^±"'
done
