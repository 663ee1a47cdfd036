#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The kernel rig: boots the Debian kernel in QEMU with vivid, gpio-sim and i2c-stub, runs the
# scenarios in tests/system/scenarios inside it and prints one PASS/FAIL line per scenario.
#
#   tests/system/rig.sh [--build-dir DIR] [--timeout S] [--budget S] [--scenario-timeout S]
#                       [--smp N] [--list] [--prepare] [SCENARIO...]
#
# SCENARIO is a file name in scenarios/ without .sh, or a glob of them ("0?_rig_*"); the
# default is every scenario, in name order. --timeout bounds the guest (default 270 s),
# --budget the whole run including the builds (the guest gets what is left), --scenario-timeout
# each scenario (60 s). --prepare only builds the cached artefacts (kernel image, gpio-sim,
# initramfs) and exits. Exit status 0 only when every scenario passed or was skipped on purpose
# (rig_skip_expected, "SKIP name: expected: why"): any other SKIP fails the run.
set -euo pipefail
# Physical paths (pwd -P): the guest finds the host's folders at their real paths.
here=$(cd "$(dirname "$0")" && pwd -P)
source_dir=$(cd "$here/../.." && pwd -P)
build_dir=$source_dir/build
timeout_s=${RIG_TIMEOUT:-270}
budget_s=
scenario_timeout_s=${RIG_SCENARIO_TIMEOUT:-60}
smp=${RIG_SMP:-1}
list=0
prepare=0
patterns=()
while [ $# -gt 0 ]; do
    case $1 in
    --build-dir) build_dir=$(cd "$2" && pwd -P); shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    --budget) budget_s=$2; shift 2 ;;
    --scenario-timeout) scenario_timeout_s=$2; shift 2 ;;
    --smp) smp=$2; shift 2 ;;
    --list) list=1; shift ;;
    --prepare) prepare=1; shift ;;
    -h | --help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "rig: unknown option $1" >&2; exit 2 ;;
    *) patterns+=("$1"); shift ;;
    esac
