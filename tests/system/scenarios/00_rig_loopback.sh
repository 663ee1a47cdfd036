# SPDX-License-Identifier: Apache-2.0
# Rig self-check: frames written to each vivid output node come back on its capture node
# byte for byte (the left camera is vivid instance 0, the right one instance 1).
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
rig_check "the left capture node returns the left frames bit for bit" \
    rig_loopback_check left "$RIG_NOISE_DATASET"
rig_check "the right capture node returns the right frames bit for bit" \
    rig_loopback_check right "$RIG_NOISE_DATASET"
