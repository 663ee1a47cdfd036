#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs as root inside a throwaway chroot (check_deb.sh lifecycle): installs the package, then an
# upgrade, remove, install again and purge, printing a PASS or FAIL line for each promise.
set -uo pipefail
deb=$1 version=$2
failed=0
check() { # check "what" command...
    local what=$1
    shift
    if "$@" >/dev/null 2>&1; then echo "PASS $what"; else echo "FAIL $what"; failed=1; fi
}
# shellcheck disable=SC2317 # called through check
apt_do() { DEBIAN_FRONTEND=noninteractive apt-get -y -q -o Dpkg::Use-Pty=0 "$@" >/tmp/apt.log 2>&1 ||
    { cat /tmp/apt.log; return 1; }; }
state=/var/lib/rangefinder conf=/etc/rangefinder/rangefinder.toml
# shellcheck disable=SC2317 # called through check
status() { dpkg-query -W -f='${db:Status-Abbrev}' rangefinder 2>/dev/null | tr -d ' '; }

check "install: apt-get install ./$(basename "$deb")" apt_do install "$deb"
check "install: user rangefinder, home $state, no login shell" \
    sh -c "getent passwd rangefinder | grep -q ':$state:/usr/sbin/nologin$'"
for g in video gpio i2c; do
    check "install: rangefinder is in group $g" sh -c "id -nG rangefinder | grep -qw $g"
done
check "install: $state made by tmpfiles, rangefinder's, mode 750" \
    sh -c "[ \"\$(stat -c '%U:%G %a' $state)\" = 'rangefinder:rangefinder 750' ]"
check "install: $conf is a conffile" \
    sh -c "dpkg-query -W -f='\${Conffiles}' rangefinder | grep -q ' $conf '"
check "install: rangefinderd.service enabled (multi-user.target.wants)" \
    test -L /etc/systemd/system/multi-user.target.wants/rangefinderd.service
for program in rangefinder rangefinderd; do
    check "install: $program --version says $version" \
        sh -c "[ \"\$($program --version)\" = '$program $version' ]"
done
check "install: the unit's ExecStart runs a file that is there" \
    sh -c "test -x \"\$(sed -n 's/^ExecStart=\([^ ]*\).*/\1/p' /lib/systemd/system/rangefinderd.service)\""
check "remove stops the service (prerm: deb-systemd-invoke stop)" \
    grep -q 'deb-systemd-invoke stop' /var/lib/dpkg/info/rangefinder.prerm

# The owner's data: a changed setting and a history.
echo '# a setting changed on the device' >>"$conf"
echo 'history rows' >"$state/history.db"
chown rangefinder:rangefinder "$state/history.db"

# An upgrade: the same package under a higher version.
tmp=$(mktemp -d)
dpkg-deb -R "$deb" "$tmp/pkg"
sed -i "s/^Version: .*/Version: $version+1/" "$tmp/pkg/DEBIAN/control"
dpkg-deb -b "$tmp/pkg" "$tmp/rangefinder_upgrade.deb" >/dev/null
check "upgrade to $version+1" apt_do install "$tmp/rangefinder_upgrade.deb"
check "upgrade: the version is $version+1" sh -c "[ \"\$(dpkg-query -W -f='\${Version}' rangefinder)\" = '$version+1' ]"
check "upgrade: the changed setting kept" grep -q 'a setting changed on the device' "$conf"
check "upgrade: the history kept" grep -q 'history rows' "$state/history.db"

check "remove" apt_do remove rangefinder
check "remove: the programs gone" sh -c '! command -v rangefinder && ! command -v rangefinderd'
check "remove: the package is rc (configuration kept)" sh -c "[ \"\$(dpkg-query -W -f='\${db:Status-Abbrev}' rangefinder)\" = 'rc ' ]"
check "remove: the history kept" grep -q 'history rows' "$state/history.db"
check "remove: the changed setting kept" grep -q 'a setting changed on the device' "$conf"
check "remove: the user kept" getent passwd rangefinder

check "install again" apt_do install "$deb"
check "install again: the history kept" grep -q 'history rows' "$state/history.db"
check "install again: the changed setting kept" grep -q 'a setting changed on the device' "$conf"

check "purge" apt_do purge rangefinder
check "purge: the package is gone from dpkg" sh -c '! dpkg-query -W rangefinder'
check "purge: $state gone" test ! -e "$state"
check "purge: /etc/rangefinder gone" test ! -e /etc/rangefinder
check "purge: the unit no longer enabled" \
    test ! -e /etc/systemd/system/multi-user.target.wants/rangefinderd.service
rm -rf "$tmp"
[ $failed -eq 0 ] && echo "lifecycle: every check passed" || echo "lifecycle: some checks failed"
exit $failed