done
[ ${#patterns[@]} -gt 0 ] || patterns=("*")

scenarios=()
for f in "$here"/scenarios/*.sh; do
    name=$(basename "$f" .sh)
    for p in "${patterns[@]}"; do
        # shellcheck disable=SC2053 # the pattern is meant to glob
        if [[ $name == $p ]]; then
            scenarios+=("$f")
            break
        fi
    done
done
if [ ${#scenarios[@]} -eq 0 ]; then
    echo "rig: no scenario matches ${patterns[*]}" >&2
    exit 2
fi
if [ $list -eq 1 ]; then
    for f in "${scenarios[@]}"; do basename "$f" .sh; done
    exit 0
fi

# shellcheck source=host/artefacts.sh
. "$here/host/artefacts.sh"

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

t0=$(now)
kver=$(rig_kernel_version) || {
    echo "rig: FAIL no kernel with modules and headers (packages linux-image-amd64, linux-headers-amd64)" >&2
    exit 1
}
kernel=/boot/vmlinuz-$kver
[ -r "$kernel" ] || { echo "rig: FAIL cannot read $kernel" >&2; exit 1; }
tools_dir=$build_dir/tests/system
for tool in rig_frame_feeder rig_frame_grab rig_frame_convert rig_make_frames; do
    [ -x "$tools_dir/$tool" ] || {
        echo "rig: FAIL $tools_dir/$tool is not built (cmake --build $build_dir)" >&2
        exit 1
    }
done
cache=$(rig_cache_dir "$build_dir" "$kver")

t=$(now)
kernel=$(rig_kernel_image "$kver" "$cache")
echo "rig: kernel image $kernel ($(elapsed "$t") s)"
t=$(now)
gpio_sim=$(rig_build_gpio_sim "$kver" "$cache") || { echo "rig: FAIL building gpio-sim" >&2; exit 1; }
echo "rig: kernel $kver; gpio-sim module $gpio_sim ($(elapsed "$t") s)"
t=$(now)
initramfs=$(rig_build_initramfs "$kver" "$cache") || { echo "rig: FAIL building the initramfs" >&2; exit 1; }
echo "rig: initramfs $initramfs ($(elapsed "$t") s)"
[ $prepare -eq 0 ] || exit 0

out=$tools_dir/rig-out
rm -rf "$out"
mkdir -p "$out"
console=$out.console.log
{
    rig_env_common "$source_dir" "$build_dir" "$out"
    echo "export RIG_GPIO_SIM_KO='$gpio_sim'"
    echo "export RIG_SCENARIO_TIMEOUT='$scenario_timeout_s'"
    echo "export RIG_SCENARIOS='${scenarios[*]}'"
    # Programs a scenario may take from elsewhere than the build tree.
    [ -z "${RIG_LCD_DECODER:-}" ] || echo "export RIG_LCD_DECODER='$RIG_LCD_DECODER'"
    [ -z "${RIG_DAEMON:-}" ] || echo "export RIG_DAEMON='$RIG_DAEMON'"
} >"$out/rig.env"

# Frames: the noise dataset of the self-checks, and every dataset a chosen scenario declares
# with a "# rig-dataset: PATH" line (relative to the source tree), converted to YUYV here,
# where OpenCV loads in a blink (in the guest it takes 7-10 s a program).
t=$(now)
"$tools_dir/rig_make_frames" --out "$out/noise" --pairs 3 --seed 7
echo "export RIG_NOISE_DATASET='$out/noise'" >>"$out/rig.env"
datasets=("$out/noise")
while read -r d; do
    case $d in /*) ;; *) d=$source_dir/$d ;; esac
    datasets+=("$(realpath "$d")")
done < <(sed -n 's/^# rig-dataset: *//p' "${scenarios[@]}" | sort -u)
for d in "${datasets[@]}"; do
    for side in left right; do
        "$tools_dir/rig_frame_convert" --dataset "$d" --side "$side" \
            --out "$out/frames/${d//\//_}/$side" >/dev/null ||
            { echo "rig: FAIL cannot convert the frames of $d" >&2; exit 1; }
    done
done
echo "rig: ${#datasets[@]} dataset(s) converted to YUYV ($(elapsed "$t") s)"

if [ -n "$budget_s" ]; then
    left=$(awk -v b="$budget_s" -v a="$t0" -v n="$(now)" 'BEGIN { printf "%d", b - (n - a) - 5 }')
    [ "$left" -lt "$timeout_s" ] && timeout_s=$left
    if [ "$timeout_s" -lt 30 ]; then
        echo "rig: FAIL the builds used the budget of $budget_s s; rerun (they are cached now)" >&2
        exit 1
    fi
fi
echo "rig: booting (timeout ${timeout_s} s, console in $console)"
t=$(now)
: >"$console"
set +e
rig_qemu_args "$kernel" "$initramfs" "$out" "$smp"
# shellcheck disable=SC2154 # rig_qemu_args sets it
timeout -k 5 "$timeout_s" "${rig_qemu[@]}" \
    </dev/null 2>&1 | while IFS= read -r line; do
    line=${line%$'\r'}
    printf '%s\n' "$line" >>"$console"
    printf '%s\n' "$line"
    # The wall-clock time to the chroot, beside the guest's own uptime figure.
    if [[ $line == *"rig-timing boot "* ]]; then
        echo "rig: the guest reached the chroot $(elapsed "$t") s after QEMU started"
    fi
done
qemu_rc=${PIPESTATUS[0]}
set -e
echo "rig: QEMU ran $(elapsed "$t") s (exit $qemu_rc); whole run $(elapsed "$t0") s"

results=$out/results.txt
status=0
if [ "$qemu_rc" -eq 124 ] || [ "$qemu_rc" -eq 137 ]; then
    echo "rig: FAIL the guest did not power off within ${timeout_s} s"
    status=1
fi
passed=0
failed=0
skipped=0
expected=0
for f in "${scenarios[@]}"; do
    name=$(basename "$f" .sh)
    line=$(grep -E "^(PASS|FAIL|SKIP) $name( |$)" "$results" 2>/dev/null | tail -n1 || true)
    case $line in
    PASS*) passed=$((passed + 1)) ;;
    SKIP*": expected: "*) skipped=$((skipped + 1)) expected=$((expected + 1)) ;;
    SKIP*) skipped=$((skipped + 1)) ;;
    FAIL*) failed=$((failed + 1)) ;;
    *) line="FAIL $name (no result: the guest stopped before it)"; failed=$((failed + 1)) ;;
    esac
    echo "rig: $line"
done
[ $failed -eq 0 ] || status=1
if [ $skipped -gt $expected ]; then
    echo "rig: FAIL $((skipped - expected)) scenario(s) skipped: a skip is not a pass (one that does not apply here says why with rig_skip_expected)"
    status=1
fi
grep -hE '^rig-(timing|latency)' "$results" 2>/dev/null | sed 's/^/rig: /' || true
summary="$passed passed, $failed failed, $skipped skipped"
[ $expected -eq 0 ] || summary="$summary ($expected of them expected)"
echo "rig: $summary"
exit $status
