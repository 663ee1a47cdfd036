# SPDX-License-Identifier: Apache-2.0
# Daemon: the latency of a press, three times at 40 cm: from the trigger's edge interrupt to
# the last LCD byte of the result, from the kernel's own timestamps (the trace), beside the
# daemon's own figure for the same press (its log line: the edge event's timestamp to the end
# of its LCD update). Both run on CLOCK_MONOTONIC, so they must agree; under TCG both are
# inflated, and are printed as regression figures (rig-latency lines of the rig's summary).
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# rig-dataset: tests/data/exp2
rig_check "the daemon runs" rig_daemon_up
rig_check "the cameras see exp2's 40 cm pairs" rig_feed_both --rows actual_cm=40.0 tests/data/exp2
for i in 1 2 3; do
    rig_check "press $i gives a reading" rig_daemon_press
    rig_check "press $i: the trace has its edge and the result's LCD bytes (kernel $RIG_KERNEL_MS ms)" \
        test "$RIG_KERNEL_MS" != none
    rig_check "press $i: under 10 s" rig_within "$RIG_KERNEL_MS" 5000 100
    # The daemon takes its figure after its last LCD write returned: a little later than
    # the trace's last byte, never earlier (1 ms for the two clocks' rounding).
    rig_check "press $i: the daemon's figure ($RIG_DAEMON_MS ms) is the kernel's or a little more" \
        awk -v k="$RIG_KERNEL_MS" -v d="$RIG_DAEMON_MS" 'BEGIN { exit !(d >= k - 1 && d <= k + 200) }'
    rig_check "press $i: the LCD shows 40 cm within 1.5 %, saved" \
        rig_daemon_shows '^(39\.[4-9]|40\.[0-6]) cm +✓$' '^±'
    rig_sleep 0.3
done
