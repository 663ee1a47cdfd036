# SPDX-License-Identifier: Apache-2.0
# The arm64 guest's host-side artefacts: the Debian arm64 kernel and headers, gpio-sim and
# i2c-stub cross-built, the busybox initrd and the systemd image, each cached under
# /var/cache/rangefinder-ci/<name>-<hash of its inputs>/. Sourced by arm64/boot.sh.
# shellcheck shell=bash
# shellcheck source=../host/artefacts.sh
. "$(dirname "${BASH_SOURCE[0]}")/../host/artefacts.sh"
# shellcheck source=../../packaging/lib.sh
. "$(dirname "${BASH_SOURCE[0]}")/../../packaging/lib.sh" # the cache root, sources, binfmt

A64_CACHE=$(pkg_cache_root)
A64_HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
A64_SOURCES=${A64_SOURCES:-$(pkg_sources)} # the host's Debian entries

# a64_key TEXT-OR-FILE...: 16 hex digits of the sha256 of the function texts, files and words
# given (a function name stands for its text).
a64_key() {
    local x
    for x in "$@"; do
        if declare -F "$x" >/dev/null; then declare -f "$x"; elif [ -f "$x" ]; then cat "$x"; else echo "$x"; fi
    done | sha256sum | cut -c1-16
}

# a64_apt ARG...: apt-get (or apt-cache with a64_apt cache ...) for arm64 with lists of its
# own under the cache, so the host's apt keeps no arm64 architecture. Updates the lists once.
a64_apt() {
    local tool=apt-get
    [ "$1" = cache ] && { tool=apt-cache; shift; }
    local d=$A64_CACHE/apt-arm64
    local -a opts=(-o "Dir::State=$d/state" -o "Dir::State::status=$d/state/status"
        -o "Dir::Cache=$d/cache" -o "Dir::Etc::SourceList=$A64_SOURCES"
        -o Dir::Etc::SourceParts=/nonexistent -o APT::Architecture=arm64
        -o APT::Architectures::=arm64 -o APT::Architectures::=amd64 -o Acquire::Languages=none
        -o APT::Sandbox::User=root)
    if [ ! -e "$d/updated" ]; then
        mkdir -p "$d/state/lists/partial" "$d/cache/archives/partial"
        : >"$d/state/status"
        apt-get "${opts[@]}" -qq update >&2 || return 1
        : >"$d/updated"
    fi
    "$tool" "${opts[@]}" "$@"
}

# a64_kernel_version: the arm64 kernel of the host's amd64 one (rig_kernel_version), e.g.
# 6.1.0-58-arm64: the same Debian upload, so its linux-kbuild-6.1 and linux-source-6.1 match.
a64_kernel_version() {
    local kver
    kver=$(rig_kernel_version) || return 1
    echo "${kver%-amd64}-arm64"
}

