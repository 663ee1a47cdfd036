#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The test command (README, .ci/run): installs what is missing, builds, runs every ctest
# label (lint, unit, data, system, bench), then the unit tests again under ASan and UBSan
# and the threaded ones under TSan.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}

bash tests/tools/install_deps.sh --tests

cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRANGEFINDER_WERROR=ON
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

# The sanitizer build is also the build without libcamera, so both configurations are built.
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DRANGEFINDER_SANITIZE=ON -DRANGEFINDER_WERROR=ON \
    -DRANGEFINDER_WITH_LIBCAMERA=OFF
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -L unit

# ThreadSanitizer: only the tests labelled `unit_threads` (the stereo source and its pairer,
# the socket button and its client, rangefinderd with its capture thread) and what they need
# are built. They run on one CPU, one at a time: OpenCV's TBB worker pool, built without the
# sanitizer, then has no workers (TBB sizes it by the CPUs a process may use), so no buffer
# passes through synchronisation the sanitizer cannot see, and the daemon tests' timing holds
# at its speed. Our threads still interleave, and a race is found by its missing
# happens-before, not by timing. tests/tsan.supp: third-party findings only.
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRANGEFINDER_TSAN=ON \
    -DRANGEFINDER_WERROR=ON -DRANGEFINDER_WITH_LIBCAMERA=OFF
cmake --build build-tsan -j"$jobs" --target rangefinder_threaded_tests
TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/tsan.supp" \
    taskset -c 0 ctest --test-dir build-tsan --output-on-failure -j1 -L threads
echo "run_all: every test passed"
