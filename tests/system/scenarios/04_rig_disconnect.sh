# SPDX-License-Identifier: Apache-2.0
# Rig self-check: vivid's `disconnect` control is a simulated unplug: a streaming capture fd
# gets POLLERR and then ENODEV, the camera's feeder loses its output node too, new opens fail
# while any fd is still open, the other camera goes on, and once the last fd is closed vivid
# reconnects the camera by itself, with the loopback set up as before.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
rig_check "the right feeder streams" rig_feeder_start right "$RIG_NOISE_DATASET"
rig_spawn grab "$RIG_TOOLS_DIR/rig_frame_grab" --device "$RIG_RIGHT_CAP" --until-lost \
    --ready-file "$RIG_SCENARIO_DIR/grab.ready" --timeout 30
rig_check "the right camera streams" rig_wait_until 10 test -e "$RIG_SCENARIO_DIR/grab.ready"
exec 9<>"$RIG_RIGHT_CAP" # an fd that stays open keeps the camera disconnected
rig_check "the disconnect control is accepted" rig_camera_disconnect right
rig_wait grab 10
rc=$?
cat "$RIG_SCENARIO_DIR/grab.log"
rig_check "the capture fd saw POLLERR, then ENODEV" test $rc -eq 0
rig_wait feeder-right 10
rc=$?
cat "$RIG_SCENARIO_DIR/feeder-right.log"
rig_check "the feeder saw its output node lost (exit 3)" test $rc -eq 3
rig_check "a new open of the right camera fails while an fd is open" \
    eval "! v4l2-ctl -d $RIG_RIGHT_CAP --info >/dev/null 2>&1"
rig_check "the left camera still streams" \
    "$RIG_TOOLS_DIR/rig_frame_grab" --device "$RIG_LEFT_CAP" --frames 1 --out "$RIG_SCENARIO_DIR/left"
exec 9>&-
rig_check "with the last fd closed the right camera is back" rig_node_works "$RIG_RIGHT_CAP"
rig_check "and its loopback is bit-exact again, without a reload" \
    rig_loopback_check right "$RIG_NOISE_DATASET"
