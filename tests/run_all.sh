#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The test command (README, .ci/run): installs what is missing, builds, runs every ctest
# label (lint, unit, data, durability, cad, system, system_arm64, bench, package), the fuzzers
# for a bounded time, then the unit tests again under ASan and UBSan and the threaded ones
# under TSan. Ends with a time table of its stages and slowest tests (tests/tools/stages.sh).
#
# Two queues on the two cores: the caches that are downloads and disk (the arm64 chroot and
# guest kernel, the rig's modules) fill in the background while the main build compiles, and
# the sanitizer and fuzzer builds compile at nice 19 while ctest runs, so they take a core
# only when the tests leave one idle (the single-core QEMU guests, downloads, sleeps). Every
# test runs in the foreground, at normal priority, after what it needs is built.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}

# Every cache outside the repository lives under one root (keyed by its inputs, rebuilt when
# missing): ccache, clang-tidy's results, the build chroot, the guest images, the rig's modules.
# A new machine is imitated by pointing it at an empty folder (CONTRIBUTING.md).
export RANGEFINDER_CI_CACHE=${RANGEFINDER_CI_CACHE:-/var/cache/rangefinder-ci}
export CCACHE_DIR=${CCACHE_DIR:-$RANGEFINDER_CI_CACHE/ccache-host} CCACHE_BASEDIR=$PWD \
    CCACHE_NOHASHDIR=true CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-8G}
export RANGEFINDER_TIDY_CACHE=${RANGEFINDER_TIDY_CACHE:-$RANGEFINDER_CI_CACHE/clang-tidy}
export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache
# The budget's column: warm once a run of this command has passed with these caches.
STAGES_KIND=cold
[ -f "$RANGEFINDER_CI_CACHE/.warm" ] && STAGES_KIND=warm
# shellcheck source=tests/tools/stages.sh
. tests/tools/stages.sh
stages_init

# The build's and the package builds' packages first; the tests' (QEMU, kernels, brokers,
# clang) install in the background while the main build compiles, then the caches fill.
stage deps bash tests/tools/install_deps.sh --packaging
stage_bg setup bash -c 'bash tests/tools/install_deps.sh --tests &&
    { bash tests/tools/warm_caches.sh --build-dir build ||
        echo "run_all: WARNING a cache was not made; the tests that need it make it themselves"; }'

# The CI builds keep line tables only (-g1): backtraces, gdb and the sanitizers' reports still
# name file and line, and the compiles take a quarter less than with full debug information.
ci_flags=(-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS_DEBUG=-g1)
# RANGEFINDER_TIDY: the lint label runs clang-tidy too (cache: check_tidy.py, CONTRIBUTING.md).
# Before the tests' packages are in, what needs one of them (clang-tidy, Google Benchmark) is
# left out; the second configure, after them, has every test.
configure() {
    local tidy=OFF bench=OFF
    ! command -v clang-tidy >/dev/null || tidy=ON
    [ ! -f /usr/include/benchmark/benchmark.h ] || bench=ON
    cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo "${ci_flags[@]}" \
        -DRANGEFINDER_WERROR=ON -DRANGEFINDER_TIDY=$tidy -DRANGEFINDER_BENCHMARKS=$bench
}
stage configure configure
stage build cmake --build build -j"$jobs"

# The sanitizer build is also the build without libcamera, so both configurations are built;
# only what the `unit` label runs is (rangefinder_unit_tests). ThreadSanitizer: only the tests
# labelled `unit_threads` (the stereo source and its pairer, the socket button and its client,
# rangefinderd with its capture thread) and what they need. The fuzzers: a clang build of only
# what they link (tests/fuzz/README.md).
sanitizer_builds() {
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug "${ci_flags[@]}" -DRANGEFINDER_SANITIZE=ON \
        -DRANGEFINDER_WERROR=ON -DRANGEFINDER_WITH_LIBCAMERA=OFF
    cmake --build build-asan -j"$jobs" --target rangefinder_unit_tests
    cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo "${ci_flags[@]}" \
        -DRANGEFINDER_TSAN=ON -DRANGEFINDER_WERROR=ON -DRANGEFINDER_WITH_LIBCAMERA=OFF
    cmake --build build-tsan -j"$jobs" --target rangefinder_threaded_tests
    bash tests/fuzz/run_fuzzers.sh --build-only --jobs "$jobs" --cmake-arg "${ci_flags[0]}"
}
# The tests' packages are in now: configure again, so what the first configure could not find
# (openscad, clang-tidy, Google Benchmark) adds its tests; the rest is not rebuilt.
stage_wait setup
stage reconfigure configure
stage build_again cmake --build build -j"$jobs"
stage_bg sanitizer_builds nice -n 19 bash -c "$(declare -f sanitizer_builds); $(declare -p ci_flags); \
    jobs=$jobs; set -e; sanitizer_builds"

stage ctest ctest_logged build/ctest.log --test-dir build --output-on-failure -j"$jobs"

stage_wait sanitizer_builds
# The libFuzzer harnesses, each run for FUZZ_SECONDS (60), two at a time; any crash, leak, hang
# or out-of-memory fails.
stage fuzz bash tests/fuzz/run_fuzzers.sh --no-build --time "${FUZZ_SECONDS:-60}" --jobs "$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
stage asan_unit ctest_logged build-asan/ctest.log --test-dir build-asan --output-on-failure \
    -j"$jobs" -L unit
unset ASAN_OPTIONS UBSAN_OPTIONS
# The libraries built without the sanitizer (OpenCV with its TBB worker pool, GDAL under
# imgcodecs) hand memory and locks between threads in ways it cannot see, so their own calls are
# not watched (ignore_noninstrumented_modules); every access our code makes is.
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1
stage tsan_threads ctest_logged build-tsan/ctest.log --test-dir build-tsan --output-on-failure \
    -j"$jobs" -L threads
unset TSAN_OPTIONS
ccache --show-stats | grep -E 'Hits|Misses' || true
stages_table
touch "$RANGEFINDER_CI_CACHE/.warm"
echo "run_all: every test passed"