# a64_build_kernel KVER: unpacks linux-image-KVER (its modules depmod'ed), its headers (with linux-kbuild-6.1 for
# amd64, the cross build's tools) and busybox-static:arm64 into A64_CACHE/arm64-kernel-H/root
# and prints that folder. The headers' Makefile includes its common part by absolute path:
# pointed at the unpacked one. Version: the host's linux-source-6.1 (the modules' sources).
a64_build_kernel() {
    local kver=$1 ver
    ver=$(dpkg-query -W -f='${Version}' linux-source-6.1) || return 1
    local dir
    dir=$A64_CACHE/arm64-kernel-$(a64_key a64_build_kernel "$kver=$ver")
    if [ -f "$dir/done" ]; then
        echo "$dir"
        return
    fi
    rm -rf "$dir" "$dir.tmp"
    mkdir -p "$dir.tmp/debs" "$dir.tmp/root"
    local common=${kver%-arm64}-common
    (cd "$dir.tmp/debs" && a64_apt download "linux-image-$kver=$ver" "linux-headers-$kver=$ver" \
        "linux-headers-$common=$ver" "linux-kbuild-6.1:amd64=$ver" busybox-static:arm64 >&2) ||
        { echo "arm64: cannot download kernel $kver ($ver)" >&2; return 1; }
    local deb
    for deb in "$dir.tmp"/debs/*.deb; do dpkg-deb -x "$deb" "$dir.tmp/root" || return 1; done
    depmod -b "$dir.tmp/root" "$kver" || return 1
    sed -i "s|^include /usr/src/|include $dir/root/usr/src/|" \
        "$dir.tmp/root/usr/src/linux-headers-$kver/Makefile"
    rm -rf "$dir.tmp/debs"
    echo "$kver=$ver" >"$dir.tmp/version"
    mv "$dir.tmp" "$dir"
    # The include names the final folder: right only after the move.
    grep -q "include $dir/root/usr/src/linux-headers-$common/Makefile" "$dir/root/usr/src/linux-headers-$kver/Makefile" ||
        { echo "arm64: the headers' Makefile has no include to fix" >&2; rm -rf "$dir"; return 1; }
    : >"$dir/done"
    echo "$dir"
}

# a64_build_modules KVER KERNEL-DIR: gpio-sim.ko and i2c-stub.ko cross-built for it
# (rig_build_module, the amd64 rig's recipe), one path a line.
a64_build_modules() {
    local m
    command -v aarch64-linux-gnu-gcc-12 >/dev/null ||
        { echo "arm64: no aarch64-linux-gnu-gcc-12 (package gcc-aarch64-linux-gnu)" >&2; return 1; }
    for m in gpio-sim i2c-stub; do
        rig_build_module "$m" "$1" "$2/root/usr/src/linux-headers-$1" "$A64_CACHE" \
            ARCH=arm64 CROSS_COMPILE=aarch64-linux-gnu- || return 1
    done
}

# a64_build_initrd KVER KERNEL-DIR: the busybox initrd (arm64/initrd-init) with the modules
# that mount the root disk, in KERNEL-DIR.
a64_build_initrd() {
    rig_initramfs_cpio "$2" "$A64_HERE/initrd-init" "$2/root/bin/busybox" "$2/root" "$1" \
        virtio_pci virtio_blk ext4
}

# a64_deb_packages DEB: the packages DEB's Pre-Depends and Depends name (the first of each
# alternative, without versions), one a line, sorted: what the image must hold for `apt-get
# install ./DEB` to need no network. Not its Recommends: the image keeps no package lists, so
# apt, knowing none of them, leaves them out (as it says in apt.log).
a64_deb_packages() {
    local field
    for field in Pre-Depends Depends; do dpkg-deb -f "$1" "$field"; done | tr ',' '\n' |
        sed -e 's/|.*//' -e 's/(.*)//' -e 's/:any//' -e 's/[[:space:]]//g' -e '/^$/d' | sort -u
}

# a64_image_packages DEB: the image's packages: image-packages.txt and DEB's (a64_deb_packages).
a64_image_packages() {
    { sed -e 's/#.*//' -e '/^\s*$/d' "$A64_HERE/image-packages.txt"; a64_deb_packages "$1"; } |
        tr -d ' ' | sort -u
}

# a64_image_closure PACKAGE...: every package apt would install for them on an empty arm64
# system, one a line, sorted: what the image's key hashes, so two package lists that come to
# the same packages share one image. Kept per list and apt lists (resolving takes apt 10-40 s).
a64_image_closure() {
    local f
    f=$A64_CACHE/apt-arm64/closure-$(a64_key "$*" "$(stat -c %Y "$A64_CACHE/apt-arm64/updated" 2>/dev/null)")
    if [ ! -s "$f" ]; then
        a64_apt -s install "$@" 2>/dev/null | awk '/^Inst /{ print $2 }' | sort >"$f.tmp" &&
            mv "$f.tmp" "$f"
    fi
    cat "$f"
}

