#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fails if the repository depends on something a clone does not have: a path outside it
# (the design notes and source documents it started from are cited in docs/method.md and
# CONTRIBUTING.md, not read from elsewhere), or a Markdown link to a file that is not in it.
set -euo pipefail
cd "$(dirname "$0")/../.."
self=tests/tools/check_self_contained.sh
failed=0

# Paths outside the clone that its first notes lived in, as extended regular expressions.
outside=('\.\./shared' '/work/' 'DESIGN\.md' 'seeds/' 'stereo-distance-device-thesis'
         'phone-sensor-robot-navigation')
for pattern in "${outside[@]}"; do
    if git grep -n -I --untracked -E -e "$pattern" -- . ":!$self"; then
        echo "self-contained: the lines above name '$pattern', which a clone does not have" >&2
        failed=1
    fi
done

# Every relative link of every Markdown file resolves to a file or folder of the clone.
links=0
while IFS= read -r -d '' md; do
    dir=$(dirname "$md")
    while IFS= read -r target; do
        case $target in http://* | https://* | mailto:* | '#'*) continue ;; esac
        path=${target%%#*}
        links=$((links + 1))
        resolved=$(realpath -m --relative-to=. "$dir/$path")
        if [[ $resolved == ../* ]] || [ ! -e "$resolved" ]; then
            echo "self-contained: $md links to $target, which is not in the repository" >&2
            failed=1
        fi
    done < <(grep -oP '\]\(\K[^)\s]+' "$md" || true)
done < <(git ls-files -z --cached --others --exclude-standard -- '*.md')

[ $failed -eq 0 ] || exit 1
echo "self-contained: nothing outside the repository named, $links Markdown links resolve"
