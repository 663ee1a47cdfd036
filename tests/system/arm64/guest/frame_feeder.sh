#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# rig_frame_feeder for the arm64 guest ($RIG_FRAME_FEEDER): the same arguments, with Debian's v4l2-ctl looping the frames into the vivid output node.
#   frame_feeder.sh --device /dev/videoN [--hold N] [--ready-file FILE] FRAME|DIR...
# The frames (raw YUYV, as rig_frame_convert writes them; a folder stands for its frame-*.yuyv)
# are joined into one file, each N times, which `v4l2-ctl --stream-out-mmap --stream-loop`
# writes to the node forever; FILE is made once the first frame went out.
set -u
device='' hold=1 ready=/dev/null
frames=()
while [ $# -gt 0 ]; do
    case $1 in
    --device) device=$2; shift 2 ;;
    --hold) hold=$2; shift 2 ;;
    --ready-file) ready=$2; shift 2 ;;
    *) if [ -d "$1" ]; then frames+=("$1"/frame-*.yuyv); else frames+=("$1"); fi; shift ;;
    esac
done
if [ -z "$device" ] || [ ${#frames[@]} -eq 0 ]; then
    echo "frame_feeder: usage: --device DEV [--hold N] [--ready-file F] FRAMES..." >&2
    exit 2
fi
feed=/run/rig/feed-${device##*/}.yuyv
held=()
for f in "${frames[@]}"; do
    for ((i = 0; i < hold; i++)); do held+=("$f"); done
done
cat "${held[@]}" >"$feed" || exit 2 # one program: each costs a second under TCG
# v4l2-ctl prints ">" on stderr per frame written: the first one makes the ready file; the
# rest goes on to this program's output.
exec v4l2-ctl -d "$device" --stream-out-mmap=4 --stream-from="$feed" --stream-loop \
    2> >(read -r -n1 _ && : >"$ready"; cat)
