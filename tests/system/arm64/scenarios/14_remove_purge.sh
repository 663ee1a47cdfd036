# SPDX-License-Identifier: Apache-2.0
# arm64: `apt-get remove` stops the service and keeps the history and settings, installing again brings both back; `purge` removes them; a last install leaves it Ready.
# shellcheck shell=bash disable=SC2016 # sourced after guest/lib.sh; eval '...' expands when its check runs
# shellcheck source=../guest/service.sh
. "$RIG_SOURCE_DIR/tests/system/arm64/guest/service.sh"
before=
a64_history before
echo "  history before: $before"
rig_check "the history has readings" test -n "$before"
rig_check "apt-get remove rangefinder" a64_apt remove rangefinder
rig_check "stops the daemon" eval '! pgrep -x rangefinderd >/dev/null'
rig_check "and removes the unit" eval '! a64_prop_is LoadState loaded'
rig_check "the history is kept" test -f "$RIG_DAEMON_HISTORY"
rig_check "and the settings (a conffile)" grep -q "^device = \"$RIG_I2C_DEV\"" "$A64_SETTINGS"

rig_daemon_mark
rig_trace_mark "daemon start"
rig_check "installing again" a64_install
rig_check "starts it with the kept settings: Ready within 90 s" rig_wait_until 90 a64_status_ready
after=
a64_history after
echo "  history after: $after"
rig_check "with the history as it was" test "$after" = "$before"
rig_check "the LCD shows the Ready screen" \
    rig_wait_until 20 rig_daemon_shows '^Ready         ▣▣$' '^Aim, press      $'

rig_check "apt-get purge rangefinder" a64_apt purge rangefinder
rig_check "stops the daemon" eval '! pgrep -x rangefinderd >/dev/null'
rig_check "removes the history and the state directory" test ! -e /var/lib/rangefinder
rig_check "and the settings" test ! -e "$A64_SETTINGS"

# For the power-off that comes last: installed again and set up, a fresh history.
rig_check "installed once more" a64_install
rig_check "set up for the guest's devices" a64_configure
rig_check "Ready again" a64_restart
a64_history after
rig_check "with an empty history" test -z "$after"
