#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The daemon's CPU share and memory while the user aims: rangefinderd on replayed frames, 2 x 30 frames/s.
#
#   tests/bench/daemon_load.sh [--build DIR] [--seconds N] [--format yuyv|mjpeg] [--dataset DIR]
#
# Runs DIR/app/daemon/rangefinderd (default build/) with settings of its own: the dataset
# (default tests/data/demo) replayed as both cameras at 30 frames/s, as raw YUYV (default) or
# as the BGR an MJPEG camera decodes to; no LCD, no GPIO, cameras never stopped for idleness.
# After a 3 s warm-up it reads utime + stime from /proc/PID/stat twice, N s apart (default 20),
# and prints the share of one core. Then it presses the trigger once (`rangefinder press`),
# requires the reading to be stored, prints the peak resident memory (VmHWM, what
# `/usr/bin/time -v` calls the maximum resident set size) and where the resident memory lies
# (/proc/PID/smaps), and stops the daemon with SIGTERM.
# Exit code: 0 measured, 1 the daemon failed or did not measure, 2 a bad option.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build
seconds=20
format=yuyv
dataset=$PWD/tests/data/demo
while [[ $# -gt 0 ]]; do
    case $1 in
    --build) build=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --format) format=$2; shift 2 ;;
    --dataset) dataset=$(realpath "$2"); shift 2 ;;
    *) echo "daemon_load.sh: unknown option $1 (--build, --seconds, --format, --dataset)" >&2; exit 2 ;;
    esac
done
[[ $format == yuyv || $format == mjpeg ]] || { echo "daemon_load.sh: --format yuyv or mjpeg" >&2; exit 2; }
[[ $seconds =~ ^[0-9]+$ && $seconds -gt 0 ]] || { echo "daemon_load.sh: --seconds N > 0" >&2; exit 2; }
daemon=$build/app/daemon/rangefinderd
cli=$build/app/cli/rangefinder
for program in "$daemon" "$cli"; do
    [[ -x $program ]] || { echo "daemon_load.sh: $program is missing (cmake --build $build)" >&2; exit 2; }
done

work=$(mktemp -d)
pid=
cleanup() {
    [[ -n $pid ]] && kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null
    rm -rf "$work"
}
trap cleanup EXIT
cat > "$work/rangefinder.toml" <<EOF
[cameras]
source = "replay"
dataset = "$dataset"
fps = 30.0
format = "$format"
[button]
gpio = false
socket_path = "$work/control.sock"
[lcd]
driver = "none"
[history]
path = "$work/history.db"
[power]
idle_timeout_s = 0
EOF

"$daemon" --config "$work/rangefinder.toml" --state-dir "$work" 2> "$work/daemon.log" &
pid=$!
ticks() { awk '{print $14 + $15}' "/proc/$pid/stat"; }
sleep 3
if ! kill -0 "$pid" 2>/dev/null; then
    echo "daemon_load.sh: rangefinderd stopped:" >&2
    cat "$work/daemon.log" >&2
    exit 1
fi
hz=$(getconf CLK_TCK)
before=$(ticks)
sleep "$seconds"
after=$(ticks)
awk -v d=$((after - before)) -v hz="$hz" -v s="$seconds" -v f="$format" \
    'BEGIN { printf "daemon CPU while aiming (%s, 2 x 30 frames/s, %d s): %.2f %% of one core\n", f, s, 100 * d / (hz * s) }'

"$cli" press --socket "$work/control.sock" > /dev/null
for _ in $(seq 50); do
    grep -q "reading" "$work/daemon.log" && break
    sleep 0.2
done
if ! grep -q "reading ok" "$work/daemon.log"; then
    echo "daemon_load.sh: the press gave no ok reading:" >&2
    tail -20 "$work/daemon.log" >&2
    exit 1
fi
awk '/VmHWM|VmRSS/ {printf "%s %.1f MB\n", $1, $2 / 1024}' "/proc/$pid/status"
# Resident memory by kind: libraries (file mappings), the heap and anonymous mappings (thread
# stacks, malloc's arenas, large buffers).
awk '/^[0-9a-f]+-[0-9a-f]+ / { name = (NF >= 6 ? $6 : "[anonymous]"); if (name ~ /\.so/) { n = split(name, p, "/"); name = p[n] } }
     /^Rss:/ { rss[name] += $2 }
     END { for (n in rss) if (rss[n] >= 512) printf "  %-40s %7.1f MB\n", n, rss[n] / 1024 }' \
    "/proc/$pid/smaps" | sort -k2 -n -r | head -12
kill -TERM "$pid"
wait "$pid" && status=0 || status=$?
pid=
[[ $status -eq 0 ]] || { echo "daemon_load.sh: rangefinderd exited $status" >&2; exit 1; }
