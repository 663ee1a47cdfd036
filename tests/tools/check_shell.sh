#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs shellcheck (settings in .shellcheckrc) over every shell script of the repository: the
# *.sh files and every file whose #! line names a shell. Fails on any finding.
set -euo pipefail
cd "$(dirname "$0")/../.."
command -v shellcheck >/dev/null || {
    echo "shell: no shellcheck (package shellcheck, tests/tools/debian-packages.txt)" >&2
    exit 1
}

scripts=()
while IFS= read -r -d '' f; do
    [ -f "$f" ] && scripts+=("$f")
done < <(git ls-files -z --cached --others --exclude-standard -- '*.sh')
# Scripts without the .sh name (.ci/run, the initramfs' init, ...): a first line #!.../sh,
# bash, dash or "busybox sh".
while IFS= read -r -d '' f; do
    case $f in *.sh) continue ;; esac
    IFS= read -r first <"$f" || true
    if [[ $first =~ ^\#!.*[/[:space:]](ba|da)?sh([[:space:]]|$) ]]; then
        scripts+=("$f")
    fi
done < <(git grep -z -l -I --untracked -e '^#!' -- . ':!*.sh')

if [ ${#scripts[@]} -eq 0 ]; then
    echo "shell: no shell script found" >&2
    exit 1
fi
if ! shellcheck "${scripts[@]}"; then
    echo "shell: shellcheck found something in the ${#scripts[@]} scripts above" >&2
    exit 1
fi
echo "shell: ${#scripts[@]} scripts, shellcheck finds nothing"
