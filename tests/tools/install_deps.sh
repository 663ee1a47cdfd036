#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the Debian packages listed in debian-packages.txt (apt-get; needs root): what the
# build needs, with --packaging also what the package builds need, with --tests everything.
# Skips the network entirely when every one of them is already installed.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
case "${1:-}" in
--tests) sections="build packaging tests" ;;
--packaging) sections="build packaging" ;;
"") sections=build ;;
*) echo "usage: install_deps.sh [--packaging | --tests]" >&2; exit 2 ;;
esac
mapfile -t pkgs < <(awk -v want=" $sections " '
    BEGIN { section = "build" }
    /^\[[a-z]+\]/ { section = substr($1, 2, length($1) - 2); next }
    { sub(/#.*/, ""); gsub(/^[ \t]+|[ \t]+$/, "") }
    $0 != "" && index(want, " " section " ") { print }' "$here/debian-packages.txt")
missing=()
for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "install_deps: all ${#pkgs[@]} packages present"
    exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
    echo "install_deps: missing ${missing[*]}; run as root (or with sudo)" >&2
    exit 1
fi
echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
