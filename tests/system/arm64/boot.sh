#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The arm64 system test: boots Debian 12 arm64 with systemd in QEMU (TCG), installs the arm64 .deb there and prints one PASS/FAIL line per scenario.
#
#   tests/system/arm64/boot.sh --deb FILE [--build-dir DIR] [--budget S] [--timeout S]
#                              [--scenario-timeout S] [--smp N] [--prepare]
#                              [--negative-control mask] [SCENARIO...]
#
# FILE is rangefinder_<ver>_arm64.deb, or the folder holding it. SCENARIO: names (globs) of
# the kernel rig's self-checks 01_rig_gpio_edges and 02_rig_lcd_trace and of the scenarios in
# arm64/scenarios (default: all, in that order; 90_poweroff_press, which stops the guest,
# always runs last when chosen). --prepare only builds the cached artefacts. --timeout bounds the guest (900 s),
# --budget the whole run (the guest gets what is left). --negative-control mask masks the
# unit before the install, so the package cannot start the service: the run must fail.
# Exit status 0 only when every scenario passed (or was skipped on purpose: rig_skip_expected)
# and the guest powered off by itself.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source_dir=$(cd "$here/../../.." && pwd)
build_dir=$source_dir/build
deb=${RANGEFINDER_ARM64_DEB:-}
timeout_s=900
budget_s=
scenario_timeout_s=300
smp=2
prepare=0
negative=
patterns=()
while [ $# -gt 0 ]; do
    case $1 in
    --deb) deb=$2; shift 2 ;;
    --build-dir) build_dir=$(cd "$2" && pwd); shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    --budget) budget_s=$2; shift 2 ;;
    --scenario-timeout) scenario_timeout_s=$2; shift 2 ;;
    --smp) smp=$2; shift 2 ;;
    --prepare) prepare=1; shift ;;
    --negative-control) negative=$2; shift 2 ;;
    -h | --help) sed -n '3,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "arm64: unknown option $1" >&2; exit 2 ;;
    *) patterns+=("$1"); shift ;;
    esac
done
[ ${#patterns[@]} -gt 0 ] || patterns=("*")
case $negative in '' | mask) ;; *) echo "arm64: --negative-control takes 'mask'" >&2; exit 2 ;; esac
[ -d "$deb" ] && deb=$(find "$deb" -maxdepth 1 -name 'rangefinder_*_arm64.deb' | sort | tail -n1)
if [ -z "$deb" ] || [ ! -f "$deb" ]; then
    echo "arm64: FAIL no arm64 package (--deb rangefinder_<ver>_arm64.deb or its folder): '$deb'" >&2
    exit 2
fi
deb=$(realpath "$deb")

