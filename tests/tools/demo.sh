#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The README's main job: installs what the build needs, builds the two programs, measures the
# bundled sample pair with `rangefinder`, then runs the appliance itself (`rangefinderd
# --demo`) on replayed frames with the LCD drawn in the terminal. At a terminal, space or
# Enter is the trigger, `l` a long press, Ctrl-C ends it; without one it presses once,
# prints the result screen and exits 0.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash tests/tools/install_deps.sh
cmake -S . -B build-demo -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=OFF >/dev/null
cmake --build build-demo -j"${JOBS:-2}" --target rangefinder rangefinderd
echo "== rangefinder measure: the bundled pair, a red disc 35 cm away"
build-demo/app/cli/rangefinder measure --left tests/data/sample/left.png \
    --right tests/data/sample/right.png
echo "== rangefinderd --demo: the appliance on replayed frames"
exec build-demo/app/daemon/rangefinderd --demo tests/data/demo