# a64_image_customize ROOT KVER KERNEL-DIR: mmdebstrap's customize hook (run on the host): the
# kernel's modules (depmod'ed by a64_build_kernel); fstab with the two 9p shares (rigsrc read-only, rigout
# writable, at /rig/src and /rig/out) and their modules loaded early; the guest program's unit
# (rangefinder-ci.service, after multi-user.target, running /rig/src/tests/system/arm64/
# guest/main.sh); no getty on the serial console (it would eat the console's output); a fixed
# machine id (no first-boot setup).
a64_image_customize() {
    local root=$1 kver=$2 kdir=$3
    mkdir -p "$root/lib/modules" "$root/rig/src" "$root/rig/out"
    cp -a "$kdir/root/lib/modules/$kver" "$root/lib/modules/" || return 1
    local o=trans=virtio,version=9p2000.L,msize=512000
    cat >"$root/etc/fstab" <<EOF
/dev/vda / ext4 rw,errors=remount-ro 0 0
rigsrc /rig/src 9p $o,ro,nofail 0 0
rigout /rig/out 9p $o,nofail 0 0
EOF
    printf '9pnet_virtio\n9p\n' >"$root/etc/modules-load.d/rangefinder-ci.conf"
    cat >"$root/etc/systemd/system/rangefinder-ci.service" <<'EOF'
[Unit]
Description=rangefinder CI: the arm64 system test's scenarios (then power off)
After=multi-user.target
RequiresMountsFor=/rig/src /rig/out
ConditionPathExists=/rig/out/rig.env

[Service]
Type=simple
ExecStart=/bin/bash /rig/src/tests/system/arm64/guest/main.sh
StandardOutput=journal+console
StandardError=journal+console
TimeoutStopSec=60

[Install]
WantedBy=multi-user.target
EOF
    ln -sf /etc/systemd/system/rangefinder-ci.service \
        "$root/etc/systemd/system/multi-user.target.wants/rangefinder-ci.service"
    ln -sf /dev/null "$root/etc/systemd/system/serial-getty@ttyAMA0.service"
    echo 0123456789abcdef0123456789abcdef >"$root/etc/machine-id"
    echo rangefinder-ci >"$root/etc/hostname"
}

# a64_build_image KVER KERNEL-DIR DEB: the guest's root filesystem, a 2 GiB raw ext4 image
# (A64_CACHE/arm64-image-H/rootfs.img, H: the packages (a64_image_closure), this recipe and
# the kernel):
# mmdebstrap's arm64 minbase with a64_image_packages (maintainer scripts under qemu-user,
# eatmydata while it builds; no docs, man pages or locales), customized by a64_image_customize,
# then `mke2fs -d`. Prints the image's path.
a64_build_image() {
    local kver=$1 kdir=$2 deb=$3 pkgs
    pkgs=$(a64_image_packages "$deb" | paste -sd, -) || return 1
    # The kernel by its version (in the modules' folder name), not its cache folder: a new
    # recipe for the kernel's folder does not make a new image.
    local closure dir
    # shellcheck disable=SC2046 # one word a package
    closure=$(a64_image_closure $(a64_image_packages "$deb"))
    if [ -z "$closure" ]; then
        echo "arm64: apt cannot resolve the image's packages: $pkgs" >&2
        return 1
    fi
    dir=$A64_CACHE/arm64-image-$(a64_key a64_build_image a64_image_customize "$closure" \
        "$(cat "$kdir/version")")
    if [ -f "$dir/rootfs.img" ]; then
        echo "$dir/rootfs.img"
        return
    fi
    if ! command -v mmdebstrap >/dev/null || ! pkg_ensure_binfmt || ! arch-test arm64 >/dev/null; then
        echo "arm64: needs mmdebstrap, arch-test and qemu-user-static with binfmt" >&2
        return 1
    fi
    rm -rf "$dir" "$dir.tmp"
    mkdir -p "$dir.tmp"
    echo "arm64: building the image ($pkgs)" >&2
    # mmdebstrap runs a hook with sh: a bash script of the function does the work.
    { declare -f a64_image_customize; echo 'a64_image_customize "$@"'; } >"$dir.tmp/customize.sh"
    mmdebstrap --arch=arm64 --variant=minbase --include="$pkgs" \
        --hook-dir=/usr/share/mmdebstrap/hooks/eatmydata \
        --dpkgopt='path-exclude=/usr/share/doc/*' --dpkgopt='path-include=/usr/share/doc/*/copyright' \
        --dpkgopt='path-exclude=/usr/share/man/*' --dpkgopt='path-exclude=/usr/share/locale/*' \
        --customize-hook="bash $dir.tmp/customize.sh \"\$1\" $kver $kdir" \
        bookworm "$dir.tmp/root" - <"$A64_SOURCES" >"$dir.tmp/mmdebstrap.log" 2>&1 ||
        { tail -n 30 "$dir.tmp/mmdebstrap.log" >&2; return 1; }
    mke2fs -q -t ext4 -L rangefinder-ci -d "$dir.tmp/root" "$dir.tmp/rootfs.img" 2G ||
        return 1
    rm -rf "$dir.tmp/root"
    mv "$dir.tmp" "$dir"
    echo "$dir/rootfs.img"
}
