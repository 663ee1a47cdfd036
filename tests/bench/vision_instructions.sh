#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Instructions per frame (callgrind) of the OpenCV reference, the seed's method and the fused detector, with ratios.
#
#   tests/bench/vision_instructions.sh [--build DIR] [--sizes "640x480 1280x720"] [--formats "yuyv bgr"]
#
# Each method detects every frame of tests/data/exp2 once (vision_bench --once, one OpenCV
# thread) after a warm-up pass that makes the red table; callgrind counts only the measured
# pass (--toggle-collect=*measuredPass*). Exit code 0, or 2 for a bad option.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build
sizes="640x480 1280x720"
formats="yuyv bgr"
while [[ $# -gt 0 ]]; do
    case $1 in
    --build) build=$2; shift 2 ;;
    --sizes) sizes=$2; shift 2 ;;
    --formats) formats=$2; shift 2 ;;
    *) echo "vision_instructions.sh: unknown option $1 (--build, --sizes, --formats)" >&2; exit 2 ;;
    esac
done
bench=$build/tests/bench/vision_bench
if [[ ! -x $bench ]]; then
    echo "vision_instructions.sh: $bench is missing: cmake --build $build --target vision_bench" >&2
    exit 2
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Instructions per frame of one method, from callgrind's summary and the frame count it printed.
per_frame() {
    local out=$work/$1.$2.$3
    valgrind --tool=callgrind --callgrind-out-file="$out" --toggle-collect='*measuredPass*' \
        "$bench" --once="$1,$2,$3" > "$out.txt" 2> "$out.log"
    local ir frames
    ir=$(awk '/^summary:/ {print $2}' "$out")
    frames=$(sed -n 's/.*: \([0-9]*\) frames.*/\1/p' "$out.txt")
    echo $((ir / frames))
}

printf '%-16s %14s %14s %14s %10s %10s\n' "instructions" "reference" "seed" "fused" \
    "ref/fused" "seed/fused"
for size in $sizes; do
    for format in $formats; do
        ref=$(per_frame reference "$format" "$size")
        seed=$(per_frame seed "$format" "$size")
        fused=$(per_frame fused "$format" "$size")
        awk -v n="${format}_$size" -v r="$ref" -v s="$seed" -v f="$fused" \
            'BEGIN { printf "%-16s %14d %14d %14d %9.1fx %9.1fx\n", n, r, s, f, r / f, s / f }'
    done
done
