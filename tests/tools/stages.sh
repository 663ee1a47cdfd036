# SPDX-License-Identifier: Apache-2.0
# The test command's stages (sourced by tests/run_all.sh): each timed, the background ones
# logged to a file, and at the end (or at the first failure) a table of every stage's wall
# time, the ten slowest tests from ctest's own timing and a warning line for each stage or
# test over its share in tests/ci_budget.txt.
# shellcheck shell=bash

STAGES_LOG_DIR=${STAGES_LOG_DIR:-build/stages}
STAGES_BUDGET=${STAGES_BUDGET:-tests/ci_budget.txt}
STAGES_KIND=${STAGES_KIND:-warm} # warm or cold: which column of the budget applies
STAGES_STARTED=$SECONDS
declare -A STAGES_PID=()
STAGES_ROWS=()  # "name seconds status"
STAGES_CTEST=() # ctest logs whose per-test times the table reads

stages_init() {
    mkdir -p "$STAGES_LOG_DIR"
    STAGES_LOG_DIR=$(cd "$STAGES_LOG_DIR" && pwd)
}

# stage NAME COMMAND...: runs COMMAND in the foreground and records its wall time; on failure
# prints the table so far and exits with COMMAND's status.
stage() {
    local name=$1 started=$SECONDS status=0
    shift
    echo "run_all: stage $name: $*"
    "$@" || status=$?
    STAGES_ROWS+=("$name $((SECONDS - started)) $([ $status -eq 0 ] && echo ok || echo FAILED)")
    if [ $status -ne 0 ]; then
        echo "run_all: stage $name failed (exit $status)" >&2
        stages_table
        exit $status
    fi
}

# stage_bg NAME COMMAND...: starts COMMAND in the background, its output in
# $STAGES_LOG_DIR/NAME.log; stage_wait NAME collects it.
stage_bg() {
    local name=$1
    shift
    echo "run_all: stage $name (background, log $STAGES_LOG_DIR/$name.log): $*"
    (
        started=$SECONDS status=0
        "$@" >"$STAGES_LOG_DIR/$name.log" 2>&1 || status=$?
        echo "$((SECONDS - started)) $status" >"$STAGES_LOG_DIR/$name.time"
        exit $status
    ) &
    STAGES_PID[$name]=$!
}

# stage_wait NAME [--optional]: waits for a background stage. A failure fails the run (its
# log's end printed), unless --optional: then it is a warning line (a cache a later test
# fills itself, and fails there with its own message).
stage_wait() {
    local name=$1 optional=${2:-} status=0 waited=$SECONDS
    wait "${STAGES_PID[$name]}" || status=$?
    local took
    took=$(cut -d' ' -f1 "$STAGES_LOG_DIR/$name.time" 2>/dev/null || echo "?")
    echo "run_all: stage $name done ($took s, waited $((SECONDS - waited)) s for it)"
    STAGES_ROWS+=("$name(bg) $took $([ $status -eq 0 ] && echo ok || echo FAILED)")
    [ $status -eq 0 ] && return 0
    tail -n 40 "$STAGES_LOG_DIR/$name.log" >&2
    if [ "$optional" = --optional ]; then
        echo "run_all: WARNING background stage $name failed (exit $status); the tests that need it make it themselves" >&2
        return 0
    fi
    echo "run_all: stage $name failed (exit $status, log $STAGES_LOG_DIR/$name.log)" >&2
    stages_table
    exit $status
}

# ctest_logged LOG CTEST-ARG...: ctest with its output also in LOG, whose per-test times the
# table reads.
ctest_logged() {
    local log=$1
    shift
    STAGES_CTEST+=("$log")
    ctest "$@" 2>&1 | tee "$log"
}

# stages_share NAME: the stage's or test's share in seconds for this kind of run, or nothing.
stages_share() {
    [ -f "$STAGES_BUDGET" ] || return 0
    awk -v n="$1" -v col="$([ "$STAGES_KIND" = cold ] && echo 3 || echo 2)" \
        '!/^#/ && $1 == n { print $col }' "$STAGES_BUDGET"
}

# stages_over NAME SECONDS: a warning line when SECONDS is past NAME's share.
stages_over() {
    local share
    share=$(stages_share "$1")
    if [ -n "$share" ] && [ "$2" -gt "$share" ] 2>/dev/null; then
        echo "run_all: WARNING $1 took $2 s, over its $STAGES_KIND share of $share s ($STAGES_BUDGET)"
    fi
}

stages_table() {
    local row name secs status total=$((SECONDS - STAGES_STARTED))
    echo
    echo "run_all: time table ($STAGES_KIND caches), wall seconds"
    printf '  %-22s %7s  %s\n' stage seconds status
    for row in "${STAGES_ROWS[@]}"; do
        read -r name secs status <<<"$row"
        printf '  %-22s %7s  %s\n' "$name" "$secs" "$status"
    done
    printf '  %-22s %7s\n' total "$total"
    local tests
    tests=$(stages_test_times)
    if [ -n "$tests" ]; then
        echo "run_all: the ten slowest tests (ctest's timing)"
        # awk takes the first ten: `head` would close the pipe on sort, whose SIGPIPE fails the
        # pipeline under pipefail.
        sort -k2,2nr <<<"$tests" | awk 'NR <= 10 { printf "  %-46s %8.1f s  %s\n", $1, $2, $3 }'
    fi
    {
        for row in "${STAGES_ROWS[@]}"; do
            read -r name secs status <<<"$row"
            stages_over "${name%(bg)}" "$secs"
        done
        while read -r name secs _; do
            [ -n "$name" ] && stages_over "$name" "${secs%.*}"
        done <<<"$tests"
        stages_over total "$total"
    } | sed '/^$/d'
}

# The tests of every ctest log: "name seconds log" a line, from lines such as
# "  12/826 Test  #40: package_arm64 ..........   Passed  556.32 sec".
stages_test_times() {
    local log
    for log in "${STAGES_CTEST[@]}"; do
        [ -f "$log" ] || continue
        sed -n 's/^ *[0-9]*\/[0-9]* Test *#[0-9]*: \([^ ]*\) .* \([0-9.]*\) sec$/\1 \2/p' "$log" |
            awk -v l="$(basename "$(dirname "$log")")" '{ print $1, $2, l }'
    done
}
