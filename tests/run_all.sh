#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The test command (README, .ci/run): installs what is missing, builds, runs every ctest
# label (lint, unit, data, durability, cad, system, system_arm64, bench, package), the fuzzers
# for a bounded time, then the unit tests again under ASan and UBSan and the threaded ones
# under TSan.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}

bash tests/tools/install_deps.sh --tests

# The three builds compile through ccache, its cache outside the repository (keyed by the
# compiler, its flags and the preprocessed source; paths relative to the checkout, so any clone
# hits): a warm run recompiles only what changed.
export CCACHE_DIR=${CCACHE_DIR:-/var/cache/rangefinder-ci/ccache-host} CCACHE_BASEDIR=$PWD \
    CCACHE_NOHASHDIR=true CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-8G}
export CMAKE_CXX_COMPILER_LAUNCHER=ccache CMAKE_C_COMPILER_LAUNCHER=ccache

# RANGEFINDER_TIDY: the lint label runs clang-tidy too (cache: check_tidy.py, CONTRIBUTING.md).
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRANGEFINDER_WERROR=ON -DRANGEFINDER_TIDY=ON
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

# The libFuzzer harnesses (tests/fuzz/README.md): a clang build of only what they link, each
# run for FUZZ_SECONDS (60), two at a time; any crash, leak, hang or out-of-memory fails.
bash tests/fuzz/run_fuzzers.sh --time "${FUZZ_SECONDS:-60}" --jobs "$jobs"

# The sanitizer build is also the build without libcamera, so both configurations are built.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DRANGEFINDER_SANITIZE=ON -DRANGEFINDER_WERROR=ON \
    -DRANGEFINDER_WITH_LIBCAMERA=OFF
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -L unit

# ThreadSanitizer: only the tests labelled `unit_threads` (the stereo source and its pairer,
# the socket button and its client, rangefinderd with its capture thread) and what they need
# are built. The libraries built without the sanitizer (OpenCV with its TBB worker pool, GDAL
# under imgcodecs) hand memory and locks between threads in ways it cannot see, so their own
# calls are not watched (ignore_noninstrumented_modules); every access our code makes is.
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRANGEFINDER_TSAN=ON \
    -DRANGEFINDER_WERROR=ON -DRANGEFINDER_WITH_LIBCAMERA=OFF
cmake --build build-tsan -j"$jobs" --target rangefinder_threaded_tests
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1 \
    ctest --test-dir build-tsan --output-on-failure -j"$jobs" -L threads
ccache --show-stats | grep -E 'Hits|Misses' || true
echo "run_all: every test passed"
