# SPDX-License-Identifier: Apache-2.0
# Daemon: the end of the shared daemon's run. Its watchdog keep-alives kept coming, every
# reading it logged is in the history (the latency figures of each press get the history's
# own, taken when the reading was committed), SIGTERM stops it cleanly (exit 0, STOPPING=1),
# it leaves no camera open (vivid unloads) and a history that passes PRAGMA integrity_check.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
rig_check "the daemon runs" rig_daemon_up
# shellcheck disable=SC2034 # rig_daemon_notified reads it: every message since the start
RIG_NOTIFY_FROM=0
rig_check "its sd_notify WATCHDOG=1 keep-alives came (WATCHDOG_USEC=$RIG_WATCHDOG_USEC)" \
    rig_daemon_notified '^[0-9.]+ WATCHDOG=1$'
echo "  $(grep -c 'WATCHDOG=1' "$RIG_DAEMON_NOTIFY") keep-alives in all"

# sqlite3 rather than rangefinder history (11_daemon_distance reads it so): the CLI links
# OpenCV and takes seconds to start under TCG.
sqlite3 -separator ' ' "file:$RIG_DAEMON_HISTORY?mode=ro" \
    'SELECT id, status, latency_ms FROM readings ORDER BY id' \
    >"$RIG_SCENARIO_DIR/history.txt"
grep 'Appliance: reading ' "$RIG_DAEMON_LOG" | grep -v 'NOT SAVED' >"$RIG_SCENARIO_DIR/readings.txt"
rig_lines "$RIG_SCENARIO_DIR/history.txt" stored
rig_lines "$RIG_SCENARIO_DIR/readings.txt" logged
# shellcheck disable=SC2154 # logged, stored: set by rig_lines
rig_check "every saved reading it logged is in the history ($logged logged, $stored stored)" \
    test "$stored" -eq "$logged" -a "$logged" -gt 0
# The k-th logged reading is the k-th row: add the history's figure to each press's line.
if [ -f "$RIG_OUT/latency.txt" ]; then
    awk 'FILENAME == ARGV[1] { latency[FNR] = $3; next }
         FILENAME == ARGV[2] { sub(/.*Appliance: /, ""); k[$0] = FNR; next }
         { i = index($0, " | "); text = substr($0, i + 3); h = (text in k) ? latency[k[text]] : ""
           if (i && h != "" && h != "null") $0 = substr($0, 1, i - 1) ", history " sprintf("%.1f", h) " ms | " text
           print }' "$RIG_SCENARIO_DIR/history.txt" "$RIG_SCENARIO_DIR/readings.txt" \
        "$RIG_OUT/latency.txt" >"$RIG_SCENARIO_DIR/latency.txt"
    cat "$RIG_SCENARIO_DIR/latency.txt"
    mv "$RIG_SCENARIO_DIR/latency.txt" "$RIG_OUT/latency.txt"
fi

rig_daemon_mark
rc=0
rig_daemon_stop 15 || rc=$?
rig_check "SIGTERM stops it with exit status 0 (got $rc)" test $rc -eq 0
rig_check "it said STOPPING=1" rig_daemon_notified ' STOPPING=1'
rig_check "it logged its stop" rig_daemon_logged 'rangefinderd stopping'
rig_check "it closed every camera: vivid unloads" rig_vivid_unload 5
rig_check "it closed the LCD bus: i2c-stub unloads" modprobe -r i2c-stub
rig_check "the history passes PRAGMA integrity_check" \
    test "$(sqlite3 "$RIG_DAEMON_HISTORY" 'PRAGMA integrity_check')" = ok
