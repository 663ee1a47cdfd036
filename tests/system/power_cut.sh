#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The power-cut test: rangefinderd soaking on an ext4 disk (a raw image, virtio-blk) in the
# kernel rig's QEMU guest, QEMU killed with SIGKILL at a random moment after readings were
# committed, then the next boot checks the disk: e2fsck, PRAGMA integrity_check, and every id
# the daemon reported committed ($RANGEFINDER_COMMITTED_FD) still in the history.
#
#   tests/system/power_cut.sh [--build-dir DIR] [--cycles N] [--seed S] [--min-ms MS]
#                             [--max-ms MS] [--soak-ms MS] [--budget S] [--no-fsync]
#
# --cycles power cuts (default 4; one more boot checks the last), each --min-ms to --max-ms
# (0-5000) after the cycle's first commit, the delays drawn from --seed (default: the time,
# printed); --soak-ms the daemon's press interval (150); --budget bounds the whole run (240 s).
# --no-fsync is the negative control: the daemon runs under eatmydata (fsync does nothing), so
# its commits sit in the guest's page cache and the cut must lose some ("lost=N", N > 0).
# Prints one line per cycle (committed, found, lost, integrity, e2fsck) and a summary; exit
# status 0 only when no committed reading was lost and every check passed.
set -euo pipefail
# Physical paths (pwd -P): the guest finds the host's folders at their real paths.
here=$(cd "$(dirname "$0")" && pwd -P)
source_dir=$(cd "$here/../.." && pwd -P)
build_dir=$source_dir/build
cycles=4
seed=${PC_SEED:-$(date +%s)}
min_ms=0
max_ms=5000
soak_ms=150
budget_s=240
no_fsync=0
disk_mb=64
while [ $# -gt 0 ]; do
    case $1 in
    --build-dir) build_dir=$(cd "$2" && pwd -P); shift 2 ;;
    --cycles) cycles=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --min-ms) min_ms=$2; shift 2 ;;
    --max-ms) max_ms=$2; shift 2 ;;
    --soak-ms) soak_ms=$2; shift 2 ;;
    --budget) budget_s=$2; shift 2 ;;
    --no-fsync) no_fsync=1; shift ;;
    -h | --help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "power-cut: unknown argument $1" >&2; exit 2 ;;
    esac
done

# shellcheck source=host/artefacts.sh
. "$here/host/artefacts.sh"
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
t0=$(now)

kver=$(rig_kernel_version) || { echo "power-cut: FAIL no kernel with modules and headers" >&2; exit 1; }
daemon=${RIG_DAEMON:-$build_dir/app/daemon/rangefinderd}
[ -x "$daemon" ] || { echo "power-cut: FAIL $daemon is not built" >&2; exit 1; }
# The rig's cached artefacts (rig.sh --prepare, ctest's system_rig_artefacts): the same
# kernel image and initramfs; gpio-sim is not needed here.
cache=$(rig_cache_dir "$build_dir" "$kver")
kernel=$(rig_kernel_image "$kver" "$cache")
initramfs=$(rig_build_initramfs "$kver" "$cache") || { echo "power-cut: FAIL building the initramfs" >&2; exit 1; }

out=$build_dir/tests/system/power-cut-out
[ $no_fsync -eq 0 ] || out=$build_dir/tests/system/power-cut-no-fsync-out
rm -rf "$out"
mkdir -p "$out"
disk=$out/disk.img
truncate -s "${disk_mb}M" "$disk"
# Inode tables and journal written now: no lazy init writing behind the daemon's back.
mkfs.ext4 -q -F -L rangefinder -E lazy_itable_init=0,lazy_journal_init=0 "$disk"
RANDOM=$seed
echo "power-cut: kernel $kver, ${disk_mb} MB ext4 image, $cycles cycles, cut ${min_ms}-${max_ms} ms after the first commit, seed $seed (--seed $seed repeats the cut times)"

qemu_pid=
# shellcheck disable=SC2317 # run by the EXIT trap
cleanup() {
    if [ -n "$qemu_pid" ]; then
        kill -KILL "$qemu_pid" 2>/dev/null || true
        wait "$qemu_pid" 2>/dev/null || true
    fi
}
trap cleanup EXIT

# start_boot N RUN: boots the guest on the disk (RUN 1: it starts the daemon after its checks).
start_boot() {
    mkdir -p "$out/boot-$1"
    {
        rig_env_common "$source_dir" "$build_dir" "$out"
        echo "export RIG_GUEST_PROGRAM='$source_dir/tests/system/guest/power_cut.sh'"
        echo "export PC_BOOT=$1 PC_RUN=$2 PC_SOAK_MS=$soak_ms PC_NO_FSYNC=$no_fsync"
        [ -z "${RIG_DAEMON:-}" ] || echo "export RIG_DAEMON='$RIG_DAEMON'"
    } >"$out/rig.env"
    rig_qemu_args "$kernel" "$initramfs" "$out" 1
    # cache=writeback: QEMU writes through the host's page cache and flushes when the guest
    # flushes; SIGKILL then loses what the guest had not yet written to the disk.
    # shellcheck disable=SC2154 # rig_qemu_args sets it
    "${rig_qemu[@]}" -drive "file=$disk,if=virtio,format=raw,cache=writeback" \
        </dev/null >"$out/boot-$1.console.log" 2>&1 &
    qemu_pid=$!
}
qemu_alive() { kill -0 "$qemu_pid" 2>/dev/null; }
stop_qemu() {
    kill -KILL "$qemu_pid" 2>/dev/null || true
    wait "$qemu_pid" 2>/dev/null || true
    qemu_pid=
}
left_s() { awk -v b="$budget_s" -v a="$t0" -v n="$(now)" 'BEGIN { printf "%d", b - (n - a) }'; }
# wait_for SECONDS COMMAND...: polls every 0.1 s while QEMU runs and the budget lasts.
wait_for() {
    local end=$(($(date +%s) + $1))
    shift
    until "$@"; do
        qemu_alive && [ "$(date +%s)" -lt "$end" ] && [ "$(left_s)" -gt 0 ] || return 1
        sleep 0.1
    done
}
committed_lines() { # committed_lines FILE: its complete lines (a cut can leave half a line)
    [ -f "$1" ] || return 0
    head -n "$(wc -l <"$1")" "$1"
}
# count_in SET FILE: how many lines of FILE are lines of SET.
count_in() { awk 'FILENAME == ARGV[1] { in_set[$0] = 1; next } $0 in in_set { n++ } END { print n + 0 }' "$1" "$2"; }
exit_of() { sed -n 's/^exit //p' "$1" 2>/dev/null | tail -n1; }

