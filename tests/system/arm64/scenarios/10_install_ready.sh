# SPDX-License-Identifier: Apache-2.0
# arm64: `apt-get install ./rangefinder_*.deb` with no network makes the user and state directory and starts the service; set up for the guest's devices it reaches Ready.
# shellcheck shell=bash disable=SC2016 # sourced after guest/lib.sh; eval '...' expands when its check runs
# rig-dataset: tests/data/exp2
# shellcheck source=../guest/service.sh
. "$RIG_SOURCE_DIR/tests/system/arm64/guest/service.sh"
deb=
rig_check "the arm64 package is in the share" a64_deb deb
echo "  package: ${deb##*/}"
[ "${A64_NEGATIVE_CONTROL:-}" != mask ] || {
    echo "  negative control: $A64_UNIT masked before the install"
    systemctl mask "$A64_UNIT"
}
a64_journal_follow
rig_check "apt-get install ./${deb##*/} installs it (no network in the guest)" a64_install
tail -n 5 "$RIG_SCENARIO_DIR/apt.log" | sed 's/^/  apt: /'
rig_check "the package made the user rangefinder" getent passwd rangefinder
rig_check "in the groups video, gpio and i2c ($(id -nG rangefinder 2>&1))" \
    a64_in_groups rangefinder video gpio i2c
rig_check "and the state directory /var/lib/rangefinder, rangefinder's, mode 750" \
    test "$(stat -c '%U %a' /var/lib/rangefinder 2>/dev/null)" = "rangefinder 750"
rig_check "the unit is enabled" test "$(systemctl is-enabled "$A64_UNIT" 2>&1)" = enabled
started=
a64_prop ExecMainStartTimestampMonotonic started
rig_check "systemd started it when the package was installed" test "${started:-0}" -gt 0
a64_show ActiveState SubState StatusText NRestarts Result
systemctl status --no-pager "$A64_UNIT" >"$RIG_SCENARIO_DIR/status-installed.txt" 2>&1

rig_check "the package's udev rule names vivid's nodes /dev/rangefinder/left|right (ports faked)" \
    a64_vivid_ports
rig_check "/dev/rangefinder/left is vivid instance 0's capture node ($RIG_LEFT_CAP)" \
    a64_link_is left "$RIG_LEFT_CAP"
rig_check "/dev/rangefinder/right is instance 1's ($RIG_RIGHT_CAP)" a64_link_is right "$RIG_RIGHT_CAP"
rig_check "the package's rules give $RIG_GPIO_CHIP to group gpio" \
    test "$(stat -c %G "$RIG_GPIO_CHIP")" = gpio
rig_check "and $RIG_I2C_DEV to group i2c" test "$(stat -c %G "$RIG_I2C_DEV")" = i2c

rig_check "both cameras see exp2's 40 cm pairs" rig_feed_both --rows actual_cm=40.0 tests/data/exp2
rig_check "vivid drops 90 % of its frames, as in the kernel rig" a64_slow_camera_frames
rig_check "the settings and the drop-in for the guest's devices are written" a64_configure
rig_check "after a restart systemd reports StatusText=Ready (within 90 s)" a64_restart
a64_show ActiveState SubState StatusText MainPID NRestarts
pid=
a64_prop MainPID pid
rig_check "the daemon runs as rangefinder" test "$(ps -o user= -p "${pid:-1}")" = rangefinder
rig_check "its journal says it set up the LCD ($RIG_I2C_DEV, 16x2)" \
    rig_daemon_wait_for "Lcd: hd44780 $RIG_I2C_DEV 0x27: 16x2 ready" 10
rig_check "and that both cameras stream" rig_daemon_wait_for 'Camera: cameras streaming' 30
rig_check "the LCD shows the Ready screen (decoded strictly on the host)" \
    rig_wait_until 20 rig_daemon_shows '^Ready         ▣▣$' '^Aim, press      $'
rig_daemon_screen "$RIG_SCENARIO_DIR/screen.txt"
rig_check "the journal has no error of it" eval '! rig_daemon_logged "^(emerg|alert|critical|error) "'
