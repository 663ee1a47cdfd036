#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# check.sh: the enclosure checks: renders parts to STL (any assert or warning fails), admesh must find one closed part, sizes must match.
#
#   check.sh [--out DIR] [PART...]   render and check the parts (default: all of them)
#   check.sh [--out DIR] --assembly  evaluate assembly.scad and exploded.scad (every part placed, every assert)
#   check.sh [--out DIR] --asserts   the design asserts fire: parameters that break the design must fail
#   --define VAR=VALUE                 (repeatable) override a parameter, e.g. camera="uvc32"
#
# Each part file echoes "PART|name|[x, y, z]", its print size computed from the parameters (the
# bed-size assert and the BOM use it); the STL's bounding box must agree within 0.5 mm.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${TMPDIR:-/tmp}/rangefinder-cad
mode=parts
parts=()
defines=()
while [ $# -gt 0 ]; do
    case $1 in
        --out) out=$2; shift 2 ;;
        --assembly) mode=assembly; shift ;;
        --asserts) mode=asserts; shift ;;
        --define) defines+=(-D "$2"); shift 2 ;;
        -*) echo "check.sh: unknown option $1" >&2; exit 2 ;;
        *) parts+=("$1"); shift ;;
    esac
done
all_parts=(body_bottom body_top camera_bar camera_clamp lcd_bezel grip grip_door trigger)
[ ${#parts[@]} -gt 0 ] || parts=("${all_parts[@]}")
mkdir -p "$out"

# scad FILE OUT [ARGS...]: runs OpenSCAD headless, fails on a warning, an error or a failed assert
scad() {
    local file=$1 target=$2 log=$2.log rc=0
    shift 2
    openscad --hardwarnings "$@" -o "$target" "$here/$file" >"$log" 2>&1 || rc=$?
    if [ $rc -ne 0 ] || grep -Eq '^(WARNING|ERROR)' "$log"; then
        echo "check: openscad $file exited $rc" >&2
        grep -E '^(WARNING|ERROR|TRACE)' "$log" >&2 || tail -n 5 "$log" "$target" >&2 2>/dev/null || true
        return 1
    fi
}

# admesh_ok STL: one part, nothing disconnected, nothing admesh had to repair
admesh_ok() {
    local stl=$1 report
    report=$(admesh "$stl")
    echo "$report" >"$stl.admesh"
    local field val bad=0
    for field in "Number of parts" "Degenerate facets" "Edges fixed" "Facets removed" "Facets added" \
        "Facets reversed" "Backwards edges" "Normals fixed"; do
        val=$(echo "$report" | sed -n "s/^$field *: *\([0-9]*\).*/\1/p")
        want=0
        [ "$field" = "Number of parts" ] && want=1
        if [ "$val" != "$want" ]; then
            echo "check: $stl: $field is '$val', want $want" >&2
            bad=1
        fi
    done
    for field in "Facets with 1 disconnected edge" "Facets with 2 disconnected edges" \
        "Facets with 3 disconnected edges" "Total disconnected facets"; do
        val=$(echo "$report" | sed -n "s/^$field *: *\([0-9]*\) *\([0-9]*\).*/\1 \2/p")
        if [ "$val" != "0 0" ]; then
            echo "check: $stl: $field is '$val', want 0 0" >&2
            bad=1
        fi
    done
    return $bad
}

# size_ok STL LOG: the STL's bounding box is the size the part file echoed
size_ok() {
    local stl=$1 log=$2 declared measured
    declared=$(sed -n 's/^ECHO: "PART|[a-z_]*|\[\(.*\)\]"$/\1/p' "$log" | tr -d ' ')
    measured=$(awk -F'[=,]' '/^Min X/ {x0=$2; x1=$4} /^Min Y/ {y0=$2; y1=$4} /^Min Z/ {z0=$2; z1=$4}
        END {printf "%.3f,%.3f,%.3f", x1-x0, y1-y0, z1-z0}' "$stl.admesh")
    if [ -z "$declared" ]; then
        echo "check: $stl: the part file echoed no PART size" >&2
        return 1
    fi
    awk -v d="$declared" -v m="$measured" 'BEGIN {split(d, a, ","); split(m, b, ",");
        for (i = 1; i <= 3; i++) if (a[i] - b[i] > 0.5 || b[i] - a[i] > 0.5) exit 1}' || {
        echo "check: $stl: declared print size $declared, STL is $measured" >&2
        return 1
    }
    echo "$measured"
}

check_parts() {
    local failed=0 total=0 part t0 t1 ms size volume
    for part in "${parts[@]}"; do
        if [ ! -f "$here/$part.scad" ]; then
            echo "check: no part $part" >&2
            failed=1
            continue
        fi
        t0=$(date +%s%N)
        if ! scad "$part.scad" "$out/$part.stl" ${defines[@]+"${defines[@]}"}; then
            echo "check: $part: FAILED to render" >&2
            failed=1
            continue
        fi
        t1=$(date +%s%N)
        ms=$(((t1 - t0) / 1000000))
        total=$((total + ms))
        if admesh_ok "$out/$part.stl" && size=$(size_ok "$out/$part.stl" "$out/$part.stl.log"); then
            volume=$(sed -n 's/.*Volume *: *\([0-9.]*\).*/\1/p' "$out/$part.stl.admesh")
            awk -v p="$part" -v t="$ms" -v s="$size" -v v="$volume" 'BEGIN {
                printf "check: %-12s %6.1f s  1 part, 0 disconnected facets, size %s mm, %.1f cm3\n", p, t / 1000, s, v / 1000 }'
        else
            echo "check: $part: FAILED the mesh check (admesh report: $out/$part.stl.admesh)" >&2
            failed=1
        fi
    done
    awk -v n="${#parts[@]}" -v t="$total" 'BEGIN { printf "check: rendered %d part(s) in %.1f s\n", n, t / 1000 }'
    return $failed
}

