# SPDX-License-Identifier: Apache-2.0
# arm64: a bad setting makes the service exit 78 naming it, and systemd does not restart it (RestartPreventExitStatus=78): no restart loop.
# shellcheck shell=bash disable=SC2016 # sourced after guest/lib.sh; eval '...' expands when its check runs
# shellcheck source=../guest/service.sh
. "$RIG_SOURCE_DIR/tests/system/arm64/guest/service.sh"
rig_check "the service is up (active, running: READY=1 came)" a64_ready
cp "$A64_SETTINGS" "$RIG_SCENARIO_DIR/good.toml"
# A typo an owner might make: pairs_per_reading misspelt.
sed -i 's/^pairs_per_reading = /pairs_per_readin = /' "$A64_SETTINGS"
rig_check "the settings now have the typo" grep -q '^pairs_per_readin = ' "$A64_SETTINGS"
rig_daemon_mark
rig_check "systemctl restart reports the failure" eval '! systemctl restart "$A64_UNIT"'
rig_check "the unit is failed" rig_wait_until 30 a64_prop_is ActiveState failed
rig_check "Result=exit-code" a64_prop_is Result exit-code
rig_check "the daemon exited 78" a64_prop_is ExecMainStatus 78
rig_check "the journal names the file, line and key" \
    rig_daemon_wait_for "$A64_SETTINGS:[0-9]+: .*pairs_per_readin" 10
rig_sleep 6 # three times RestartSec=2s
rig_check "6 s later it is still failed, NRestarts=0: no restart loop" \
    eval 'a64_prop_is ActiveState failed && a64_prop_is NRestarts 0'
a64_show ActiveState SubState Result ExecMainStatus NRestarts
rig_check "it was started once: one 'code=exited, status=78' in the journal since the restart" \
    test "$(tail -n +$((RIG_DAEMON_FROM + 1)) "$RIG_DAEMON_LOG" | grep -c 'code=exited, status=78')" = 1
cp "$RIG_SCENARIO_DIR/good.toml" "$A64_SETTINGS"
rig_check "with the setting put right it is Ready again" a64_restart