status=0
total_committed=0
total_found=0
total_lost=0
integrity_failures=0
fsck_failures=0
for boot in $(seq 1 $((cycles + 1))); do
    run=1
    [ "$boot" -le "$cycles" ] || run=0
    t=$(now)
    start_boot "$boot" "$run"
    if [ $run -eq 1 ]; then
        if ! wait_for 120 test -s "$out/boot-$boot/committed.txt"; then
            echo "power-cut: FAIL boot $boot: no reading committed (guest alive: $(qemu_alive && echo yes || echo no), $(left_s) s of the budget left; see $out/boot-$boot.console.log)"
            tail -n 5 "$out/boot-$boot.console.log" | sed 's/^/  /'
            status=1
            break
        fi
        first=$(elapsed "$t")
        r=$(((RANDOM * 32768 + RANDOM) % (max_ms - min_ms + 1) + min_ms))
        sleep "$((r / 1000)).$(printf '%03d' $((r % 1000)))"
        alive=yes
        qemu_alive || alive=no
        stop_qemu # the power cut
        cut=$(elapsed "$t")
        if [ $alive = no ]; then
            echo "power-cut: FAIL boot $boot: the guest ended before the cut (see $out/boot-$boot.console.log)"
            status=1
            break
        fi
        committed_lines "$out/boot-$boot/committed.txt" >"$out/boot-$boot/committed-complete.txt"
        echo "power-cut: boot $boot: first commit ${first} s after QEMU started, cut ${r} ms later ($(wc -l <"$out/boot-$boot/committed-complete.txt") ids committed, QEMU killed at ${cut} s)"
    else
        wait_for 90 false || true # until it powers off
        if qemu_alive; then
            echo "power-cut: FAIL the last boot did not power off within 90 s"
            status=1
        fi
    fi
    stop_qemu
    [ "$boot" -ge 2 ] || continue

    # The checks of this boot are those of the previous cycle's cut.
    c=$((boot - 1))
    d=$out/boot-$boot
    if [ ! -e "$d/checked" ]; then
        echo "power-cut: FAIL cycle $c: the boot after the cut did not check the disk (see $out/boot-$boot.console.log)"
        tail -n 5 "$out/boot-$boot.console.log" | sed 's/^/  /'
        status=1
        break
    fi
    committed=$(wc -l <"$out/boot-$c/committed-complete.txt")
    found=$(count_in "$d/ids.txt" "$out/boot-$c/committed-complete.txt")
    for b in $(seq 1 "$c"); do cat "$out/boot-$b/committed-complete.txt"; done >"$out/committed-all.txt"
    lost=$(($(wc -l <"$out/committed-all.txt") - $(count_in "$d/ids.txt" "$out/committed-all.txt")))
    rows=$(wc -l <"$d/ids.txt")
    integrity=$(head -n1 "$d/integrity.txt")
    preen=$(exit_of "$d/fsck-preen.txt")
    full=$(exit_of "$d/fsck-full.txt")
    replayed=no
    grep -q 'recovering journal' "$d/fsck-preen.txt" && replayed=yes
    echo "power-cut: cycle $c: committed $committed, found $found, lost $lost (of all $(wc -l <"$out/committed-all.txt") committed so far), rows $rows, integrity $integrity, e2fsck -p exit $preen (journal replayed: $replayed), e2fsck -fn exit $full"
    [ ! -s "$d/ids.err" ] || sed 's/^/  reading the history: /' "$d/ids.err"
    total_committed=$((total_committed + committed))
    total_found=$((total_found + found))
    total_lost=$lost
    [ "$lost" -eq 0 ] || status=1
    [ "$integrity" = ok ] || { integrity_failures=$((integrity_failures + 1)); status=1; }
    # e2fsck -p: 0 clean, 1 errors corrected (both what a boot goes on with); -fn must be 0.
    if [ "${preen:-9}" -gt 1 ] || [ "${full:-9}" -ne 0 ]; then
        fsck_failures=$((fsck_failures + 1))
        status=1
        sed 's/^/  /' "$d/fsck-preen.txt" "$d/fsck-full.txt"
    fi
done
if [ -f "$out/boot-$((cycles + 1))/fsck-final.txt" ]; then
    echo "power-cut: after the last boot's clean unmount: e2fsck -fn exit $(exit_of "$out/boot-$((cycles + 1))/fsck-final.txt") in the guest, $(e2fsck -fn "$disk" >"$out/fsck-host.txt" 2>&1 && echo 0 || echo $?) on the host"
fi
echo "power-cut: cycles=$cycles committed=$total_committed found=$total_found lost=$total_lost integrity_failures=$integrity_failures fsck_failures=$fsck_failures seed=$seed ($(elapsed "$t0") s)"
exit $status
