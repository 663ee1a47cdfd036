#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The layer check's own test: on a fixture that crosses its table it fails and names each crossing.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
fixture=$here/layers_fixture
python=${1:-python3} # the interpreter CMake found, as ctest passes it
status=0
out=$("$python" "$here/check_layers.py" --root "$fixture" --doc "$fixture/architecture.md" \
    --links "$fixture/links.txt" 2>&1) || status=$?
echo "$out"
fail() {
    echo "check_layers_test: $*" >&2
    exit 1
}
[ "$status" -eq 1 ] || fail "exit $status on a tree that crosses its table (want 1)"
for want in \
    'low/low.h:4: includes high/high.h: low may use nothing else' \
    'high/high.h:4: includes sqlite3.h: <sqlite3.h> is included only in low/*.cpp' \
    'stray/stray.cpp: in no folder of the layer table' \
    'fixture_low (low) links fixture_high (high): low may use nothing else' \
    'high: the build defines fixture_extra, fixture_high; the table says fixture_high' \
    '5 crossing(s)'; do
    grep -qF -- "$want" <<<"$out" || fail "did not say: $want"
done
echo "check_layers_test: the check names all 5 crossings of the fixture and nothing else"
