# SPDX-License-Identifier: Apache-2.0
# Rig self-check: SMBus send-byte writes to the LCD's address on the i2c-stub bus show up,
# in order, as smbus_write trace lines.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
rig_check "i2cset sends 0x48 to $RIG_LCD_ADDR on bus $RIG_I2C_BUS" \
    i2cset -y "$RIG_I2C_BUS" "$RIG_LCD_ADDR" 0x48
rig_check "i2cset sends 0x0c after it" i2cset -y "$RIG_I2C_BUS" "$RIG_LCD_ADDR" 0x0c
grep smbus_write "$RIG_TRACE/trace"
rig_lcd_bytes | tee "$RIG_SCENARIO_DIR/bytes.txt"
rig_check "the trace shows exactly the bytes 48 0c" \
    test "$(awk '{ printf "%s ", $2 }' "$RIG_SCENARIO_DIR/bytes.txt")" = "48 0c "
