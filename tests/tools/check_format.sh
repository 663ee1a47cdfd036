#!/usr/bin/env bash
# Fails if any C++ source in the project differs from what clang-format (.clang-format) makes of it.
set -euo pipefail
cd "$(dirname "$0")/../.."
mapfile -t files < <(find app drivers ui tests -type f \( -name '*.cpp' -o -name '*.h' \) \
    -not -path 'tests/data/*/*' | sort)
[ ${#files[@]} -gt 0 ] || exit 0
clang-format --dry-run --Werror "${files[@]}"
echo "format: ${#files[@]} files clean"
