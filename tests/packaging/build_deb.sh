#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The Debian package in one command: build_deb.sh amd64|arm64 -> out/rangefinder_<ver>_<arch>.deb.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
# shellcheck source=tests/packaging/lib.sh
source "$here/lib.sh"

usage() {
    cat <<USAGE
usage: build_deb.sh amd64|arm64 [--out DIR] [--check | --nocheck] [--labels REGEX] [--jobs N]

Builds the rangefinder package from this checkout (its tracked files, with uncommitted
changes) with dpkg-buildpackage, version from git describe, into DIR (default out/):
rangefinder_<ver>_<arch>.deb, its -dbgsym .deb, .buildinfo, .changes and .build (the log).
  amd64  on this machine (Debian 12; missing build dependencies are installed with
         apt-get build-dep); --nocheck by default: the test command tests the main build.
  arm64  cross-compiled (dpkg-buildpackage -a arm64) in a cached Debian 12 chroot made by
         mmdebstrap under $(pkg_cache_root); --check by default: the ctest labels matching
         REGEX (default unit) run on the arm64 binaries under qemu-user. The build's
         executables are copied to DIR/build-arm64/ (the system rig's tools among them).
Exit codes: 0 built (and the tests passed), 1 the build or a test failed, 2 usage.
USAGE
}

arch=${1:-}
[[ $arch == amd64 || $arch == arm64 ]] || { usage >&2; exit 2; }
shift
out=$src/out check='' labels=unit jobs=${JOBS:-2}
while [ $# -gt 0 ]; do
    case $1 in
    --out) out=${2:?--out needs a folder}; shift ;;
    --check) check=yes ;;
    --nocheck) check=no ;;
    --labels) labels=${2:?--labels needs a regular expression}; shift ;;
    --jobs) jobs=${2:?--jobs needs a number}; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "build_deb: unknown option $1" >&2; usage >&2; exit 2 ;;
    esac
    shift
done
[ -n "$check" ] || { [ "$arch" = arm64 ] && check=yes || check=no; }
[ "$(id -u)" -eq 0 ] || { echo "build_deb: run as root (chroot, mounts, apt-get)" >&2; exit 1; }

version=$(pkg_version "$src")
mkdir -p "$out"
out=$(cd "$out" && pwd)
rm -rf "$out"/rangefinder*_"$arch".* "$out"/rangefinder-dbgsym_*_"$arch".*
[ "$arch" = arm64 ] && rm -rf "$out/build-arm64"
log=$out/rangefinder_${version}_$arch.build
options="parallel=$jobs" profiles=
if [ "$check" = no ]; then
    options+=" nocheck"
    profiles=nocheck
fi
pkg_log "rangefinder $version for $arch (tests: $check${labels:+, labels $labels})"
started=$SECONDS
if [ "$arch" = amd64 ]; then
    build=(pkg_build_native "$src" "$version" "$options" "$profiles" "$labels" "$out")
else
    build=(pkg_build_cross "$arch" "$src" "$version" "$options" "$profiles" "$labels" "$out")
fi
if ! "${build[@]}" 2>&1 | tee "$log"; then
    pkg_log "the $arch build failed after $((SECONDS - started)) s (log: $log)"
    exit 1
fi
deb=$out/rangefinder_${version}_$arch.deb
[ -f "$deb" ] || { pkg_log "no $deb: the build failed (log: $log)"; exit 1; }
pkg_log "built $deb in $((SECONDS - started)) s"
echo "$deb"
