# SPDX-License-Identifier: Apache-2.0
# Daemon: a press on the GPIO trigger, with the disc at a known distance in both cameras'
# frames (exp2: 30 and 45 cm), shows that distance on the LCD within the data tests' 1.5 %,
# logs the reading and stores it in the history (rangefinder history --json).
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
# shellcheck disable=SC2016 # the checks in single quotes are eval's to expand
# rig-dataset: tests/data/exp2
rig_check "the daemon runs" rig_daemon_up
logged=()
for cm in 30.0 45.0; do
    rig_check "the cameras see exp2's $cm cm pairs" rig_feed_both --rows actual_cm=$cm tests/data/exp2
    rig_check "a press gives a reading" rig_daemon_press
    rig_check "the reading is ok (${RIG_STATUS:-none}, ${RIG_DISTANCE:-no} cm)" \
        test "${RIG_STATUS:-none}" = ok
    logged+=("${RIG_DISTANCE:-none}")
    rig_daemon_screen "$RIG_SCENARIO_DIR/screen-$cm.txt"
    row0=$(rig_screen_row "$RIG_SCENARIO_DIR/screen-$cm.txt" 0)
    row1=$(rig_screen_row "$RIG_SCENARIO_DIR/screen-$cm.txt" 1)
    lcd=
    rig_screen_distance "$RIG_SCENARIO_DIR/screen-$cm.txt" lcd
    rig_check "the LCD shows $cm cm within 1.5 % ('$row0')" rig_within "$lcd" "$cm" 1.5
    rig_check "it is the logged distance, to one decimal (log: ${RIG_DISTANCE:-none})" \
        rig_near "$lcd" "${RIG_DISTANCE:-0}" 0.051
    rig_check "with the saved tick at the end of the row" eval '[[ $row0 =~ ^[0-9.]+\ cm\ +✓$ ]]'
    # The press takes up to $RIG_PAIRS_PER_READING pairs; a starved guest may give it fewer
    # before the reading's timeout, and the LCD must then say how many it had.
    n=
    [[ $RIG_READING =~ \ n=([0-9]+)/ ]] && n=${BASH_REMATCH[1]}
    rig_check "and the spread and the logged number of pairs below ('$row1', n=${n:-none} of at most $RIG_PAIRS_PER_READING)" \
        eval '[ -n "$n" ] && [ "$n" -ge 1 ] && [ "$n" -le $RIG_PAIRS_PER_READING ] && [[ $row1 =~ ^±[0-9.]+\ +n=$n$ ]]'
done

rig_check "rangefinder history --json lists the readings" \
    eval '"$RIG_CLI" history --db "$RIG_DAEMON_HISTORY" --json >"$RIG_SCENARIO_DIR/history.jsonl" &&
          test -s "$RIG_SCENARIO_DIR/history.jsonl"'
# Newest first: the last two readings are the two presses.
mapfile -t stored < <(jq -r '"\(.status) \(.distance_cm)"' "$RIG_SCENARIO_DIR/history.jsonl" | head -n2)
echo "  history: ${stored[1]:-none}; ${stored[0]:-none}"
rig_check "its two newest rows are the two readings, status ok (logged ${logged[*]})" \
    eval 'rig_within "${stored[1]#ok }" "${logged[0]}" 0.02 && rig_within "${stored[0]#ok }" "${logged[1]}" 0.02 &&
          [[ ${stored[0]} == ok* && ${stored[1]} == ok* ]]'
rig_check "the daemon is alive" rig_alive shared-daemon