# The scenarios, by host path, and the one that powers off (run last by guest/main.sh).
scenarios=()
poweroff=
shared=(01_rig_gpio_edges 02_rig_lcd_trace) # the kernel rig's self-checks it runs too
for f in "${shared[@]/#/$source_dir/tests/system/scenarios/}" "$here"/scenarios/*.sh; do
    f=${f%.sh}.sh
    name=$(basename "$f" .sh)
    for p in "${patterns[@]}"; do
        # shellcheck disable=SC2053 # the pattern is meant to glob
        if [[ $name == $p ]]; then
            if [ "$name" = 90_poweroff_press ]; then poweroff=$f; else scenarios+=("$f"); fi
            break
        fi
    done
done
[ ${#scenarios[@]} -gt 0 ] || [ -n "$poweroff" ] || { echo "arm64: no scenario matches ${patterns[*]}" >&2; exit 2; }

# shellcheck source=artefacts.sh
. "$here/artefacts.sh"
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
t0=$(now)

decoder=$build_dir/tests/tools/hd44780/hd44780_decode
for tool in "$decoder" "$build_dir/tests/system/rig_frame_convert"; do
    [ -x "$tool" ] || { echo "arm64: FAIL $tool is not built (cmake --build $build_dir)" >&2; exit 1; }
done
command -v qemu-system-aarch64 >/dev/null ||
    { echo "arm64: FAIL no qemu-system-aarch64 (package qemu-system-arm)" >&2; exit 1; }

# The cached artefacts, one builder at a time.
mkdir -p "$A64_CACHE"
exec 9>"$A64_CACHE/arm64.lock"
flock 9
kver=$(a64_kernel_version) || { echo "arm64: FAIL no amd64 kernel to match (linux-image-amd64)" >&2; exit 1; }
t=$(now)
kdir=$(a64_build_kernel "$kver") || { echo "arm64: FAIL the kernel $kver" >&2; exit 1; }
echo "arm64: kernel $kver in $kdir ($(elapsed "$t") s)"
t=$(now)
mapfile -t modules < <(a64_build_modules "$kver" "$kdir")
[ ${#modules[@]} -eq 2 ] || { echo "arm64: FAIL building gpio-sim and i2c-stub" >&2; exit 1; }
echo "arm64: modules ${modules[*]} ($(elapsed "$t") s)"
t=$(now)
initrd=$(a64_build_initrd "$kver" "$kdir") || { echo "arm64: FAIL the initrd" >&2; exit 1; }
echo "arm64: initrd $initrd ($(elapsed "$t") s)"
t=$(now)
image=$(a64_build_image "$kver" "$kdir" "$deb") || { echo "arm64: FAIL the image" >&2; exit 1; }
echo "arm64: image $image ($(elapsed "$t") s)"
flock -u 9
[ $prepare -eq 0 ] || exit 0

# The run's share (/rig/out in the guest): rig.env, the package, the modules, the frames.
out=$build_dir/tests/system/arm64-out
rm -rf "$out"
mkdir -p "$out/deb" "$out/modules" "$out/decode"
cp "$deb" "$out/deb/"
cp "${modules[@]}" "$out/modules/"
guest_path() { echo "/rig/src${1#"$source_dir"}"; }
{
    rig_env_common /rig/src /rig/build /rig/out
    echo "export RIG_GPIO_SIM_KO=/rig/out/modules/gpio-sim.ko"
    echo "export RIG_I2C_STUB_KO=/rig/out/modules/i2c-stub.ko"
    echo "export RIG_CAMERA_LINKS=udev"
    echo "export RIG_KEEP_TRACE=1"
    echo "export RIG_FEEDER_WAIT_S=30" # v4l2-ctl starts slower than the rig's own feeder
    echo "export RIG_LCD_DECODER=/rig/src/tests/system/arm64/guest/lcd_decode_remote.sh"
    echo "export RIG_FRAME_FEEDER=/rig/src/tests/system/arm64/guest/frame_feeder.sh"
    echo "export RIG_SCENARIO_TIMEOUT='$scenario_timeout_s'"
    printf "export RIG_SCENARIOS='"
    for f in "${scenarios[@]}"; do printf '%s ' "$(guest_path "$f")"; done
    echo "'"
    [ -z "$poweroff" ] || echo "export A64_POWEROFF_SCENARIO=$(guest_path "$poweroff")"
    echo "export A64_NEGATIVE_CONTROL='$negative'"
} >"$out/rig.env"

# Frames: every dataset a scenario declares ("# rig-dataset: PATH"), as YUYV under the key
# guest/lib.sh's rig_frames looks for (the dataset's path in the guest).
t=$(now)
n=0
while read -r d; do
    key=$(guest_path "$(realpath "$source_dir/$d")")
    for side in left right; do
        "$build_dir/tests/system/rig_frame_convert" --dataset "$source_dir/$d" --side "$side" \
            --out "$out/frames/${key//\//_}/$side" >/dev/null ||
            { echo "arm64: FAIL cannot convert the frames of $d" >&2; exit 1; }
    done
    n=$((n + 1))
done < <(sed -n 's/^# rig-dataset: *//p' "${scenarios[@]}" ${poweroff:+"$poweroff"} | sort -u)
echo "arm64: $n dataset(s) converted to YUYV ($(elapsed "$t") s)"

# The guest's disk: a copy-on-write overlay of the cached image, so the image stays clean.
qemu-img create -q -f qcow2 -F raw -b "$image" "$out/disk.qcow2"

