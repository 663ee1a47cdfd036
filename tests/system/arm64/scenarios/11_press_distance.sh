# SPDX-License-Identifier: Apache-2.0
# arm64: a gpio-sim press shows the distance of the injected 30 cm frames on the LCD, and the journal has one reading entry with the RANGEFINDER_* fields.
# shellcheck shell=bash disable=SC2016 # sourced after guest/lib.sh; eval '...' expands when its check runs
# rig-dataset: tests/data/exp2
# shellcheck source=../guest/service.sh
. "$RIG_SOURCE_DIR/tests/system/arm64/guest/service.sh"
rig_check "the service is up (active, running: READY=1 came)" a64_ready
rig_check "the cameras see exp2's 30 cm pairs" rig_feed_both --rows actual_cm=30.0 tests/data/exp2
rig_daemon_settle
rig_check "a press gives a reading" rig_daemon_press
rig_check "the reading is ok (${RIG_STATUS:-none}, ${RIG_DISTANCE:-no} cm)" test "${RIG_STATUS:-none}" = ok
rig_daemon_screen "$RIG_SCENARIO_DIR/screen.txt"
row0=$(rig_screen_row "$RIG_SCENARIO_DIR/screen.txt" 0)
row1=$(rig_screen_row "$RIG_SCENARIO_DIR/screen.txt" 1)
lcd=
rig_screen_distance "$RIG_SCENARIO_DIR/screen.txt" lcd
rig_check "the LCD shows 30 cm within 1.5 % ('$row0')" rig_within "$lcd" 30.0 1.5
rig_check "it is the journal's distance, to one decimal (${RIG_DISTANCE:-none})" \
    rig_near "$lcd" "${RIG_DISTANCE:-0}" 0.051
rig_check "with the saved tick" eval '[[ $row0 =~ ^[0-9.]+\ cm\ +✓$ ]]'
# n: the pairs the reading averaged, at most pairs_per_reading (5): under TCG on a loaded
# host the guest may measure fewer within [measure] timeout_ms.
n=
[[ $row1 =~ ^±[0-9.]+\ +n=([1-5])$ ]] && n=${BASH_REMATCH[1]}
rig_check "and the spread and the pairs below ('$row1', n <= $RIG_PAIRS_PER_READING)" test -n "$n"

a64_readings "$RIG_SCENARIO_DIR/readings.jsonl"
rig_check "journalctl -u rangefinderd -o json has one reading entry" \
    test "$(wc -l <"$RIG_SCENARIO_DIR/readings.jsonl")" = 1
# One jq for every field (each program started costs seconds under TCG): the fields the
# README lists that the entry lacks, then the values the checks compare.
fields='["STATUS","DISTANCE_CM","STDDEV_CM","STDERR_CM","PAIRS","MEASURED","LEFT_AREA","RIGHT_AREA","LATENCY_MS","SKEW_MS","METHOD","HISTORY_ID"]'
read -r missing status cm pairs unit uid id < <(jq -r --argjson f "$fields" \
    '. as $e | ([$f[] | "RANGEFINDER_" + . | select(. as $k | $e | has($k) | not)] | join(",") | if . == "" then "none" else . end),
     .RANGEFINDER_STATUS, .RANGEFINDER_DISTANCE_CM, .RANGEFINDER_PAIRS, ._SYSTEMD_UNIT, ._UID,
     .RANGEFINDER_HISTORY_ID' "$RIG_SCENARIO_DIR/readings.jsonl" | paste -sd' ' -)
jq -r 'to_entries[] | select(.key | startswith("RANGEFINDER_")) | "  \(.key)=\(.value)"' \
    "$RIG_SCENARIO_DIR/readings.jsonl" | paste -sd' ' -
rig_check "it has every RANGEFINDER_* field of the README (missing: ${missing:-?})" test "$missing" = none
rig_check "RANGEFINDER_STATUS=ok" test "$status" = ok
rig_check "RANGEFINDER_DISTANCE_CM is the LCD's ($cm)" rig_near "$cm" "$lcd" 0.051
rig_check "RANGEFINDER_PAIRS is the LCD's n ($pairs)" test "$pairs" = "$n"
rig_check "logged by the unit ($unit), as rangefinder (uid $uid)" \
    test "$unit $uid" = "$A64_UNIT $(id -u rangefinder)"
rig_check "rangefinder history --json (the packaged CLI) lists it" \
    eval '"$RIG_CLI" history --db "$RIG_DAEMON_HISTORY" --json --limit 1 >"$RIG_SCENARIO_DIR/history.jsonl"'
read -r hid hstatus hcm < <(jq -r '"\(.id) \(.status) \(.distance_cm)"' "$RIG_SCENARIO_DIR/history.jsonl")
echo "  history: ${hid:-none} ${hstatus:-} ${hcm:-}"
newest() { [ "$hid" = "$id" ] && [ "$hstatus" = ok ] && rig_near "$hcm" "$cm" 0.001; }
rig_check "as its newest row: the journal's id $id, ok, the same distance" newest
