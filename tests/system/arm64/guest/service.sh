# SPDX-License-Identifier: Apache-2.0
# The arm64 guest's helpers for the packaged service under systemd (sourced by its scenarios after guest/lib.sh).
# The kernel rig's shared-daemon helpers read $RIG_DAEMON_LOG: here a follower of the unit's
# journal writes it (a64_journal_follow), one line an entry, "PRIORITY-NAME MESSAGE", with
# reading entries as "Appliance: reading ..." as the daemon prints them on a terminal, so
# rig_daemon_press, rig_daemon_logged and rig_daemon_wait_for work unchanged. LCD checks
# (rig_daemon_shows ...) decode on the host (guest/lcd_decode_remote.sh).
# shellcheck shell=bash
A64_UNIT=rangefinderd.service
A64_SETTINGS=/etc/rangefinder/rangefinder.toml
A64_DROPIN=/etc/systemd/system/$A64_UNIT.d/rangefinder-ci-devices.conf
A64_VIVID_RULE=/etc/udev/rules.d/60-rangefinder-ci-vivid.rules
RIG_DAEMON_DIR=$RIG_OUT/daemon
RIG_DAEMON_LOG=$RIG_DAEMON_DIR/journal.log
RIG_DAEMON_HISTORY=/var/lib/rangefinder/history.db
# shellcheck disable=SC2034 # the scenarios run it
RIG_CLI=/usr/bin/rangefinder
mkdir -p "$RIG_DAEMON_DIR"

# a64_deb VAR: VAR=the package file the host put in the output share.
a64_deb() {
    local f
    for f in "$RIG_OUT"/deb/rangefinder_*_arm64.deb; do
        [ -f "$f" ] && printf -v "$1" '%s' "$f" && return 0
    done
    return 1
}
# a64_apt ARG...: apt-get without questions (the guest has no network: everything it installs
# is in the image or the .deb), its output in $RIG_SCENARIO_DIR/apt.log.
a64_apt() {
    echo "# apt-get $*" >>"$RIG_SCENARIO_DIR/apt.log"
    DEBIAN_FRONTEND=noninteractive apt-get -y -o Dpkg::Use-Pty=0 "$@" >>"$RIG_SCENARIO_DIR/apt.log" 2>&1
}

# a64_install: `apt-get install ./rangefinder_<ver>_arm64.deb` in the package's folder.
a64_install() {
    local deb
    a64_deb deb && (cd "${deb%/*}" && a64_apt install "./${deb##*/}")
}
# a64_in_groups USER GROUP...: USER is in every GROUP.
a64_in_groups() {
    local have g
    have=" $(id -nG "$1") " || return 1
    shift
    for g; do [[ $have == *" $g "* ]] || return 1; done
}

# a64_prop NAME VAR: VAR=the unit's property NAME (systemctl show).
a64_prop() {
    local _a64_v
    _a64_v=$(systemctl show -p "$1" --value "$A64_UNIT") || return 1
    printf -v "$2" '%s' "$_a64_v"
}
# a64_prop_is NAME VALUE: the unit's property NAME is VALUE now.
a64_prop_is() {
    local v
    a64_prop "$1" v && [ "$v" = "$2" ]
}
# a64_ready: the service is up: active (running), which a Type=notify unit is only after its
# READY=1. Its StatusText then says what it does (Ready, Showing ok, ...).
a64_ready() { a64_prop_is ActiveState active && a64_prop_is SubState running; }
# a64_status_ready: up, and the appliance's status is Ready (waiting for a press).
a64_status_ready() { a64_ready && a64_prop_is StatusText Ready; }
# a64_show PROPERTY...: prints them (for the output log).
a64_show() {
    local p
    p=$(IFS=,; echo "$*")
    systemctl show -p "$p" "$A64_UNIT" | sed 's/^/  /'
}

# a64_journal_follow: starts the journal follower (see the top), once; it runs on across
# scenarios (the runner stops it after the last one).
a64_journal_follow() {
    rig_alive journal && return 0
    # shellcheck disable=SC2016 # the script's arguments, expanded by its own bash
    setsid bash -c 'journalctl -b -u "$1" -f --no-tail -o json | jq --unbuffered -r "$2" >>"$3"' _ \
        "$A64_UNIT" '(["emerg","alert","critical","error","warning","notice","info","debug"][.PRIORITY | tonumber]) + " " +
            (if .RANGEFINDER_EVENT == "reading" then "Appliance: " else "" end) + (.MESSAGE | tostring)' \
        "$RIG_DAEMON_LOG" </dev/null >/dev/null 2>&1 &
    echo $! >"$RIG_STATE/shared/journal"
}

