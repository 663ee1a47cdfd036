#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fails if a committed diagram (an .svg beside its Graphviz .dot) is not what dot draws of it.
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v dot >/dev/null || {
    echo "diagrams: dot not found (Debian package graphviz, tests/tools/debian-packages.txt)" >&2
    exit 1
}
stale=0
while IFS= read -r -d '' source; do
    svg=${source%.dot}.svg
    if ! dot -Tsvg "$source" | cmp -s - "$svg"; then
        echo "diagrams: $svg is not what dot draws of $source (dot -Tsvg $source -o $svg)" >&2
        stale=1
    fi
done < <(git ls-files -z '*.dot')
[ $stale -eq 0 ] && echo "diagrams: every .svg is drawn from its .dot"
exit $stale
