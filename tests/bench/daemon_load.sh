#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The daemon's CPU share and memory while the user aims: rangefinderd on replayed frames, 2 x 30 frames/s.
#
#   tests/bench/daemon_load.sh [--build DIR] [--seconds N] [--format yuyv|mjpeg] [--dataset DIR]
#                              [--max-cpu PCT] [--max-hwm-mb MB]
#
# Runs DIR/app/daemon/rangefinderd (default build/) with settings of its own: the dataset
# (default tests/data/demo) replayed as both cameras at 30 frames/s, as raw YUYV (default) or
# as the BGR an MJPEG camera decodes to; no LCD, no GPIO, cameras never stopped for idleness.
# After a 3 s warm-up it reads utime + stime from /proc/PID/stat twice, N s apart (default 20),
# and prints the share of one core. Then it presses the trigger once (`rangefinder press`),
# requires the reading to be stored, prints the peak resident memory (VmHWM, what
# `/usr/bin/time -v` calls the maximum resident set size) and where the resident memory lies
# (/proc/PID/smaps), and stops the daemon with SIGTERM.
# The gates: the CPU share at most PCT % of one core (default 5) and VmHWM at most MB (default
# 58). Three runs on the 2-core x86 build machine (13:12 UTC, load average 13) gave 2.40-2.60 %
# and 38.5-39.4 MB; the gates are about twice the CPU share (it is a few ticks of 20 s, and
# load moves it) and 1.5x the memory.
# Exit code: 0 measured within the gates, 1 the daemon failed, did not measure or was above a
# gate, 2 a bad option.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=build
seconds=20
format=yuyv
dataset=$PWD/tests/data/demo
max_cpu=5
max_hwm_mb=58
while [[ $# -gt 0 ]]; do
    case $1 in
    --build) build=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --format) format=$2; shift 2 ;;
    --dataset) dataset=$(realpath "$2"); shift 2 ;;
    --max-cpu) max_cpu=$2; shift 2 ;;
    --max-hwm-mb) max_hwm_mb=$2; shift 2 ;;
    *) echo "daemon_load.sh: unknown option $1 (--build, --seconds, --format, --dataset, --max-cpu, --max-hwm-mb)" >&2; exit 2 ;;
    esac
done
[[ $format == yuyv || $format == mjpeg ]] || { echo "daemon_load.sh: --format yuyv or mjpeg" >&2; exit 2; }
[[ $seconds =~ ^[0-9]+$ && $seconds -gt 0 ]] || { echo "daemon_load.sh: --seconds N > 0" >&2; exit 2; }
for gate in "$max_cpu" "$max_hwm_mb"; do
    [[ $gate =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "daemon_load.sh: --max-cpu and --max-hwm-mb take a number" >&2; exit 2; }
done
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
cpu=$(awk -v d=$((after - before)) -v hz="$hz" -v s="$seconds" 'BEGIN { printf "%.2f", 100 * d / (hz * s) }')
echo "daemon CPU while aiming ($format, 2 x 30 frames/s, $seconds s): $cpu % of one core (gate: $max_cpu %)"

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
hwm_mb=$(awk '/VmHWM/ {printf "%.1f", $2 / 1024}' "/proc/$pid/status")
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
# above V G: true when the figure V is above its gate G (both decimals).
above() { awk -v v="$1" -v g="$2" 'BEGIN { exit !(v > g) }'; }
if above "$cpu" "$max_cpu"; then
    echo "daemon_load.sh: the daemon used $cpu % of one core, above the gate of $max_cpu %" >&2
    exit 1
fi
if above "$hwm_mb" "$max_hwm_mb"; then
    echo "daemon_load.sh: the daemon's peak resident memory $hwm_mb MB is above the gate of $max_hwm_mb MB" >&2
    exit 1
fi
