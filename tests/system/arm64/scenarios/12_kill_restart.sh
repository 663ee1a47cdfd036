# SPDX-License-Identifier: Apache-2.0
# arm64: `systemctl kill -s KILL rangefinderd` -> systemd restarts it (Restart=on-failure), Ready again with the history intact.
# shellcheck shell=bash disable=SC2016 # sourced after guest/lib.sh; eval '...' expands when its check runs
# rig-dataset: tests/data/exp2
# shellcheck source=../guest/service.sh
. "$RIG_SOURCE_DIR/tests/system/arm64/guest/service.sh"
rig_check "the service is up (active, running: READY=1 came)" a64_ready
before='' pid='' restarts=
a64_history before
a64_prop MainPID pid
a64_prop NRestarts restarts
echo "  before: pid $pid, NRestarts=$restarts, history: $before"
rig_check "the history has a reading to keep" test -n "$before"
rig_daemon_mark
rig_trace_mark "daemon start"
rig_check "systemctl kill -s KILL kills it" systemctl kill -s KILL "$A64_UNIT"
rig_check "systemd restarts it (NRestarts $restarts -> $((restarts + 1)))" \
    rig_wait_until 30 a64_prop_is NRestarts $((restarts + 1))
rig_check "and it is Ready again within 90 s (StatusText=Ready)" rig_wait_until 90 a64_status_ready
a64_show ActiveState SubState StatusText MainPID NRestarts Result
rig_check "as a new process" eval '! a64_prop_is MainPID "$pid"'
rig_check "the journal says why: the SIGKILL" \
    eval 'journalctl -b -u "$A64_UNIT" -o cat | grep -q "Main process exited, code=killed, status=9/KILL"'
rig_check "the LCD shows the Ready screen again" \
    rig_wait_until 20 rig_daemon_shows '^Ready         ▣▣$' '^Aim, press      $'
after=
a64_history after
echo "  after: $after"
rig_check "the history is intact (the same rows)" test "$after" = "$before"
rig_check "and passes PRAGMA integrity_check" \
    test "$(sqlite3 -readonly "$RIG_DAEMON_HISTORY" 'PRAGMA integrity_check')" = ok
rig_check "the cameras see exp2's 45 cm pairs" rig_feed_both --rows actual_cm=45.0 tests/data/exp2
rig_daemon_settle
rig_check "a press after the restart gives a reading" rig_daemon_press
rig_check "45 cm within 1.5 % (${RIG_DISTANCE:-none})" rig_within "${RIG_DISTANCE:-}" 45.0 1.5
rig_check "the LCD shows it" rig_daemon_shows '^4[45]\.[0-9] cm +✓$' '^±'
a64_history after
rig_check "stored after the rows from before the kill" test "${after#*;}" = "$before"
