#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The kernel rig from a build folder under /tmp, which the guest covers with a tmpfs: two
# self-checks that run the build's programs must pass, not be skipped.
#
#   tests/system/tmp_build.sh --build-dir DIR [--budget S]
#
# The folder (mktemp -d under /tmp) gets what the rig takes from a build folder: DIR's rig
# tools and hd44780_decode, copied, and DIR's cached artefacts (a link to its rig-cache, so
# nothing is built again). 00_rig_loopback runs the tools, 06_rig_lcd_screen the decoder,
# which it skips when it cannot see it. The run's output is kept in DIR/tests/system/tmp-build-out.
# Exit status 0 when both pass.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd -P)
build_dir=
budget_s=120
while [ $# -gt 0 ]; do
    case $1 in
    --build-dir) build_dir=$(cd "$2" && pwd -P); shift 2 ;;
    --budget) budget_s=$2; shift 2 ;;
    -h | --help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "tmp-build: unknown argument $1" >&2; exit 2 ;;
    esac
done
[ -n "$build_dir" ] || { echo "tmp-build: --build-dir DIR is required" >&2; exit 2; }

tmp=$(mktemp -d /tmp/rangefinder-rig-build.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/tests/system" "$tmp/tests/tools/hd44780"
find "$build_dir/tests/system" -maxdepth 1 -type f -name 'rig_*' -perm -u+x \
    -exec cp {} "$tmp/tests/system/" \;
cp "$build_dir/tests/tools/hd44780/hd44780_decode" "$tmp/tests/tools/hd44780/"
ln -s "$build_dir/tests/system/rig-cache" "$tmp/tests/system/rig-cache"
echo "tmp-build: the rig with --build-dir $tmp"

status=0
"$here/rig.sh" --build-dir "$tmp" --budget "$budget_s" 00_rig_loopback 06_rig_lcd_screen |
    tee "$tmp/rig.log" || status=$?
saved=$build_dir/tests/system/tmp-build-out
rm -rf "$saved"
mkdir -p "$saved"
cp -r "$tmp/rig.log" "$tmp/tests/system/rig-out" "$tmp/tests/system/rig-out.console.log" "$saved/" 2>/dev/null || true
if ! grep -qx 'rig: 2 passed, 0 failed, 0 skipped' "$tmp/rig.log"; then
    echo "tmp-build: FAIL the rig does not work from a build folder under /tmp"
    exit 1
fi
exit "$status"
