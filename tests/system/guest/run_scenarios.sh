#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The kernel rig's guest program (run by /init in the chroot of the host root): prepares the
# devices once, then runs each scenario in turn with a timeout, writing PASS/FAIL/SKIP lines to
# $RIG_OUT/results.txt and each scenario's output to $RIG_OUT/<scenario>/.
set -u
# shellcheck disable=SC1091 # written by rig.sh for each run; /init exported RIG_OUT
. "$RIG_OUT/rig.env"
export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
export HOME=/root LANG=C.UTF-8
guest_dir=$RIG_SOURCE_DIR/tests/system/guest
# shellcheck source=lib.sh
. "$guest_dir/lib.sh"
results=$RIG_OUT/results.txt
: >"$results"

# seconds since START (an $EPOCHREALTIME), to 0.1 s, without a fork
since() {
    local us=$((${EPOCHREALTIME/./} - ${1/./}))
    printf '%d.%d' $((us / 1000000)) $((us % 1000000 / 100000))
}
read -r boot _ </proc/uptime
echo "rig-timing boot $boot s (kernel start to the chroot)" | tee -a "$results"

t=$EPOCHREALTIME
if ! rig_devices_setup >"$RIG_OUT/setup.log" 2>&1; then
    cat "$RIG_OUT/setup.log"
    for s in $RIG_SCENARIOS; do
        echo "FAIL $(basename "$s" .sh) (device setup failed: see setup.log)" | tee -a "$results"
    done
    exit 1
fi
echo "rig-timing device setup $(since "$t") s" | tee -a "$results"

for s in $RIG_SCENARIOS; do
    name=$(basename "$s" .sh)
    export RIG_SCENARIO_DIR=$RIG_OUT/$name RIG_SCENARIO_NAME=$name
    mkdir -p "$RIG_SCENARIO_DIR"
    t=$EPOCHREALTIME
    reason=
    skip=
    # shellcheck disable=SC1091 # written by lib.sh's rig_env_set
    . "$RIG_STATE/devices.env" # a scenario may have reloaded a device
    if ! rig_devices_ensure >"$RIG_SCENARIO_DIR/ensure.log" 2>&1; then
        reason="devices could not be restored: $(tail -n1 "$RIG_SCENARIO_DIR/ensure.log")"
    else
        # The shared daemon's LCD is decoded from its first byte: no clearing while it runs
        # (nor ever with RIG_KEEP_TRACE=1: the arm64 guest's service runs across scenarios).
        rig_alive shared-daemon || [ "${RIG_KEEP_TRACE:-0}" = 1 ] || rig_trace_clear
        rig_trace_mark "scenario $name"
        rig_lines "$RIG_DAEMON_LOG" daemon_from
        echo "--- $name"
        # shellcheck disable=SC2016 # the scenario's own bash expands its script
        timeout -k 3 "$RIG_SCENARIO_TIMEOUT" bash -c \
            '. "$1"; . "$2"' _ "$guest_dir/lib.sh" "$s" 2>&1 | tee "$RIG_SCENARIO_DIR/output.log"
        rc=${PIPESTATUS[0]}
        rig_trace_since "scenario $name" "$RIG_SCENARIO_DIR/trace.txt"
        rig_stop_all
        # shellcheck disable=SC2154 # daemon_from: set by rig_lines
        [ -f "$RIG_DAEMON_LOG" ] &&
            tail -n +$((daemon_from + 1)) "$RIG_DAEMON_LOG" >"$RIG_SCENARIO_DIR/shared-daemon.log"
        if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
            reason="timed out after $RIG_SCENARIO_TIMEOUT s"
        elif [ "$rc" -eq 77 ] && [ -s "$RIG_SCENARIO_DIR/skipped" ]; then
            skip=$(head -n1 "$RIG_SCENARIO_DIR/skipped")
            [ ! -e "$RIG_SCENARIO_DIR/skip-expected" ] || skip="expected: $skip"
        elif [ -s "$RIG_SCENARIO_DIR/failed-checks" ]; then
            reason="$(head -n1 "$RIG_SCENARIO_DIR/failed-checks")"
            n=$(wc -l <"$RIG_SCENARIO_DIR/failed-checks")
            [ "$n" -gt 1 ] && reason="$reason (and $((n - 1)) more)"
        elif [ "$rc" -ne 0 ]; then
            reason="exit status $rc"
        fi
    fi
    took=$(since "$t")
    if [ -n "$skip" ]; then
        echo "SKIP $name (${took} s): $skip" | tee -a "$results"
    elif [ -z "$reason" ]; then
        echo "PASS $name (${took} s)" | tee -a "$results"
    else
        echo "FAIL $name (${took} s): $reason" | tee -a "$results"
    fi
done
if rig_alive shared-daemon; then
    rig_daemon_stop 10
    echo "rig: the shared daemon stopped after the last scenario (exit status $?)"
fi
for f in "$RIG_STATE"/shared/*; do [ -e "$f" ] && rig_stop "${f##*/}"; done
[ -f "$RIG_OUT/latency.txt" ] && sed 's/^/rig-latency /' "$RIG_OUT/latency.txt" >>"$results"
read -r total _ </proc/uptime
echo "rig-timing guest total $total s" | tee -a "$results"
sync
