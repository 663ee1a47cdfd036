#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fails if a source file tracked by git lacks the SPDX line of the project's licence at its
# top (line 1, or line 2 after a shebang); with --fix, inserts it where it is missing.
set -euo pipefail
cd "$(dirname "$0")/../.."
license=Apache-2.0
fix=0
[ "${1:-}" = "--fix" ] && fix=1

# The comment leader of a source file by its name; nothing for data (frames, manifests, docs).
leader() {
    case "$1" in
    tests/data/*/*) ;; # recorded datasets and their profiles
    *.cpp | *.h | *.scad | *.dot | systemd/*-poweroff.rules) echo '//' ;;
    *.sh | *.py | */CMakeLists.txt | CMakeLists.txt | *.cmake | *.in | *.rules | *.sysusers | \
        *.tmpfiles | .ci/run | */initramfs/init | debian/rules | debian/*.postinst | \
        debian/*.postrm | debian/*.prerm | debian/*.preinst | .clang-tidy | .editorconfig | .shellcheckrc | \
        tests/tools/debian-packages.txt)
        echo '#' ;;
    esac
}

missing=()
while IFS= read -r -d '' f; do
    [ -f "$f" ] || continue
    lead=$(leader "$f")
    [ -n "$lead" ] || continue
    line="$lead SPDX-License-Identifier: $license"
    if head -n 2 "$f" | grep -qxF -- "$line"; then
        continue
    fi
    if [ $fix -eq 0 ]; then
        missing+=("$f")
        continue
    fi
    if head -n 1 "$f" | grep -q '^#!'; then
        sed -i "1a $line" "$f"
    else
        sed -i "1i $line" "$f"
    fi
done < <(git ls-files -z --cached --others --exclude-standard)

if [ ${#missing[@]} -gt 0 ]; then
    printf 'spdx: %s: no "SPDX-License-Identifier: '"$license"'" line at its top\n' "${missing[@]}" >&2
    echo "spdx: ${#missing[@]} files without the licence line (tests/tools/check_spdx.sh --fix adds it)" >&2
    exit 1
fi
[ $fix -eq 1 ] || echo "spdx: every source file carries SPDX-License-Identifier: $license"