# a64_readings FILE: the unit's reading entries of this boot as JSON, one a line.
a64_readings() {
    journalctl -b -u "$A64_UNIT" -o json | jq -c 'select(.RANGEFINDER_EVENT == "reading")' >"$1"
}

# a64_settings: the settings for the guest's devices: the kernel rig's (rig_daemon_config:
# vivid's input, YUYV 640x480, the gpio-sim chip and line, the i2c-stub bus, 5 pairs a reading,
# no idle sleep), but with the package's own places for the history and the control socket.
a64_settings() { rig_daemon_config | sed -e '/^path = /d' -e '/^socket_path = /d'; }

# a64_configure: what an owner does after installing on hardware other than the Pi the
# package is set up for: the settings name the devices, and a drop-in lets the unit's
# DevicePolicy=closed open the GPIO chip and the I2C bus they are (the unit allows
# /dev/gpiochip0 and /dev/i2c-1; QEMU's virt machine has a PL061 as gpiochip0).
a64_configure() {
    a64_settings >"$A64_SETTINGS" || return 1
    mkdir -p "${A64_DROPIN%/*}"
    printf '[Service]\nDeviceAllow=%s rw\nDeviceAllow=%s rw\n' "$RIG_GPIO_CHIP" "$RIG_I2C_DEV" \
        >"$A64_DROPIN"
    systemctl daemon-reload
}

# a64_vivid_ports: vivid's capture nodes get the USB ports the package's udev rule names for
# the left and right cameras (ID_PATH, read from the installed 60-rangefinder.rules), in a
# rule that runs after 60-persistent-v4l.rules set the real ID_PATH and before the package's:
# the product's rule itself then makes /dev/rangefinder/left|right. Test-only, like vivid.
a64_vivid_ports() {
    local rules=/usr/lib/udev/rules.d/60-rangefinder.rules left right
    left=$(sed -n 's/.*ENV{ID_PATH}=="\([^"]*\)".*SYMLINK+="rangefinder\/left".*/\1/p' "$rules")
    right=$(sed -n 's/.*ENV{ID_PATH}=="\([^"]*\)".*SYMLINK+="rangefinder\/right".*/\1/p' "$rules")
    if [ -z "$left" ] || [ -z "$right" ]; then
        echo "no camera ports in $rules" >&2
        return 1
    fi
    cat >"$A64_VIVID_RULE" <<EOF
SUBSYSTEM=="video4linux", ATTR{name}=="vivid-000-vid-cap", ENV{ID_PATH}="$left"
SUBSYSTEM=="video4linux", ATTR{name}=="vivid-001-vid-cap", ENV{ID_PATH}="$right"
EOF
    udevadm control --reload && udevadm trigger --action=add --subsystem-match=video4linux &&
        udevadm settle --timeout=30
}
# a64_link_is SIDE NODE: /dev/rangefinder/SIDE resolves to NODE.
a64_link_is() { [ "$(readlink -f "/dev/rangefinder/$1")" = "$2" ]; }

# a64_restart: restarts the service and waits up to 90 s for StatusText=Ready; the LCD is decoded from
# here on (the "daemon start" trace mark) and the journal from here (rig_daemon_mark).
a64_restart() {
    rig_daemon_mark
    rig_trace_mark "daemon start"
    systemctl restart "$A64_UNIT" || return 1
    rig_wait_until 90 a64_status_ready
}
# a64_slow_camera_frames: vivid drops 90 % of its frames (the kernel rig's setting: under
# TCG the capture path would otherwise eat the guest's CPU).
a64_slow_camera_frames() {
    local side
    for side in left right; do
        rig_vivid_control "$side" "percentage_of_dropped_buffers=$RIG_VIVID_DROPPED_PCT" || return 1
    done
}
# a64_history VAR: VAR=the readings in the history, "id status distance" newest first, joined
# by ";" (sqlite3 read-only: the CLI loads OpenCV, 20 s a start under TCG here).
a64_history() {
    local _a64_h
    _a64_h=$(sqlite3 -separator ' ' "file:$RIG_DAEMON_HISTORY?mode=ro" \
        'SELECT id, status, distance_cm FROM readings ORDER BY id DESC' | paste -sd';' -) || return 1
    printf -v "$1" '%s' "$_a64_h"
}
