#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# hd44780_decode for the arm64 guest ($RIG_LCD_DECODER): the trace on stdin and the arguments go to the host's decoder through the output share.
# arm64/boot.sh's decode loop runs the host's build of tests/tools/hd44780/hd44780_decode on
# REQ.trace with REQ.args once REQ.req exists and answers with REQ.out, REQ.err and REQ.rc.
set -u
enable -f /usr/lib/bash/sleep sleep 2>/dev/null # no fork a poll (bash-builtins)
dir=$RIG_OUT/decode
req=$dir/$$-${EPOCHREALTIME/./}
cat >"$req.trace"
printf '%s\0' "$@" >"$req.args"
: >"$req.req" # last: the host takes the request once this exists
deadline=$((${EPOCHREALTIME/./} + 30000000))
until [ -e "$req.rc" ] || [ "${EPOCHREALTIME/./}" -gt $deadline ]; do sleep 0.05; done
if [ ! -e "$req.rc" ]; then
    echo "lcd_decode_remote: no answer from the host's decoder within 30 s" >&2
    exit 2
fi
cat "$req.out"
cat "$req.err" >&2
read -r rc <"$req.rc"
rm -f "$req".*
exit "$rc"
