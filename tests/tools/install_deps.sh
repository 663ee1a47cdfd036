#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the Debian packages listed in debian-packages.txt (apt-get; needs root): what the
# build needs, and with --tests also what the tests need. Skips the network entirely when
# every one of them is already installed.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if [ "${1:-}" = "--tests" ]; then
    mapfile -t pkgs < <(sed -e 's/#.*//' -e '/^\s*$/d' -e '/^\[tests\]/d' "$here/debian-packages.txt")
else
    mapfile -t pkgs < <(sed -e 's/#.*//' -e '/^\[tests\]/,$d' -e '/^\s*$/d' "$here/debian-packages.txt")
fi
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
