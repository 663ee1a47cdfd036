# SPDX-License-Identifier: Apache-2.0
# Rig self-check: the LCD can be read back. HD44780 4-bit initialisation and "Hi", sent as a
# PCF8574 backpack takes them (P0=RS P2=EN P3=backlight P4-P7=D4-D7, one SMBus send-byte
# per port write: data and RS set up, EN high, EN low), decode from the trace to the text
# "Hi" with no protocol or timing violation.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# shellcheck disable=SC2154 # decoder: set by rig_lcd_decoder
rig_lcd_decoder decoder || rig_skip "the HD44780 decoder $decoder is not built yet"
bytes=()
nibble() { # nibble VALUE RS: the three port writes that latch it
    local port=$((($1 << 4) | 0x08 | $2))
    bytes+=("$(printf '0x%02x' $port)" "$(printf '0x%02x' $((port | 0x04)))" "$(printf '0x%02x' $port)")
}
byte() { nibble $(($1 >> 4)) "$2"; nibble $(($1 & 0x0f)) "$2"; }
bytes+=(0x08) # backlight on, EN low
nibble 3 0; nibble 3 0; nibble 3 0; nibble 2 0 # initialisation by instruction, then 4-bit
byte 0x28 0                                     # function set: 4-bit, two lines
byte 0x0c 0                                     # display on
byte 0x01 0                                     # clear
byte 0x06 0                                     # entry mode: increment
byte 0x48 1                                     # 'H'
byte 0x69 1                                     # 'i'
rig_check "${#bytes[@]} bytes go out on the LCD bus" rig_lcd_send "${bytes[@]}"
rig_trace_save "$RIG_SCENARIO_DIR/lcd.trace"
rig_check "the decoder finds no HD44780 protocol or timing violation" \
    rig_lcd_screen "$RIG_SCENARIO_DIR/lcd.trace" --box --strict >"$RIG_SCENARIO_DIR/screen.txt"
cat "$RIG_SCENARIO_DIR/screen.txt"
rig_check "the decoded screen's first row is 'Hi'" \
    test "$(sed -n 2p "$RIG_SCENARIO_DIR/screen.txt")" = "|Hi              |"
