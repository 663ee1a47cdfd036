# SPDX-License-Identifier: Apache-2.0
# Rig self-check: flipping the gpio-sim line's pull makes a falling and a rising edge that a
# GPIO character-device consumer (libgpiod 1.6's gpiomon) sees, and the trace records both.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
read -r chip offset < <(gpiofind "$RIG_GPIO_LINE_NAME")
rig_check "the line named $RIG_GPIO_LINE_NAME is $RIG_GPIO_CHIP_NAME offset $RIG_GPIO_LINE" \
    test "$chip $offset" = "$RIG_GPIO_CHIP_NAME $RIG_GPIO_LINE"
rig_check "the released button reads high" test "$(rig_gpio_value)" = 1

rig_spawn gpiomon gpiomon --num-events=2 --format='%e %o %s %n' "$chip" "$offset"
rig_check "gpiomon holds the line" rig_wait_until 10 rig_gpio_line_used gpiomon
rig_press
rig_sleep 0.2
rig_release
rig_check "gpiomon saw two edges and exited" rig_wait gpiomon 10
cat "$RIG_SCENARIO_DIR/gpiomon.log"
rig_check "the press is a falling edge, the release a rising one" \
    test "$(awk '{ printf "%s ", $1 }' "$RIG_SCENARIO_DIR/gpiomon.log")" = "0 1 "

rig_trace_save "$RIG_SCENARIO_DIR/edges.trace"
rig_gpio_edges "$RIG_SCENARIO_DIR/edges.trace" | tee "$RIG_SCENARIO_DIR/edges.txt"
rig_check "the trace has the falling then the rising edge" \
    test "$(awk '{ printf "%s ", $2 }' "$RIG_SCENARIO_DIR/edges.txt")" = "0 1 "
# gpiomon prints the kernel's event timestamps (CLOCK_MONOTONIC); the trace clock is "mono".
# They are taken microseconds apart, but TCG translates code the first time it runs, which
# has been seen to put 2 ms between them: hence 10 ms.
# shellcheck disable=SC2016 # awk's own fields
rig_check "the trace's edge times are gpiomon's event times (within 10 ms)" \
    awk 'NR == FNR { t[FNR] = $3 + $4 / 1e9; next } { d = $1 - t[FNR]; if (d < 0) d = -d; if (d > 0.01) bad = 1 }
         END { exit bad || FNR != 2 }' "$RIG_SCENARIO_DIR/gpiomon.log" "$RIG_SCENARIO_DIR/edges.txt"
