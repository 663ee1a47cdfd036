# SPDX-License-Identifier: Apache-2.0
# arm64: a gpio-sim press shows the distance of the injected 30 cm frames on the LCD, and the journal has one reading entry with the RANGEFINDER_* fields.
# shellcheck shell=bash disable=SC2016 # sourced after guest/lib.sh; eval '...' expands when its check runs
# rig-dataset: tests/data/exp2
# shellcheck source=../guest/service.sh
. "$RIG_SOURCE_DIR/tests/system/arm64/guest/service.sh"
rig_check "the service is Ready" a64_ready
rig_check "the cameras see exp2's 30 cm pairs" rig_feed_both --rows actual_cm=30.0 tests/data/exp2
rig_daemon_settle
rig_check "a press gives a reading" rig_daemon_press
rig_check "the reading is ok" test "${RIG_DISTANCE:+ok}" = ok
rig_daemon_screen "$RIG_SCENARIO_DIR/screen.txt"
row0=$(rig_screen_row "$RIG_SCENARIO_DIR/screen.txt" 0)
row1=$(rig_screen_row "$RIG_SCENARIO_DIR/screen.txt" 1)
lcd=
rig_screen_distance "$RIG_SCENARIO_DIR/screen.txt" lcd
rig_check "the LCD shows 30 cm within 1.5 % ('$row0')" rig_within "$lcd" 30.0 1.5
rig_check "it is the journal's distance, to one decimal (${RIG_DISTANCE:-none})" \
    rig_near "$lcd" "${RIG_DISTANCE:-0}" 0.051
rig_check "with the saved tick" eval '[[ $row0 =~ ^[0-9.]+\ cm\ +✓$ ]]'
rig_check "and the spread and the $RIG_PAIRS_PER_READING pairs below ('$row1')" \
    eval '[[ $row1 =~ ^±[0-9.]+\ +n=$RIG_PAIRS_PER_READING$ ]]'

a64_readings "$RIG_SCENARIO_DIR/readings.jsonl"
rig_check "journalctl -u rangefinderd -o json has one reading entry" \
    test "$(wc -l <"$RIG_SCENARIO_DIR/readings.jsonl")" = 1
jq -r 'to_entries[] | select(.key | startswith("RANGEFINDER_")) | "  \(.key)=\(.value)"' \
    "$RIG_SCENARIO_DIR/readings.jsonl"
for f in STATUS DISTANCE_CM STDDEV_CM STDERR_CM PAIRS MEASURED LEFT_AREA RIGHT_AREA LATENCY_MS \
    SKEW_MS METHOD HISTORY_ID; do
    rig_check "it has RANGEFINDER_$f" \
        jq -e "has(\"RANGEFINDER_$f\")" "$RIG_SCENARIO_DIR/readings.jsonl" >/dev/null
done
field() { jq -r ".RANGEFINDER_$1" "$RIG_SCENARIO_DIR/readings.jsonl"; }
rig_check "RANGEFINDER_STATUS=ok" test "$(field STATUS)" = ok
rig_check "RANGEFINDER_DISTANCE_CM is the LCD's ($(field DISTANCE_CM))" rig_near "$(field DISTANCE_CM)" "$lcd" 0.051
rig_check "RANGEFINDER_PAIRS=$RIG_PAIRS_PER_READING" test "$(field PAIRS)" = "$RIG_PAIRS_PER_READING"
rig_check "logged by the unit, as rangefinder" \
    test "$(jq -r '"\(._SYSTEMD_UNIT) \(._UID)"' "$RIG_SCENARIO_DIR/readings.jsonl")" = \
    "$A64_UNIT $(id -u rangefinder)"
history=
rig_check "the history holds it (rangefinder history --json)" a64_history history
echo "  history: $history"
read -r hid hstatus hcm <<<"${history%%;*}"
newest() { [ "$hid" = "$(field HISTORY_ID)" ] && [ "$hstatus" = ok ] && rig_near "$hcm" "$(field DISTANCE_CM)" 0.001; }
rig_check "its newest row is that reading (id $(field HISTORY_ID), ok, the same distance)" newest
