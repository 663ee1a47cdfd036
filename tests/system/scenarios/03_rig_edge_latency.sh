# SPDX-License-Identifier: Apache-2.0
# Rig self-check: the GPIO-edge-to-last-LCD-byte latency from the kernel's timestamps. A
# responder waits for the press with gpiomon (both edges, as the Button asks, so the kernel
# reads the level), sleeps 300 ms and writes two bytes: the figure must be a little over 300 ms.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
read -r chip offset < <(gpiofind "$RIG_GPIO_LINE_NAME")
rig_spawn responder bash -c "gpiomon --num-events=1 $chip $offset &&
    sleep 0.3 && i2cset -y $RIG_I2C_BUS $RIG_LCD_ADDR 0x41 && i2cset -y $RIG_I2C_BUS $RIG_LCD_ADDR 0x42"
rig_check "the responder holds the line" rig_wait_until 10 rig_gpio_line_used gpiomon
rig_press
rig_check "the responder answered the press" rig_wait responder 10
rig_release
rig_trace_save "$RIG_SCENARIO_DIR/latency.trace"
rig_edge_latency "$RIG_SCENARIO_DIR/latency.trace" | tee "$RIG_SCENARIO_DIR/latency.txt"
ms=$(sed -n 's/.*latency \([0-9.]*\) ms (2 bytes).*/\1/p' "$RIG_SCENARIO_DIR/latency.txt")
rig_check "one press, two LCD bytes, latency from 300 ms to 10 s (got ${ms:-none} ms)" \
    awk -v ms="${ms:-0}" 'BEGIN { exit !(ms >= 300 && ms < 10000) }'
