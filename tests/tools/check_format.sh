#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fails if any C++ source in the project differs from what clang-format (.clang-format) makes
# of it; with --fix, formats them in place instead.
set -euo pipefail
cd "$(dirname "$0")/../.."
mapfile -t files < <(find base app drivers ui tests -type f \( -name '*.cpp' -o -name '*.h' \) \
    -not -path 'tests/data/*/*' | sort)
[ ${#files[@]} -gt 0 ] || exit 0
if [ "${1:-}" = "--fix" ]; then
    clang-format -i "${files[@]}"
    exit 0
fi
clang-format --dry-run --Werror "${files[@]}"
echo "format: ${#files[@]} files clean"
