#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# The arm64 guest's program (rangefinder-ci.service): the kernel rig's runner over the scenarios, then the 5 s press that powers off.
set -u
export RIG_OUT=/rig/out
# shellcheck disable=SC1091 # written by arm64/boot.sh for each run
. "$RIG_OUT/rig.env"
export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin
export HOME=/root LANG=C.UTF-8
echo "arm64: multi-user reached after $(cut -d' ' -f1 /proc/uptime) s"
bash "$RIG_SOURCE_DIR/tests/system/guest/run_scenarios.sh"
echo "arm64: the scenarios ended (exit status $?)"

# The last scenario stops the guest, so it runs here, after the runner has written its lines;
# its result is written when shutdown stops this unit (the scenario's TERM trap) or, when
# nothing stops the guest, by the scenario itself before the fallback poweroff below.
if [ -n "${A64_POWEROFF_SCENARIO:-}" ]; then
    export RIG_SCENARIO_NAME=${A64_POWEROFF_SCENARIO##*/}
    RIG_SCENARIO_NAME=${RIG_SCENARIO_NAME%.sh}
    export RIG_SCENARIO_DIR=$RIG_OUT/$RIG_SCENARIO_NAME
    mkdir -p "$RIG_SCENARIO_DIR"
    echo "--- $RIG_SCENARIO_NAME"
    bash -c '. "$1"; . "$2"' _ "$RIG_SOURCE_DIR/tests/system/guest/lib.sh" "$A64_POWEROFF_SCENARIO" \
        2>&1 | tee "$RIG_SCENARIO_DIR/output.log"
fi
echo "arm64: powering off"
sync
systemctl poweroff
