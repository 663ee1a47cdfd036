#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Regenerates the recorded-frame datasets in tests/data/ with the stereo scene renderer.
# Usage: tests/tools/make_datasets.sh [NAME...]   (default: all of them; BUILD_DIR=build)
# DATA_DIR=DIR writes the folders there instead of tests/data; SEED_OFFSET=K adds K to every
# frame's renderer seed (the manifests keep the committed seeds), so the same scenes come out
# with other noise and jitter: how the data tests' margins were chosen (tests/data/README.md).
# Names: sample exp1 exp2 exp3 exp4 exp5 negatives calib calib_mixed chess (chess_c270 and
# chess_mixed) stereo (stereo_c270 and stereo_mixed) board exposure colour red_things tilt
# mixed. Same script, same bytes.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${BUILD_DIR:-build}
if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S . -B "$build" >/dev/null
fi
cmake --build "$build" -j2 --target render_stereo_scene rangefinder >/dev/null
renderer=$build/tests/tools/render_stereo/render_stereo_scene
rangefinder=$build/app/cli/rangefinder
data=${DATA_DIR:-tests/data}
seed_offset=${SEED_OFFSET:-0}

# render_shifted ARGS...: the renderer with its --seed shifted by SEED_OFFSET.
render_shifted() {
    local args=()
    while [[ $# -gt 0 ]]; do
        if [[ $1 == --seed ]]; then
            args+=(--seed "$(($2 + seed_offset))")
            shift 2
        else
            args+=("$1")
            shift
        fi
    done
    "$renderer" "${args[@]}"
}
render=render_shifted

# The thesis' distances (Tables 4.1-4.15), and distances between them for calibration only.
thesis_distances="25.0 27.5 30.0 32.5 35.0 37.5 40.0 42.5 45.0 47.5 50.0"
calib_distances="26.25 28.75 31.25 33.75 36.25 38.75 41.25 43.75 46.25 48.75"
# Exp. 4 and 5: the thesis' Random 1-3 (34, 39, 37 cm) and five more drawn once from 25-50 cm.
random_distances="34.0 39.0 37.0 26.8 30.4 42.9 45.3 49.1"
# A repeated capture: the disc is put back a little differently and the light flickers.
jitter="--jitter-mm 0.5 --jitter-deg 0.5 --jitter-light 0.02"
# The thesis' Exp. 3 and 5 rig: a C270 on the right, the "Standard USB Camera 5MP" on the left.
mixed="--left-camera usb5mp --right-camera c270"
# Exp. 4 and 5: the cameras were knocked a little on their mounts (the thesis blames this).
knocked="--left-rotation-deg 1.2,-0.6,0.8 --right-rotation-deg -0.7,0.4,-0.5"

# begin NAME HEADER: an empty dataset folder with the manifest's header line.
begin() {
    rm -rf "${data:?}/$1"
    mkdir -p "$data/$1"
    echo "$2" >"$data/$1/manifest.csv"
    echo "make_datasets: $1" >&2
}

# series NAME SEED0 REPEATS "DISTANCES" OPTIONS...: REPEATS pairs at each distance, seeds
# counting up from SEED0, every pair rendered with OPTIONS.
series() {
    local name=$1 seed=$2 repeats=$3 distances=$4
    shift 4
    begin "$name" "left,right,actual_cm,seed"
    local z i stem
    for z in $distances; do
        for ((i = 1; i <= repeats; i++)); do
            stem=$(printf '%scm_%02d' "$z" "$i")
            "$render" --left "$data/$name/${stem}_left.jpg" --right "$data/$name/${stem}_right.jpg" \
                --target-cm "$z" --seed "$seed" "$@"
            echo "${stem}_left.jpg,${stem}_right.jpg,$z,$seed" >>"$data/$name/manifest.csv"
            seed=$((seed + 1))
        done
    done
}

# readme NAME TITLE TEXT OPTIONS: the dataset's README.md with the exact command of its rows.
readme() {
    local name=$1 title=$2 text=$3 options=$4
    local first
    first=$(sed -n 2p "$data/$name/manifest.csv")
    IFS=, read -r l r z s <<<"$first"
    cat >"$data/$name/README.md" <<EOF
# $name: $title

$text

Made by \`tests/tools/make_datasets.sh $name\` with the stereo scene renderer
(\`tests/tools/render_stereo/\`, built as \`build/tests/tools/render_stereo/render_stereo_scene\`).
Each row of \`manifest.csv\` is one run, with ACTUAL_CM and SEED from the row:

    render_stereo_scene --left LEFT --right RIGHT --target-cm ACTUAL_CM --seed SEED \\
        $options

The first row, exactly:

    render_stereo_scene --left $l --right $r --target-cm $z --seed $s $options

Measure it: \`rangefinder measure --dataset tests/data/$name --table\`.
EOF
}

# plot NAME: the dataset's accuracy figure, accuracy.png (needs gnuplot).
plot() {
    "$rangefinder" report --dataset "$data/$1" --plot "$data/$1/accuracy.png" >&2
    echo "
![accuracy of $1 with the thesis' cubic](accuracy.png)

The figure: \`rangefinder report --dataset tests/data/$1 --plot tests/data/$1/accuracy.png\`." \
        >>"$data/$1/README.md"
}

make_sample() {
    begin sample "left,right,actual_cm,seed"
    "$render" --left "$data/sample/left.png" --right "$data/sample/right.png" --target-cm 35 --seed 1
    echo "left.png,right.png,35.0,1" >>"$data/sample/manifest.csv"
    cat >"$data/sample/README.md" <<'EOF'
# sample: one stereo pair at 35 cm, for the README's demo

Two identical C270-like cameras 80 mm apart, the 8.2 cm ruby red disc centred between them
35.0 cm away. Made by `tests/tools/make_datasets.sh sample`, exactly:

    render_stereo_scene --left left.png --right right.png --target-cm 35 --seed 1

Measure it: `rangefinder measure --left tests/data/sample/left.png --right tests/data/sample/right.png`.
EOF
}

make_exp1() {
    # The thesis' Exp. 1: the disc in front of one camera, then in front of the other; each
    # row pairs the left camera's frame of the first placement with the right's of the second.
    local name=exp1 seed=1000 z i stem
    local options="$jitter"
    begin "$name" "left,right,actual_cm,seed"
    for z in $thesis_distances; do
        for ((i = 1; i <= 2; i++)); do
            stem=$(printf '%scm_%02d' "$z" "$i")
            # shellcheck disable=SC2086
            "$render" --left "$data/$name/${stem}_left.jpg" --target-offset-mm -40,0 \
                --target-cm "$z" --seed "$seed" $options
            # shellcheck disable=SC2086
            "$render" --right "$data/$name/${stem}_right.jpg" --target-offset-mm 40,0 \
                --target-cm "$z" --seed "$seed" $options
            echo "${stem}_left.jpg,${stem}_right.jpg,$z,$seed" >>"$data/$name/manifest.csv"
            seed=$((seed + 1))
        done
    done
    cat >"$data/$name/README.md" <<EOF
# exp1: two identical cameras, the target in front of each in turn (thesis Exp. 1)

The disc is placed on the left camera's axis and the left frame taken, then on the right
camera's axis and the right frame taken, at 25-50 cm in 2.5 cm steps, two captures each.

Made by \`tests/tools/make_datasets.sh exp1\` with the stereo scene renderer
(\`tests/tools/render_stereo/\`). Each row of \`manifest.csv\` is two runs, with ACTUAL_CM and
SEED from the row:

    render_stereo_scene --left LEFT --target-offset-mm -40,0 --target-cm ACTUAL_CM --seed SEED $options
    render_stereo_scene --right RIGHT --target-offset-mm 40,0 --target-cm ACTUAL_CM --seed SEED $options

Measure it: \`rangefinder measure --dataset tests/data/$name --table\`.
EOF
}

make_exp2() {
    # shellcheck disable=SC2086
    series exp2 2000 6 "$thesis_distances" $jitter
    readme exp2 "two identical cameras, the target centred between them (thesis Exp. 2)" \
        "Two C270-like cameras 80 mm apart; the disc on the rig's centre line at 25-50 cm in 2.5 cm
steps, six captures per distance (the thesis took ten), each with a little jitter." "$jitter"
    plot exp2
}

make_exp3() {
    # shellcheck disable=SC2086
    series exp3 3000 6 "$thesis_distances" $mixed $jitter
    readme exp3 "two different cameras, the target centred between them (thesis Exp. 3)" \
        "A C270-like camera on the right and a \"Standard USB Camera 5MP\"-like one on the left
(longer focal length, warmer white balance, softer, noisier): the left areas are about 1.75
times the right ones (the thesis: 1.55-1.98). Otherwise as exp2." "$mixed $jitter"
    plot exp3
}

make_exp4() {
    # shellcheck disable=SC2086
    series exp4 4000 3 "$random_distances" $knocked $jitter
    readme exp4 "two identical cameras, random distances (thesis Exp. 4)" \
        "The thesis' Random 1-3 (34, 39, 37 cm) and five more distances drawn once from 25-50 cm,
three captures each, with both cameras knocked about a degree on their mounts." \
        "$knocked $jitter"
}

make_exp5() {
    # shellcheck disable=SC2086
    series exp5 5000 3 "$random_distances" $mixed $knocked $jitter
    readme exp5 "two different cameras, random distances (thesis Exp. 5)" \
        "As exp4 with the cameras of exp3." "$mixed $knocked $jitter"
}

make_calib() {
    # shellcheck disable=SC2086
    series calib 6000 3 "$calib_distances" $jitter
    readme calib "the exp2 rig at distances no scored set uses, for calibration" \
        "Two C270-like cameras, the disc centred, at 26.25-48.75 cm (between the thesis' marks),
three captures each. A model may be fitted on these frames; none is scored on them." "$jitter"
    # shellcheck disable=SC2086
    series calib_mixed 7000 3 "$calib_distances" $mixed $jitter
    readme calib_mixed "the exp3 rig at distances no scored set uses, for calibration" \
        "As calib with the cameras of exp3 (usb5mp left, c270 right)." "$mixed $jitter"
}

# Chessboard views for calibrate-stereo: a 9x6 board of 25 mm squares (10x7 squares on a white
# sheet with a 20 mm margin) at 42-85 cm, tilted up to 40 degrees both ways, moved about in
# the overlap of the two views; one line per view: x,y,z (mm), yaw,pitch,roll (deg).
chess_poses_c270="0,0,450,0,0,0
0,0,500,30,0,0
0,0,500,-30,0,0
0,0,500,0,30,0
0,0,500,0,-30,0
60,40,550,20,20,10
-60,-40,550,-20,-20,-10
60,-40,550,20,-20,5
-60,40,550,-20,20,-5
0,0,650,35,20,25
0,0,650,-35,-20,-25
100,60,700,10,25,0
-100,-60,700,-10,-25,0
120,-70,750,25,-10,15
-120,70,750,-25,10,-15
30,20,550,10,35,0
-30,-20,550,-10,-35,0
0,0,800,15,15,20
0,0,450,15,-15,-20
150,0,850,-30,0,0"
# The narrower usb5mp sees less: the same tilts, a quarter farther and two thirds as far out.
chess_poses_mixed=$(echo "$chess_poses_c270" |
    awk -F, '{ printf "%d,%d,%d,%s,%s,%s\n", $1 * 2 / 3, $2 * 2 / 3, $3 * 1.25, $4, $5, $6 }')
chess_board="cols=9,rows=6,square=25,margin=20"

# chess NAME SEED0 POSES OPTIONS...: one pair per pose line, seeds counting up from SEED0.
chess() {
    local name=$1 seed=$2 poses=$3
    shift 3
    begin "$name" "left,right,actual_cm,seed,pose"
    local i=0 pose x y z yaw pitch roll stem
    while IFS=, read -r x y z yaw pitch roll; do
        i=$((i + 1))
        stem=$(printf 'board_%02d' "$i")
        "$render" --left "$data/$name/${stem}_left.jpg" --right "$data/$name/${stem}_right.jpg" \
            --no-target --object "chess:$chess_board,x=$x,y=$y,z=$z,yaw=$yaw,pitch=$pitch,roll=$roll" \
            --seed "$seed" "$@"
        pose="$x/$y/$z/$yaw/$pitch/$roll"
        echo "${stem}_left.jpg,${stem}_right.jpg,,$seed,$pose" >>"$data/$name/manifest.csv"
        seed=$((seed + 1))
    done <<<"$poses"
}

# chess_readme NAME TITLE TEXT OPTIONS
chess_readme() {
    local name=$1 title=$2 text=$3 options=$4
    local first seed pose x y z yaw pitch roll
    first=$(sed -n 2p "$data/$name/manifest.csv")
    IFS=, read -r _ _ _ seed pose <<<"$first"
    IFS=/ read -r x y z yaw pitch roll <<<"$pose"
    cat >"$data/$name/README.md" <<EOF
# $name: $title

$text

Made by \`tests/tools/make_datasets.sh $name\` with the stereo scene renderer
(\`tests/tools/render_stereo/\`, built as \`build/tests/tools/render_stereo/render_stereo_scene\`).
Each row of \`manifest.csv\` is one run, with SEED and the board's POSE x/y/z/yaw/pitch/roll
(mm, degrees) from the row; \`actual_cm\` is empty (calibrate-stereo needs no distances):

    render_stereo_scene --left LEFT --right RIGHT --no-target \\
        --object chess:$chess_board,x=X,y=Y,z=Z,yaw=YAW,pitch=PITCH,roll=ROLL --seed SEED $options

The first row, exactly:

    render_stereo_scene --left board_01_left.jpg --right board_01_right.jpg --no-target --object chess:$chess_board,x=$x,y=$y,z=$z,yaw=$yaw,pitch=$pitch,roll=$roll --seed $seed $options

Calibrate on it: \`rangefinder calibrate-stereo --dataset tests/data/$name --board 9x6 --square-mm 25 --out PROFILE.toml\`.
EOF
}

make_chess() {
    chess chess_c270 9000 "$chess_poses_c270"
    chess_readme chess_c270 "chessboard views of the identical-camera rig, for calibrate-stereo" \
        "Two C270-like cameras 80 mm apart (the rig of exp2 and stereo_c270); twenty views of a
9x6 chessboard (25 mm squares) at 42-85 cm, tilted up to 40 degrees." ""
    # shellcheck disable=SC2086
    chess chess_mixed 9100 "$chess_poses_mixed" $mixed $knocked
    chess_readme chess_mixed "chessboard views of the two-camera rig, for calibrate-stereo" \
        "The cameras of exp3 (usb5mp left, c270 right), knocked about a degree on their mounts as in
exp5 (the rig of stereo_mixed); the same twenty views a quarter farther away." "$mixed $knocked"
}

# The stereo test sets: the disc at 15-200 cm, on the centre line and at two places off it
# (60 % of the way to the edge of what both cameras see, up-right and down-left) where it
# fits. Near the rig a smaller disc: 40 mm at 15 cm, 60 mm at 20 cm (stereo needs no size).
stereo_distances="15 20 25 30 40 50 60 75 100 125 150 175 200"

# stereo_set NAME SEED0 HALF_FOV_X HALF_FOV_Y OPTIONS...: HALF_FOV_* are the tangents of the
# narrower camera's half fields of view.
stereo_set() {
    local name=$1 seed=$2 hx=$3 hy=$4
    shift 4
    begin "$name" "left,right,actual_cm,seed,offset_mm,diameter_mm"
    local z d positions p ox oy stem i
    for z in $stereo_distances; do
        d=82
        [ "$z" = 15 ] && d=40
        [ "$z" = 20 ] && d=60
        # The largest offsets at which the disc is whole in both views, with 5 % to spare.
        positions=$(awk -v z="$z" -v d="$d" -v hx="$hx" -v hy="$hy" 'BEGIN {
            mx = 0.95 * hx * z * 10 - 40 - d / 2; my = 0.95 * hy * z * 10 - d / 2;
            print "0,0";
            if (mx > 5 && my > 5) {
                printf "%.0f,%.0f\n", 0.6 * mx, -0.6 * my;
                printf "%.0f,%.0f\n", -0.6 * mx, 0.6 * my;
            } }')
        i=0
        for p in $positions; do
            i=$((i + 1))
            IFS=, read -r ox oy <<<"$p"
            stem=$(printf '%scm_%d' "$z" "$i")
            "$render" --left "$data/$name/${stem}_left.jpg" --right "$data/$name/${stem}_right.jpg" \
                --target-cm "$z" --target-offset-mm "$ox,$oy" --target-diameter-mm "$d" \
                --background-mm 3000 --seed "$seed" "$@"
            echo "${stem}_left.jpg,${stem}_right.jpg,$z,$seed,$ox/$oy,$d" >>"$data/$name/manifest.csv"
            seed=$((seed + 1))
        done
    done
}

# stereo_readme NAME TITLE TEXT OPTIONS
stereo_readme() {
    local name=$1 title=$2 text=$3 options=$4
    local first l r z s offset d
    first=$(sed -n 2p "$data/$name/manifest.csv")
    IFS=, read -r l r z s offset d <<<"$first"
    cat >"$data/$name/README.md" <<EOF
# $name: $title

$text

Made by \`tests/tools/make_datasets.sh $name\` with the stereo scene renderer
(\`tests/tools/render_stereo/\`, built as \`build/tests/tools/render_stereo/render_stereo_scene\`).
Each row of \`manifest.csv\` is one run, with ACTUAL_CM, SEED, the offset X/Y (mm) and the disc's
diameter from the row:

    render_stereo_scene --left LEFT --right RIGHT --target-cm ACTUAL_CM --target-offset-mm X,Y \\
        --target-diameter-mm DIAMETER --background-mm 3000 --seed SEED $options

The first row, exactly:

    render_stereo_scene --left $l --right $r --target-cm $z --target-offset-mm ${offset/\//,} --target-diameter-mm $d --background-mm 3000 --seed $s $options

Measure it with stereo alone: \`rangefinder measure --dataset tests/data/$name --profile PROFILE.toml --methods stereo --json\`.
EOF
}

make_stereo() {
    stereo_set stereo_c270 9200 0.568 0.426
    stereo_readme stereo_c270 "the disc at 15-200 cm before two identical cameras, for stereo" \
        "Two C270-like cameras 80 mm apart, the rig of chess_c270; the disc (82 mm; 40 mm at 15 cm
and 60 mm at 20 cm, where a larger one would not fit both views) on the centre line and, where it
fits, at two places off it, 60 % of the way to the edge of the overlap of the two views." ""
    # shellcheck disable=SC2086
    stereo_set stereo_mixed 9300 0.435 0.326 $mixed $knocked
    stereo_readme stereo_mixed "the disc at 15-200 cm before two different cameras, for stereo" \
        "The rig of chess_mixed: usb5mp left, c270 right, knocked about a degree on their mounts.
Otherwise as stereo_c270 (the narrower usb5mp leaves less room off the centre line)." "$mixed $knocked"
}

# The robot paper's Table I case: a 1000 x 100 mm ruby red board (RAL 3003) at 2-6 m, facing
# the identical-camera rig, ten captures per distance (sensor noise only, as from a tripod).
board_distances="200 300 400 500 600"

make_board() {
    local name=board seed=9400 z i stem
    local options="--no-target --background-mm 12000"
    begin "$name" "left,right,actual_cm,seed,width_cm,height_cm"
    for z in $board_distances; do
        for ((i = 1; i <= 10; i++)); do
            stem=$(printf '%scm_%02d' "$z" "$i")
            # shellcheck disable=SC2086
            "$render" --left "$data/$name/${stem}_left.jpg" --right "$data/$name/${stem}_right.jpg" \
                --object "rect:x=0,y=0,z=$((z * 10)),w=1000,h=100" --seed "$seed" $options
            echo "${stem}_left.jpg,${stem}_right.jpg,$z,$seed,100,10" >>"$data/$name/manifest.csv"
            seed=$((seed + 1))
        done
    done
    cat >"$data/$name/README.md" <<EOF
# board: the robot paper's 1000 x 100 mm ruby red board at 2-6 m (its Table I)

Two C270-like cameras 80 mm apart (the rig of chess_c270), the board centred on the rig's
axis and facing it at 2, 3, 4, 5 and 6 m, ten captures per distance that differ only in the
sensor's noise; a wall 12 m away. \`width_cm\` and \`height_cm\` in manifest.csv are the board's.

Made by \`tests/tools/make_datasets.sh board\` with the stereo scene renderer
(\`tests/tools/render_stereo/\`, built as \`build/tests/tools/render_stereo/render_stereo_scene\`).
Each row of \`manifest.csv\` is one run, with ACTUAL_CM and SEED from the row (Z_MM = 10 ACTUAL_CM):

    render_stereo_scene --left LEFT --right RIGHT --object rect:x=0,y=0,z=Z_MM,w=1000,h=100 --seed SEED $options

The first row, exactly:

    render_stereo_scene --left 200cm_01_left.jpg --right 200cm_01_right.jpg --object rect:x=0,y=0,z=2000,w=1000,h=100 --seed 9400 $options

Measure it, in the paper's layout, with a profile of this rig (\`rangefinder calibrate-stereo
--dataset tests/data/chess_c270 --board 9x6 --square-mm 25 --out c270.toml\`) and one erosion
instead of the thesis' three, which take the 9 px tall board at 6 m away entirely
(a settings file with \`[vision]\` \`erode_iterations = 1\`):
\`rangefinder measure --dataset tests/data/board --profile c270.toml --config e1.toml --size-table\`.
EOF
}

# The tilt set (issue 16): the disc turned about the vertical (yaw) and the horizontal (pitch)
# axis by 0-45 degrees, before the identical rig of calib and chess_c270, at 25-50 cm.
tilt_distances="25.0 30.0 40.0 50.0"
tilt_angles="0,0 15,0 30,0 45,0 0,15 0,30 0,45"

make_tilt() {
    local name=tilt seed=9600 z t stem
    begin "$name" "left,right,actual_cm,seed,tilt_deg"
    for z in $tilt_distances; do
        for t in $tilt_angles; do
            stem="${z}cm_yaw${t%,*}_pitch${t#*,}"
            # shellcheck disable=SC2086
            "$render" --left "$data/$name/${stem}_left.jpg" --right "$data/$name/${stem}_right.jpg" \
                --target-cm "$z" --target-tilt-deg "$t" --seed "$seed" $jitter
            echo "${stem}_left.jpg,${stem}_right.jpg,$z,$seed,${t/,//}" >>"$data/$name/manifest.csv"
            seed=$((seed + 1))
        done
    done
    local first l r s
    first=$(sed -n 2p "$data/$name/manifest.csv")
    IFS=, read -r l r z s _ <<<"$first"
    cat >"$data/$name/README.md" <<EOF
# tilt: the disc turned up to 45 degrees about either image axis (issue 16)

Two C270-like cameras 80 mm apart (the rig of calib and chess_c270), the 82 mm disc on the rig's
centre line at 25, 30, 40 and 50 cm, turned about the vertical axis (yaw) by 0, 15, 30 and 45
degrees and about the horizontal axis (pitch) by 15, 30 and 45 degrees, one capture each with the
jitter of the other sets. \`tilt_deg\` in manifest.csv is YAW/PITCH. Calibrated only on calib and
chess_c270; \`tests/data/tilt_test.cpp\` holds the gates.

Made by \`tests/tools/make_datasets.sh tilt\` with the stereo scene renderer
(\`tests/tools/render_stereo/\`, built as \`build/tests/tools/render_stereo/render_stereo_scene\`).
Each row of \`manifest.csv\` is one run, with ACTUAL_CM, SEED and YAW/PITCH from the row:

    render_stereo_scene --left LEFT --right RIGHT --target-cm ACTUAL_CM --target-tilt-deg YAW,PITCH \\
        --seed SEED $jitter

The first row, exactly:

    render_stereo_scene --left $l --right $r --target-cm $z --target-tilt-deg 0,0 --seed $s $jitter

Measure it (the profile: \`rangefinder calibrate --dataset tests/data/calib --out c270.toml\`,
then \`rangefinder calibrate-stereo --dataset tests/data/chess_c270 --board 9x6 --square-mm 25
--out c270.toml\`): \`rangefinder measure --dataset tests/data/tilt --profile c270.toml --json\`.
EOF
}

# The mixed set (issue 16): the disc turned about both axes at once, either way, under the light
# of exposure and colour; one line per pair: ACTUAL_CM|YAW,PITCH|LIGHT|KELVIN. The first 20 under
# 5000-6500 K (the lamps the area methods are good under), the last 6 under warm lamps.
mixed_rows="25.0|-30,20|1.0|5000
27.5|25,-25|0.7|6500
30.0|-40,0|1.4|5000
32.5|0,-35|0.5|6500
35.0|35,30|2.0|5000
37.5|-20,-20|0.4|5000
40.0|30,-15|1.0|6500
42.5|-15,30|1.4|6500
45.0|-45,0|0.7|5000
47.5|20,25|2.0|6500
50.0|-25,-30|0.5|5000
25.0|40,-10|0.4|6500
30.0|-10,-40|2.0|5000
35.0|-35,-25|1.4|6500
40.0|15,35|0.4|6500
45.0|0,40|1.0|5000
50.0|30,-30|2.0|6500
27.5|-30,-30|1.0|5000
32.5|20,-40|0.5|6500
47.5|-40,20|0.7|5000
30.0|-30,20|1.0|2700
40.0|25,-25|1.0|2700
47.5|0,-35|0.7|2700
27.5|35,0|1.4|4000
35.0|-20,-30|1.0|4000
45.0|30,30|0.5|4000"

make_mixed() {
    local name=mixed seed=9800 z t light kelvin stem
    begin "$name" "left,right,actual_cm,seed,tilt_deg,light,kelvin"
    while IFS='|' read -r z t light kelvin; do
        stem="${z}cm_yaw${t%,*}_pitch${t#*,}_${light}x_${kelvin}K"
        # shellcheck disable=SC2086
        "$render" --left "$data/$name/${stem}_left.jpg" --right "$data/$name/${stem}_right.jpg" \
            --target-cm "$z" "--target-tilt-deg=$t" --light "$light" --light-kelvin "$kelvin" \
            --seed "$seed" $jitter
        echo "${stem}_left.jpg,${stem}_right.jpg,$z,$seed,${t/,//},$light,$kelvin" \
            >>"$data/$name/manifest.csv"
        seed=$((seed + 1))
    done <<<"$mixed_rows"
    local first l r s
    first=$(sed -n 2p "$data/$name/manifest.csv")
    IFS=, read -r l r z s t light kelvin <<<"$first"
    cat >"$data/$name/README.md" <<EOF
# mixed: the disc turned about both axes at once, in other light (issue 16)

Two C270-like cameras 80 mm apart (the rig of calib and chess_c270), the 82 mm disc on the rig's
centre line at 25-50 cm, turned about the vertical (yaw) and the horizontal (pitch) axis at once
and either way (yaw/pitch -30/20, 25/-25, -40/0, 0/-35, 35/30 ...; at most 45 degrees in all),
under 0.4-2.0 times calib's light and lamps of 5000 and 6500 K (20 pairs), and under warm lamps
of 2700 and 4000 K (6 pairs), the white balance fixed at 5000 K as in colour. One capture each,
with the jitter of the other sets. In manifest.csv \`tilt_deg\` is YAW/PITCH, \`light\` the light
level and \`kelvin\` the lamp. Calibrated only on calib and chess_c270; \`tests/data/tilt_test.cpp\`
holds the gates.

Made by \`tests/tools/make_datasets.sh mixed\` with the stereo scene renderer
(\`tests/tools/render_stereo/\`, built as \`build/tests/tools/render_stereo/render_stereo_scene\`).
Each row of \`manifest.csv\` is one run, with ACTUAL_CM, SEED, YAW/PITCH, LIGHT and KELVIN from
the row:

    render_stereo_scene --left LEFT --right RIGHT --target-cm ACTUAL_CM --target-tilt-deg=YAW,PITCH \\
        --light LIGHT --light-kelvin KELVIN --seed SEED $jitter

The first row, exactly:

    render_stereo_scene --left $l --right $r --target-cm $z --target-tilt-deg=${t/\//,} --light $light --light-kelvin $kelvin --seed $s $jitter

Measure it (the profile: \`rangefinder calibrate --dataset tests/data/calib --out c270.toml\`,
then \`rangefinder calibrate-stereo --dataset tests/data/chess_c270 --board 9x6 --square-mm 25
--out c270.toml\`): \`rangefinder measure --dataset tests/data/mixed --profile c270.toml --json\`.
EOF
}

make_negatives() {
    # One pair per case; `expect` is the status word the pipeline must answer with.
    local name=negatives seed=8000
    begin "$name" "left,right,actual_cm,seed,expect,case"
    local cases=(
        "no_target||empty|--no-target"
        "no_target||orange_only|--no-target --object disc:x=0,y=0,z=350,d=82,colour=orange"
        "ok|35.0|dim_light|--target-cm 35 --light 0.45"
        "target_cut_off|35.0|cut_off_bottom|--target-cm 35 --target-offset-mm 0,130"
        "target_cut_off|30.0|cut_off_in_right_camera_only|--target-cm 30 --target-offset-mm -110,0"
        "not_round||red_square|--no-target --object rect:x=0,y=0,z=350,w=72,h=72,roll=10"
        "not_round||red_bar|--no-target --object rect:x=0,y=10,z=320,w=120,h=40"
        "out_of_range|20.0|too_near|--target-cm 20"
        "out_of_range|62.0|too_far|--target-cm 62"
        "ok|35.0|orange_and_small_red_distractors|--target-cm 35 --object disc:x=-150,y=90,z=420,d=60,colour=orange --object rect:x=140,y=-90,z=330,w=25,h=18"
        "ok|40.0|dim_but_measurable|--target-cm 40 --light 0.65"
        "no_target||dark_room|--target-cm 35 --light 0.05"
    )
    local entry expect actual what options
    {
        echo "# negatives: scenes the pipeline must refuse (or, marked ok, measure anyway)"
        echo
        echo "One pair per case, two C270-like cameras 80 mm apart. \`expect\` in manifest.csv is"
        echo "the status word \`rangefinder measure\` must answer; \`actual_cm\` is set where a"
        echo "disc is there to measure. Made by \`tests/tools/make_datasets.sh negatives\`; each row,"
        echo "exactly (\`render_stereo_scene\` is \`build/tests/tools/render_stereo/render_stereo_scene\`):"
        echo
    } >"$data/$name/README.md"
    for entry in "${cases[@]}"; do
        IFS='|' read -r expect actual what options <<<"$entry"
        # shellcheck disable=SC2086
        "$render" --left "$data/$name/${what}_left.jpg" --right "$data/$name/${what}_right.jpg" \
            --seed "$seed" $options
        echo "${what}_left.jpg,${what}_right.jpg,$actual,$seed,$expect,$what" \
            >>"$data/$name/manifest.csv"
        {
            echo "- \`$what\` -> \`$expect\`:"
            echo
            echo "      render_stereo_scene --left ${what}_left.jpg --right ${what}_right.jpg --seed $seed $options"
            echo
        } >>"$data/$name/README.md"
        seed=$((seed + 1))
    done
    echo "Measure it: \`rangefinder measure --dataset tests/data/$name\`." >>"$data/$name/README.md"
}

# Issue 16, light: the disc under other light than the calibration's (calib: level 1, the
# 5000 K the cameras are balanced for), at four distances of 25-50 cm inside calib's span.
light_distances="27.5 32.5 40.0 47.5"

# light_set NAME SEED0 COLUMN "VALUES" OPTION: for each value V, the pairs rendered with
# OPTION V (and the jitter); the manifest's COLUMN holds V.
light_set() {
    local name=$1 seed=$2 column=$3 values=$4 option=$5
    begin "$name" "left,right,actual_cm,seed,$column"
    local v z stem
    for v in $values; do
        for z in $light_distances; do
            stem="${v}_${z}cm"
            # shellcheck disable=SC2086
            "$render" --left "$data/$name/${stem}_left.jpg" --right "$data/$name/${stem}_right.jpg" \
                --target-cm "$z" --seed "$seed" "$option" "$v" $jitter
            echo "${stem}_left.jpg,${stem}_right.jpg,$z,$seed,$v" >>"$data/$name/manifest.csv"
            seed=$((seed + 1))
        done
    done
}

# light_readme NAME TITLE TEXT COLUMN OPTION
light_readme() {
    local name=$1 title=$2 text=$3 column=$4 option=$5
    local first l r z s v
    first=$(sed -n 2p "$data/$name/manifest.csv")
    IFS=, read -r l r z s v <<<"$first"
    cat >"$data/$name/README.md" <<EOF
# $name: $title

$text

Made by \`tests/tools/make_datasets.sh $name\` with the stereo scene renderer
(\`tests/tools/render_stereo/\`, built as \`build/tests/tools/render_stereo/render_stereo_scene\`).
Each row of \`manifest.csv\` is one run, with ACTUAL_CM, SEED and ${column^^} from the row:

    render_stereo_scene --left LEFT --right RIGHT --target-cm ACTUAL_CM --seed SEED \\
        $option ${column^^} $jitter

The first row, exactly:

    render_stereo_scene --left $l --right $r --target-cm $z --seed $s $option $v $jitter

Measure it with the profile of the identical rig (\`rangefinder calibrate --dataset tests/data/calib\`
and \`calibrate-stereo --dataset tests/data/chess_c270 --board 9x6 --square-mm 25\` into one
PROFILE.toml): \`rangefinder measure --dataset tests/data/$name --profile PROFILE.toml --json\`.
EOF
}

make_exposure() {
    light_set exposure 9500 light "0.4 0.5 0.7 1.0 1.4 2.0" --light
    light_readme exposure "the disc from 0.4 to 2.0 times the calibration's light" \
        "Two C270-like cameras 80 mm apart (the rig of calib), the disc centred at 27.5, 32.5, 40 and
47.5 cm, with the scene's light at 0.4, 0.5, 0.7, 1.0, 1.4 and 2.0 times that of
calib. Light level and exposure are one linear factor before the sensor: at 2.0 the paper
clips to 255 in every channel (and the disc's edge pixels with it)." light --light
}

make_colour() {
    light_set colour 9600 kelvin "2700 4000 5000 6500" --light-kelvin
    light_readme colour "the disc under lamps of 2700 to 6500 K, the white balance fixed" \
        "The rig of calib, whose white balance is fixed for 5000 K: a warm 2700 K lamp makes the paper
orange, 4000 K cream, 6500 K bluish (the lamp's black-body white over 5000 K's, at the same
luminance). The disc centred at 27.5, 32.5, 40 and 47.5 cm." kelvin --light-kelvin
}

# Red things that are not the disc, under the light of exposure and colour: none may be ok.
make_red_things() {
    local name=red_things seed=9700
    begin "$name" "left,right,actual_cm,seed,case,light"
    local objects=(
        "orange_note|disc:x=0,y=0,z=350,d=82,colour=orange"
        "red_square|rect:x=0,y=0,z=350,w=72,h=72,roll=10"
        "red_bar|rect:x=0,y=10,z=320,w=120,h=40"
        "red_bar_cut_by_border|rect:x=0,y=150,z=300,w=100,h=100"
        "red_strip|rect:x=-40,y=-30,z=400,w=200,h=12,roll=20"
    )
    local lights=("light|0.4" "light|1.0" "light|2.0" "light-kelvin|2700" "light-kelvin|6500")
    local entry what object light option value stem
    {
        echo "# red_things: red and orange things that are not the disc, in every light"
        echo
        echo "No disc: an orange note, a red square, a red bar, a red bar cut by the frame's border"
        echo "and a thin red strip, each at 0.4, 1.0 and 2.0 times the calibration's light and under"
        echo "2700 K and 6500 K lamps (the cameras balanced for 5000 K). No pair may be \`ok\`: the"
        echo "false-positive rate of the detection rule (\`tests/data/light_test.cpp\`). Made by"
        echo "\`tests/tools/make_datasets.sh red_things\`; each row, exactly (\`render_stereo_scene\` is"
        echo "\`build/tests/tools/render_stereo/render_stereo_scene\`):"
        echo
    } >"$data/$name/README.md"
    for entry in "${objects[@]}"; do
        IFS='|' read -r what object <<<"$entry"
        for light in "${lights[@]}"; do
            IFS='|' read -r option value <<<"$light"
            stem="${what}_${option#light-}_$value"
            "$render" --left "$data/$name/${stem}_left.jpg" --right "$data/$name/${stem}_right.jpg" \
                --no-target --object "$object" "--$option" "$value" --seed "$seed"
            echo "${stem}_left.jpg,${stem}_right.jpg,,$seed,$what,--$option $value" \
                >>"$data/$name/manifest.csv"
            echo "    render_stereo_scene --left ${stem}_left.jpg --right ${stem}_right.jpg --no-target --object $object --$option $value --seed $seed" \
                >>"$data/$name/README.md"
            seed=$((seed + 1))
        done
    done
    echo "
Measure it: \`rangefinder measure --dataset tests/data/$name --json\`." >>"$data/$name/README.md"
}

names=("$@")
[ ${#names[@]} -gt 0 ] || names=(sample exp1 exp2 exp3 exp4 exp5 negatives calib chess stereo board exposure colour red_things tilt mixed)
for n in "${names[@]}"; do
    case $n in
    sample | exp1 | exp2 | exp3 | exp4 | exp5 | negatives | calib | chess | stereo | board | tilt) "make_$n" ;;
    exposure | colour | red_things | mixed) "make_$n" ;;
    calib_mixed) make_calib ;;
    chess_c270 | chess_mixed) make_chess ;;
    stereo_c270 | stereo_mixed) make_stereo ;;
    *)
        echo "make_datasets: unknown dataset '$n'" >&2
        exit 2
        ;;
    esac
done
du -sh "$data" >&2