check_assembly() {
    scad assembly.scad "$out/assembly.csg"
    scad exploded.scad "$out/exploded.csg"
    scad bom.scad "$out/bom.echo"
    echo "check: assembly, exploded view and BOM evaluate with every assert holding"
}

# each broken parameter set must fail with its assert's message
check_asserts() {
    local failed=0 file def msg d
    while IFS='|' read -r file def msg; do
        [ -n "$file" ] || continue
        local -a defs=()
        for d in $def; do defs+=(-D "$d"); done
        # (a CSG export exits 0 even when an assert fails: the log tells)
        if openscad "${defs[@]}" -o "$out/broken.csg" "$here/$file" >"$out/broken.log" 2>&1 \
            && ! grep -q '^ERROR' "$out/broken.log"; then
            echo "check: $file with $def was accepted; want the assert \"$msg\"" >&2
            failed=1
        elif ! grep -q "$msg" "$out/broken.log"; then
            echo "check: $file with $def failed, but not with \"$msg\":" >&2
            grep -E '^(ERROR|WARNING)' "$out/broken.log" >&2 || true
            failed=1
        else
            echo "check: $file with $def -> \"$msg\""
        fi
    done <<'EOF'
body_bottom.scad|wall=1.6|walls must be at least 2 mm
camera_bar.scad|camera_baseline=70|is too short for two c270 pockets
camera_bar.scad|camera_baseline=140|camera_bar must fit the bed
body_top.scad|pi_power_gap=40|Pi must fit the cavity
lcd_bezel.scad|lcd_margin=1|the bezel rib must clear the LCD board
body_bottom.scad|tripod_nut_h=9|the tripod nut must sit under the Pi
grip.scad|tact=[30,12,4.3]|the switch must fit the trigger housing
body_top.scad|split_above_pcb=20|every wall opening must cross the split plane
grip.scad|bed=[100,100,100]|grip must fit the bed
camera_bar.scad|level_check_deg=8|level check ticks are for 3 to 5 degrees
EOF
    return $failed
}

case $mode in
    parts) check_parts ;;
    assembly) check_assembly ;;
    asserts) check_asserts ;;
esac
