#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Fills the test command's caches that need no build of ours: the arm64 build chroot
# (package_arm64), the arm64 guest's kernel, modules and initrd (system_arm64_artefacts) and the
# kernel rig's kernel image, gpio-sim and initramfs (system_rig_artefacts). Mostly downloads,
# unpacking and disk, so run_all.sh starts it in the background while it compiles. Each step is
# the function its test calls, under the same lock: whichever comes first makes the artefact,
# the other waits for it and reuses it. Exit 0 when every cache is there.
#
#   tests/tools/warm_caches.sh [--build-dir DIR]   (root; caches under $RANGEFINDER_CI_CACHE)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
build_dir=$src/build
[ "${1:-}" != --build-dir ] || build_dir=${2:?--build-dir needs a folder}
now() { echo "$SECONDS"; }

# shellcheck source=tests/system/arm64/artefacts.sh
. "$src/tests/system/arm64/artefacts.sh" # with packaging/lib.sh and host/artefacts.sh

t=$(now)
(pkg_chroot arm64 "$src" && echo "warm_caches: arm64 build chroot $PKG_CHROOT ($(($(now) - t)) s)")

t=$(now)
mkdir -p "$A64_CACHE"
(
    exec 9>"$A64_CACHE/arm64.lock"
    flock 9
    kver=$(a64_kernel_version)
    kdir=$(a64_build_kernel "$kver")
    mapfile -t modules < <(a64_build_modules "$kver" "$kdir")
    [ ${#modules[@]} -eq 2 ] || { echo "warm_caches: arm64 modules failed" >&2; exit 1; }
    a64_build_initrd "$kver" "$kdir" >/dev/null
    echo "warm_caches: arm64 guest kernel $kver, modules and initrd ($(($(now) - t)) s)"
)

t=$(now)
kver=$(rig_kernel_version)
cache=$(rig_cache_dir "$build_dir" "$kver")
rig_kernel_image "$kver" "$cache" >/dev/null
rig_build_gpio_sim "$kver" "$cache" >/dev/null
rig_build_initramfs "$kver" "$cache" >/dev/null
echo "warm_caches: kernel rig $kver in $cache ($(($(now) - t)) s)"
