#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The power-cut test's guest program (run by /init in the chroot of the host root, one boot a
# cycle): checks the disk the last boot left (e2fsck, PRAGMA integrity_check, every id in the
# history), then runs rangefinderd soaking on it until the host kills QEMU.
#
# rig.env (from tests/system/power_cut.sh) gives PC_BOOT (1, 2, ...), PC_RUN (1: start the
# daemon after the checks; 0: the last boot, check only and power off), PC_SOAK_MS and
# PC_NO_FSYNC (1: the negative control, the daemon under eatmydata).
# Everything goes to $RIG_OUT/boot-$PC_BOOT/: fsck-preen.txt and fsck-full.txt (e2fsck output,
# last line "exit N"), integrity.txt, ids.txt (every id in the history), committed.txt (the
# ids the daemon reported committed, through $RANGEFINDER_COMMITTED_FD), daemon.log.
set -u
# shellcheck disable=SC1091 # written by power_cut.sh for each boot; /init exported RIG_OUT
. "$RIG_OUT/rig.env"
export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
export HOME=/root LANG=C.UTF-8
. "$RIG_SOURCE_DIR/tests/system/guest/lib.sh"
dir=$RIG_OUT/boot-$PC_BOOT
mkdir -p "$dir"
disk=/dev/vda
mnt=/run/power-cut
say() { rig_log "power-cut: $*"; }
read -r boot _ </proc/uptime
say "boot $PC_BOOT reached the chroot at $boot s"

# From the host's /lib/modules, like every module the rig loads after the initramfs.
if ! modprobe virtio_blk || ! modprobe ext4; then say "FAIL modprobe virtio_blk ext4"; exit 1; fi
rig_wait_until 10 test -b "$disk" || { say "FAIL no $disk"; exit 1; }

# What the device's boot does (systemd-fsck: fsck -a, i.e. e2fsck -p, which replays the
# journal), then a forced read-only full check that must find nothing more to fix.
e2fsck -p "$disk" >"$dir/fsck-preen.txt" 2>&1
echo "exit $?" >>"$dir/fsck-preen.txt"
e2fsck -fn "$disk" >"$dir/fsck-full.txt" 2>&1
echo "exit $?" >>"$dir/fsck-full.txt"
mkdir -p "$mnt"
opts=defaults
if [ "${PC_NO_FSYNC:-0}" = 1 ]; then
    # The negative control: no periodic writeback or journal commit within the cycle either,
    # so every unsynced commit is still in the page cache at the cut (else one can happen to
    # reach the disk first and the control pass by luck).
    sysctl -q vm.dirty_writeback_centisecs=0 vm.dirty_expire_centisecs=360000
    opts=commit=3600
fi
mount -t ext4 -o "$opts" "$disk" "$mnt" || { say "FAIL mount $disk"; exit 1; }
state=$mnt/state
db=$state/history.db
if [ -f "$db" ]; then
    # Read-write, as the restarted daemon opens it (the WAL is replayed); before the daemon
    # runs, which would move a damaged database aside.
    sqlite3 "$db" 'PRAGMA integrity_check' >"$dir/integrity.txt" 2>&1
    sqlite3 "$db" 'SELECT id FROM readings ORDER BY id' >"$dir/ids.txt" 2>"$dir/ids.err"
else
    echo "no history yet" >"$dir/integrity.txt"
    : >"$dir/ids.txt"
fi
say "checked: $(wc -l <"$dir/ids.txt") readings, integrity $(head -n1 "$dir/integrity.txt")"
: >"$dir/checked"

if [ "${PC_RUN:-0}" != 1 ]; then
    umount "$mnt" && e2fsck -fn "$disk" >"$dir/fsck-final.txt" 2>&1
    echo "exit $?" >>"$dir/fsck-final.txt"
    say "last boot: checked, powering off"
    sync
    exit 0
fi

# The daemon on replayed frames (no camera, button or LCD: the history is what is tested),
# a press every PC_SOAK_MS. Each id it reports goes straight to the host's file over 9p
# (uncached: the write returns once QEMU has written it on the host), so the host knows every
# committed id up to the moment it kills QEMU.
mkdir -p "$state"
cat >"$dir/rangefinder.toml" <<EOF
# rangefinderd in the power-cut test (tests/system/guest/power_cut.sh)
[cameras]
source = "replay"
dataset = "$RIG_SOURCE_DIR/tests/data/sample"

[button]
gpio = false
socket = false

[lcd]
driver = "none"

[measure]
pairs_per_reading = 5

[power]
idle_timeout_s = 0

[history]
path = "$db"

[log]
levels = "info"
EOF
wrap=()
[ "${PC_NO_FSYNC:-0}" != 1 ] || wrap=(eatmydata)
say "starting the daemon ${wrap[*]}"
RANGEFINDER_COMMITTED_FD=3 "${wrap[@]}" "${RIG_DAEMON:-$RIG_BUILD_DIR/app/daemon/rangefinderd}" \
    --config "$dir/rangefinder.toml" --state-dir "$state" --soak-ms "$PC_SOAK_MS" \
    3>>"$dir/committed.txt" >"$dir/daemon.log" 2>&1 </dev/null
say "FAIL the daemon exited with $? before the power cut"
exit 1
