#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the build into a staging folder (DESTDIR) and checks that the unit's ExecStart and
# --config name files that were installed, and that every service file is in place.
set -euo pipefail
build=$1 prefix=$2 bindir=$3 sysconfdir=$4 unitdir=$5 udevdir=$6
stage=$(mktemp -d)
trap 'rm -rf "$stage"' EXIT
DESTDIR=$stage cmake --install "$build" >/dev/null
fail=0
need() { [ -e "$stage$1" ] || { echo "install_layout: missing $1"; fail=1; }; }
need "$bindir/rangefinder"
need "$bindir/rangefinderd"
need "$sysconfdir/rangefinder/rangefinder.toml"
need "$unitdir/rangefinderd.service"
need "$prefix/lib/sysusers.d/rangefinder.conf"
need "$prefix/lib/tmpfiles.d/rangefinder.conf"
need "$udevdir/60-rangefinder.rules"
need "$prefix/share/polkit-1/rules.d/50-rangefinder-poweroff.rules"
unit=$stage$unitdir/rangefinderd.service
if [ -f "$unit" ]; then
    exec_line=$(grep '^ExecStart=' "$unit")
    for path in $(echo "${exec_line#ExecStart=}" | tr ' ' '\n' | grep '^/'); do
        need "$path"
    done
fi
[ $fail -eq 0 ] && echo "install_layout: every file in place under $prefix ($sysconfdir)"
exit $fail
