# SPDX-License-Identifier: Apache-2.0
# Rig self-check: vivid cannot be unloaded while a program holds one of its nodes open, can
# be once every fd is closed, and after the reload both loopbacks work again.
# shellcheck shell=bash # sourced after guest/lib.sh by guest/run_scenarios.sh
exec 9<>"$RIG_LEFT_CAP"
rig_check "vivid is busy while a capture fd is open" eval "! modprobe -r vivid 2>/dev/null"
exec 9>&-
rig_check "the feeder streams before the replug" rig_feeder_start left "$RIG_NOISE_DATASET"
t=$EPOCHREALTIME
rig_check "unload and reload with the fds closed (the feeder is stopped and restarted)" \
    rig_vivid_reload 5
echo "  replug took $(((${EPOCHREALTIME/./} - ${t/./}) / 1000)) ms"
rig_check "the left feeder was restarted on the new node" rig_alive feeder-left
rig_feeder_stop left
rig_check "the left loopback is bit-exact after the reload" \
    rig_loopback_check left "$RIG_NOISE_DATASET"
rig_check "the right loopback is bit-exact after the reload" \
    rig_loopback_check right "$RIG_NOISE_DATASET"
