#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Checks of a built package (ctest label package): lintian, the hardening flags, and for arm64
# the maintainer scripts in a throwaway overlay of the build chroot.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
# shellcheck source=tests/packaging/lib.sh
source "$here/lib.sh"

usage() {
    cat <<USAGE
usage: check_deb.sh lintian|hardening|version|lifecycle DIR ARCH

DIR holds build_deb.sh's output for ARCH (rangefinder_<ver>_<arch>.deb, .changes, .build).
  lintian    lintian on the .changes (and the source package, where built) fails on any
             error or warning that debian/*lintian-overrides does not list with its reason
  hardening  hardening-check on every ELF file in the .deb, blhc on the build log
  version    rangefinder --version and rangefinderd --version print the package's version
  lifecycle  (arm64) install, upgrade, remove, install again and purge in an overlay of the
             build chroot: the user, the folders, the conffile and the history kept or gone
Exit codes: 0 passed, 1 failed, 2 usage.
USAGE
}

check=${1:-} dir=${2:-} arch=${3:-}
if [ -z "$arch" ] || [ ! -d "$dir" ]; then usage >&2; exit 2; fi
deb=$(find "$dir" -maxdepth 1 -name "rangefinder_*_$arch.deb" -print -quit)
[ -n "$deb" ] || { echo "check_deb: no rangefinder_*_$arch.deb in $dir" >&2; exit 1; }
version=$(dpkg-deb -f "$deb" Version)

check_lintian() {
    local changes
    changes=$(ls "$dir"/rangefinder_"${version}"_"$arch".changes)
    # (not --show-overrides: with it lintian 2.116 exits 2 on overridden tags)
    lintian --allow-root --fail-on error,warning --info "$changes"
    echo "check_deb: lintian: no error or warning that is not overridden ($(basename "$changes"));" \
        "overridden, with the reasons in debian/*lintian-overrides:"
    grep -hv '^#' "$src"/debian/*lintian-overrides "$src"/debian/source/lintian-overrides \
        2>/dev/null | sed 's/^/  /' || true
}

# Every ELF file in the package has Debian's hardening (PIE, stack protector, fortify, RELRO,
# BIND_NOW); every compiler and linker line of the build log has the flags (blhc). Not control
# flow protection: Debian 12's dpkg-buildflags has none (dpkg 1.22's `branch` feature came
# later), and hardening-check looks for x86 CET only.
check_hardening() {
    local tmp f elves=0
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' RETURN
    dpkg-deb -x "$deb" "$tmp"
    while IFS= read -r -d '' f; do
        file -b "$f" | grep -q '^ELF' || continue
        hardening-check --nocfprotection "$f" 2> >(grep -v "can't disassemble" >&2)
        elves=$((elves + 1))
    done < <(find "$tmp" -type f -print0)
    [ "$elves" -gt 0 ] || { echo "check_deb: no ELF file in $deb"; return 1; }
    blhc --debian --all --line-numbers "$dir/rangefinder_${version}_$arch.build"
    echo "check_deb: hardening: $elves ELF files hardened, blhc clean"
}

# Runs the shell command $1 in a throwaway overlay of the arm64 build chroot (which has the
# package's run-time libraries: they are its build dependencies), the package at /check/.
in_chroot() {
    pkg_ensure_binfmt
    local scratch
    pkg_chroot "$arch" "$src"
    mkdir -p /var/tmp/rangefinder-deb
    scratch=$(mktemp -d /var/tmp/rangefinder-deb/check-"$arch".XXXXXX)
    # shellcheck disable=SC2064
    trap "rm -rf '$scratch'" RETURN
    mkdir -p "$scratch"/{upper/check,upper/ccache,work,merged}
    cp "$deb" "$here/lifecycle.sh" "$scratch/upper/check/"
    pkg_in_overlay "$PKG_CHROOT" "$scratch" "$scratch/upper/ccache" "$1"
}

# Both programs say the package's version (what `dpkg -l` shows is what --version shows).
check_version() {
    # shellcheck disable=SC2016 # $1 is the inner shell's argument
    local run=(bash -c 'for p in rangefinder rangefinderd; do "$1/usr/bin/$p" --version; done' _)
    local printed
    if [ "$arch" = amd64 ]; then
        local tmp
        tmp=$(mktemp -d)
        dpkg-deb -x "$deb" "$tmp"
        printed=$("${run[@]}" "$tmp")
        rm -rf "$tmp"
    else
        printed=$(in_chroot "dpkg-deb -x /check/$(basename "$deb") /x &&
            for p in rangefinder rangefinderd; do /x/usr/bin/\$p --version; done")
    fi
    local expected
    expected=$(printf 'rangefinder %s\nrangefinderd %s' "$version" "$version")
    echo "$printed"
    [ "$printed" = "$expected" ] || { echo "check_deb: --version is not the package's $version"; return 1; }
    echo "check_deb: version: both programs say $version"
}

check_lifecycle() {
    [ "$arch" != amd64 ] || { echo "check_deb: lifecycle runs in the arm64 build chroot only" >&2; exit 2; }
    in_chroot "/check/lifecycle.sh /check/$(basename "$deb") $version"
}

case $check in
lintian) check_lintian ;;
hardening) check_hardening ;;
version) check_version ;;
lifecycle) check_lifecycle ;;
*) usage >&2; exit 2 ;;
esac
