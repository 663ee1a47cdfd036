# SPDX-License-Identifier: Apache-2.0
# arm64: a 5 s press powers the guest off through logind, allowed by the package's polkit rule (run last by guest/main.sh; boot.sh checks the guest stopped by itself).
# shellcheck shell=bash disable=SC2016 # sourced after guest/lib.sh; eval '...' expands when its check runs
# Shutdown stops this unit with SIGTERM: the trap then checks what the guest said on the way
# down and writes the result line itself (the runner's tee may be gone by then).
# shellcheck source=../guest/service.sh
. "$RIG_SOURCE_DIR/tests/system/arm64/guest/service.sh"
trap '' PIPE
# Uptime, not the wall clock; a name of its own: the TERM trap may run inside rig_check,
# whose local t0 would hide a global one.
read -r a64_t0 _ </proc/uptime
a64_poweroff_result() {
    local now took reason=
    read -r now _ </proc/uptime
    took=$(awk -v a="$a64_t0" -v b="$now" 'BEGIN { printf "%d", (b - a) * 10 }')
    if [ -s "$RIG_SCENARIO_DIR/failed-checks" ]; then
        reason=$(head -n1 "$RIG_SCENARIO_DIR/failed-checks")
        echo "FAIL $RIG_SCENARIO_NAME ($((took / 10)).$((took % 10)) s): $reason" >>"$RIG_OUT/results.txt"
    else
        echo "PASS $RIG_SCENARIO_NAME ($((took / 10)).$((took % 10)) s)" >>"$RIG_OUT/results.txt"
    fi
    sync
}
a64_on_shutdown() {
    exec >>"$RIG_SCENARIO_DIR/output.log" 2>&1 # the runner's tee is stopped too
    local up _
    read -r up _ </proc/uptime
    echo "  SIGTERM at uptime $up s (the press began at $pressed s): systemd is stopping the guest program"
    rig_check "the LCD showed 'Powering off' while the button was held" \
        rig_daemon_showed "power-off press" '^Powering off' '^Release button'
    # The journal itself, not the follower's copy: shutdown stops the follower at the same
    # moment as this unit, so its last lines may never be written.
    rig_check "the daemon asked logind and was not refused" \
        eval 'journalctl -b -u "$A64_UNIT" -p warning -o cat | grep -q "power off requested (very long press)"'
    rig_check "logind is powering the system down (its journal)" \
        eval 'journalctl -b -u systemd-logind -o cat | grep -q "System is powering down"'
    journalctl -b -u systemd-logind -o cat | tail -n 5 | sed 's/^/  logind: /'
    a64_poweroff_result
    exit 0
}
trap a64_on_shutdown TERM

a64_journal_follow
rig_check "the service is up (active, running: READY=1 came)" a64_ready
rig_daemon_mark
rig_trace_mark "power-off press"
read -r pressed _ </proc/uptime
echo "A64_POWEROFF_PRESS $pressed" >>"$RIG_OUT/results.txt"
rig_press
rig_sleep 6
rig_release
# Nothing may come after the press but the shutdown: 60 s for it to stop this unit.
rig_wait_until 60 false
rig_fail "nothing stopped the guest within 60 s of the 5 s press"
line=''
rig_daemon_logged 'power off' line && echo "  daemon: $line"
a64_poweroff_result
