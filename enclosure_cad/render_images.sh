#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# render_images.sh: the README's PNGs (assembly, exploded view, each part as it sits on the bed) with OpenSCAD under Xvfb.
#
#   render_images.sh [--stl DIR]   DIR holds the parts' STLs from check.sh (rendered there first if missing)
# Needs xvfb-run (xvfb, xauth). Writes enclosure_cad/images/*.png.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
stl=${TMPDIR:-/tmp}/rangefinder-cad
[ "${1:-}" = --stl ] && stl=$2
images=$here/images
mkdir -p "$images" "$stl"
parts=(body_bottom body_top camera_bar camera_clamp lcd_bezel grip grip_door trigger)
size=900,675

png() { # png OUT SCAD CAMERA [ARGS...]
    local out=$1 scad=$2 camera=$3
    shift 3
    xvfb-run -a openscad --hardwarnings -o "$images/$out" --imgsize=$size --camera="$camera" \
        --colorscheme=Tomorrow "$@" "$scad" >"$stl/$out.log" 2>&1 || { cat "$stl/$out.log" >&2; exit 1; }
    echo "render_images: $out $(stat -c %s "$images/$out") bytes"
}

png assembly.png "$here/assembly.scad" 420,-420,330,0,55,-10
png assembly_front.png "$here/assembly.scad" -420,520,250,0,55,-10
png assembly_side.png "$here/assembly.scad" 700,45,-25,0,45,-25 --projection=o
png exploded.png "$here/exploded.scad" 700,-760,480,0,60,-15

# each part on a plate standing for the bed, seen from the front left and above
for part in "${parts[@]}"; do
    [ -f "$stl/$part.stl" ] || "$here/check.sh" --out "$stl" "$part" >/dev/null
    read -r sx sy sz < <(awk -F'[=,]' '/^Min X/ {x=$4-$2} /^Min Y/ {y=$4-$2} /^Min Z/ {z=$4-$2} END {print x, y, z}' \
        <(admesh "$stl/$part.stl"))
    camera=$(awk -v x="$sx" -v y="$sy" -v z="$sz" 'BEGIN {
        d = 2.8 * sqrt(x * x + y * y + z * z); n = sqrt(1 + 1.96 + 1.21)
        printf "%.1f,%.1f,%.1f,0,0,%.1f", d / n, -1.4 * d / n, 1.1 * d / n + z / 2, z / 2 }')
    cat >"$stl/$part.view.scad" <<EOF
color("SteelBlue") import("$stl/$part.stl");
color("Gainsboro") translate([-($sx + 20) / 2, -($sy + 20) / 2, -1]) cube([$sx + 20, $sy + 20, 1]);
EOF
    png "$part.png" "$stl/$part.view.scad" "$camera"
done
du -ch "$images"/*.png | tail -n 1
