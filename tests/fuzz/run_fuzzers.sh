#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds the libFuzzer harnesses with clang (build-fuzz/) and runs each for a bounded time, two at a time.
#
#   tests/fuzz/run_fuzzers.sh [--time SECONDS] [--jobs N] [--build DIR] [--build-only | --no-build]
#                             [--cmake-arg ARG]... [HARNESS...]
#
# Defaults: 60 s each, 2 at once, build-fuzz, every harness. --build-only builds and exits (the
# test command builds them beside its other work), --no-build runs what DIR already holds;
# --cmake-arg passes ARG to the configure (the test command's -g1). Fails (exit 1) when any harness
# finds a crash, a leak, a hang (-timeout) or runs out of memory (-rss_limit_mb); the input
# that did it is kept in DIR/artifacts/HARNESS/ and its log in DIR/logs/HARNESS.log. New
# inputs the fuzzer finds go to DIR/corpus/HARNESS/ (kept between runs, never into the
# repository); the seeds are tests/fuzz/corpus/HARNESS/.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=60 jobs=2 build=build-fuzz steps=build,run
cmake_args=()
all=(settings profile manifest image mjpeg control_socket history_time)
harnesses=()
while [ $# -gt 0 ]; do
    case $1 in
    --time) seconds=$2 && shift 2 ;;
    --jobs) jobs=$2 && shift 2 ;;
    --build) build=$2 && shift 2 ;;
    --build-only) steps=build && shift ;;
    --no-build) steps=run && shift ;;
    --cmake-arg) cmake_args+=("$2") && shift 2 ;;
    -h | --help) sed -n '3,14p' "$0" && exit 0 ;;
    -*) echo "run_fuzzers: unknown option $1" >&2 && exit 2 ;;
    *) harnesses+=("$1") && shift ;;
    esac
done
[ ${#harnesses[@]} -gt 0 ] || harnesses=("${all[@]}")
for h in "${harnesses[@]}"; do
    [ -d "tests/fuzz/corpus/$h" ] || { echo "run_fuzzers: no harness '$h' (${all[*]})" >&2 && exit 2; }
done

# Only the harnesses and the libraries they link are built; every library is instrumented
# (RANGEFINDER_FUZZ: -fsanitize=fuzzer-no-link,address,undefined).
export CCACHE_DIR=${CCACHE_DIR:-${RANGEFINDER_CI_CACHE:-/var/cache/rangefinder-ci}/ccache-host} CCACHE_BASEDIR=$PWD \
    CCACHE_NOHASHDIR=true
build_harnesses() {
    launcher=()
    command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    mkdir -p "$build"
    cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
        -DRANGEFINDER_FUZZ=ON -DRANGEFINDER_WITH_LIBCAMERA=OFF \
        -DRANGEFINDER_BENCHMARKS=OFF "${launcher[@]}" "${cmake_args[@]}" >"$build/configure.log" ||
        { cat "$build/configure.log" >&2 && exit 1; }
    targets=(--target rangefinder_fuzzers) # all at once: make builds several targets one by one
    if [ ${#harnesses[@]} -lt ${#all[@]} ]; then
        targets=()
        for h in "${harnesses[@]}"; do targets+=(--target "fuzz_$h"); done
    fi
    cmake --build "$build" -j"$jobs" "${targets[@]}"
}
[[ $steps != *build* ]] || build_harnesses
[[ $steps == *run* ]] || exit 0

# One harness: the fuzzer's own corpus first (it writes there), the seeds read only.
run_one() {
    local h=$1
    mkdir -p "$build/corpus/$h" "$build/artifacts/$h" "$build/logs"
    if ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 \
        UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
        "$build/tests/fuzz/fuzz_$h" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
        -seed="${FUZZ_SEED:-1}" -print_final_stats=1 -artifact_prefix="$build/artifacts/$h/" \
        "$build/corpus/$h" "tests/fuzz/corpus/$h" >"$build/logs/$h.log" 2>&1; then
        echo "fuzz $h: ok, $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/logs/$h.log" |
            grep -o '[0-9]*$') runs in ${seconds} s, $(grep -oE 'cov: [0-9]+' "$build/logs/$h.log" |
            tail -1)"
    else
        echo "fuzz $h: FAILED (log $build/logs/$h.log, input in $build/artifacts/$h/):" >&2
        grep -E '^==[0-9]+==|ERROR|SUMMARY|property broken|runtime error' "$build/logs/$h.log" |
            head -20 >&2
        return 1
    fi
}

failed=0
running=0
for h in "${harnesses[@]}"; do
    if [ "$running" -ge "$jobs" ]; then
        wait -n || failed=1
        running=$((running - 1))
    fi
    run_one "$h" &
    running=$((running + 1))
done
while [ "$running" -gt 0 ]; do
    wait -n || failed=1
    running=$((running - 1))
done
[ "$failed" -eq 0 ] || { echo "run_fuzzers: a harness found a fault" >&2 && exit 1; }
echo "run_fuzzers: ${#harnesses[@]} harnesses, ${seconds} s each, nothing found"