# The LCD decoder for the guest (guest/lcd_decode_remote.sh): answers each request in decode/.
decode_loop() {
    local req id rc
    local -a args
    while :; do
        for req in "$out"/decode/*.req; do
            [ -e "$req" ] || continue
            id=${req%.req}
            mapfile -d '' -t args <"$id.args"
            rc=0
            "$decoder" "${args[@]}" <"$id.trace" >"$id.out" 2>"$id.err" || rc=$?
            rm -f "$req"
            echo "$rc" >"$id.rc.tmp" && mv "$id.rc.tmp" "$id.rc"
        done
        sleep 0.05
    done
}
decode_loop &
decode_pid=$!
trap 'kill $decode_pid 2>/dev/null || true' EXIT

if [ -n "$budget_s" ]; then
    left=$(awk -v b="$budget_s" -v a="$t0" -v n="$(now)" 'BEGIN { printf "%d", b - (n - a) - 5 }')
    [ "$left" -lt "$timeout_s" ] && timeout_s=$left
    if [ "$timeout_s" -lt 60 ]; then
        echo "arm64: FAIL the artefacts used the budget of $budget_s s; rerun (they are cached now)" >&2
        exit 1
    fi
fi
console=$out.console.log
echo "arm64: booting (timeout ${timeout_s} s, console in $console)"
t=$(now)
set +eu
timeout -k 5 "$timeout_s" qemu-system-aarch64 -M virt -cpu cortex-a72 -smp "$smp" -m 1024 \
    -accel tcg -nographic -no-reboot -nic none -kernel "$kdir/root/boot/vmlinuz-$kver" \
    -initrd "$initrd" -append 'root=/dev/vda rw console=ttyAMA0 panic=-1 quiet' \
    -drive "file=$out/disk.qcow2,if=virtio,format=qcow2,cache=unsafe" \
    -virtfs "local,path=$source_dir,mount_tag=rigsrc,security_model=none,readonly=on,multidevs=remap" \
    -virtfs "local,path=$out,mount_tag=rigout,security_model=none,multidevs=remap" \
    </dev/null 2>&1 | while IFS= read -r line; do
    line=${line%$'\r'}
    printf '%s\n' "$line" >>"$console"
    printf '%s\n' "$line"
done
qemu_rc=${PIPESTATUS[0]}
set -eu
qemu_s=$(elapsed "$t")
echo "arm64: QEMU ran $qemu_s s (exit $qemu_rc); whole run $(elapsed "$t0") s"

results=$out/results.txt
status=0
if [ "$qemu_rc" -eq 124 ] || [ "$qemu_rc" -eq 137 ]; then
    echo "arm64: FAIL the guest did not power off within ${timeout_s} s"
    status=1
fi
passed=0
failed=0
skipped=0
expected=0
for f in "${scenarios[@]}" ${poweroff:+"$poweroff"}; do
    name=$(basename "$f" .sh)
    line=$(grep -E "^(PASS|FAIL|SKIP) $name( |$)" "$results" 2>/dev/null | tail -n1 || true)
    # The power-off passes only when the guest then stopped by itself: QEMU exited 0 after
    # the kernel's "reboot: Power down", and not through main.sh's own fallback.
    if [ "$name" = 90_poweroff_press ] && [[ $line == PASS* ]]; then
        if [ "$qemu_rc" -ne 0 ] || ! grep -q 'reboot: Power down' "$console"; then
            line="FAIL $name: the guest did not power off by itself (QEMU exit $qemu_rc)"
        elif grep -q '^arm64: powering off' "$console"; then
            line="FAIL $name: the guest program's own poweroff stopped it, not the press"
        fi
    fi
    case $line in
    PASS*) passed=$((passed + 1)) ;;
    SKIP*": expected: "*) skipped=$((skipped + 1)) expected=$((expected + 1)) ;;
    SKIP*) skipped=$((skipped + 1)) ;;
    FAIL*) failed=$((failed + 1)) ;;
    *) line="FAIL $name (no result: the guest stopped before it)"; failed=$((failed + 1)) ;;
    esac
    echo "arm64: $line"
done
[ $failed -eq 0 ] || status=1
if [ $skipped -gt $expected ]; then
    echo "arm64: FAIL $((skipped - expected)) scenario(s) skipped: a skip is not a pass (one that does not apply here says why with rig_skip_expected)"
    status=1
fi
grep -hE '^rig-(timing|latency)' "$results" 2>/dev/null | sed 's/^/arm64: /' || true
echo "arm64: QEMU $qemu_s s from start to power-off"
summary="$passed passed, $failed failed, $skipped skipped"
[ $expected -eq 0 ] || summary="$summary ($expected of them expected)"
echo "arm64: $summary"
exit $status
