#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs a test's command and checks its exit status and its output together (ctest's
# PASS_REGULAR_EXPRESSION alone ignores the exit status, so a crash that printed the line passes).
#
#   tests/tools/expect_run.sh --status N [--output REGEX]... [--reject REGEX]... -- COMMAND [ARG...]
#
# Prints COMMAND's output (stdout and stderr together, once it has ended), then exits 0 only
# when COMMAND exited with status N, every --output REGEX (grep -E) matches a line of the
# output and no --reject REGEX does; 1 otherwise, with a line for each expectation not met;
# 2 on a usage error.
set -euo pipefail
usage() {
    echo "expect_run: $1 (usage: expect_run.sh --status N [--output REGEX]... [--reject REGEX]... -- COMMAND...)" >&2
    exit 2
}
want=
outputs=()
rejects=()
while [ $# -gt 0 ]; do
    case $1 in
    --status) [ $# -ge 2 ] || usage "--status takes a number"; want=$2; shift 2 ;;
    --output) [ $# -ge 2 ] || usage "--output takes a regex"; outputs+=("$2"); shift 2 ;;
    --reject) [ $# -ge 2 ] || usage "--reject takes a regex"; rejects+=("$2"); shift 2 ;;
    --) shift; break ;;
    *) usage "unknown argument $1" ;;
    esac
done
[[ $want =~ ^[0-9]+$ ]] || usage "--status N is required"
[ $# -gt 0 ] || usage "no command after --"

log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
"$@" >"$log" 2>&1 </dev/null || status=$?
cat "$log"

failed=0
miss() {
    echo "expect_run: FAIL $*"
    failed=1
}
[ "$status" -eq "$want" ] || miss "$1 exited with status $status, not $want"
for re in ${outputs[@]+"${outputs[@]}"}; do
    grep -qE -- "$re" "$log" || miss "no line of the output matches: $re"
done
for re in ${rejects[@]+"${rejects[@]}"}; do
    grep -qE -- "$re" "$log" && miss "a line of the output matches what must not be there: $re"
done
if [ $failed -eq 0 ]; then
    echo "expect_run: ok: exit status $want, ${#outputs[@]} line(s) expected, ${#rejects[@]} rejected"
fi
exit $failed
