# SPDX-License-Identifier: Apache-2.0
# The kernel rig's host-side artefacts: which kernel, the out-of-tree gpio-sim module and the
# initramfs, each built once per kernel version and input hash and then reused. Sourced by rig.sh.
# shellcheck shell=bash

# rig_cache_dir BUILD-DIR KVER: where the artefacts of kernel KVER are kept, printed (and made):
# under $RANGEFINDER_CI_CACHE/rig/ when the test command sets it (kept across clones, every
# artefact keyed by its inputs), else in the build tree.
rig_cache_dir() {
    local dir=$1/tests/system/rig-cache/$2
    [ -z "${RANGEFINDER_CI_CACHE:-}" ] || dir=$RANGEFINDER_CI_CACHE/rig/$2
    mkdir -p "$dir" && echo "$dir"
}

# The kernel the rig boots: $RIG_KERNEL if set, else the one linux-image-amd64 depends on, else
# the newest /boot/vmlinuz-* that has modules and headers. Never a hard-coded version.
rig_kernel_version() {
    if [ -n "${RIG_KERNEL:-}" ]; then
        echo "$RIG_KERNEL"
        return
    fi
    local ver
    ver=$(dpkg-query -W -f='${Depends}' linux-image-amd64 2>/dev/null |
        sed -n 's/.*linux-image-\([^ ,]*\).*/\1/p')
    if [ -n "$ver" ] && [ -e "/boot/vmlinuz-$ver" ] && [ -d "/lib/modules/$ver/build" ]; then
        echo "$ver"
        return
    fi
    local f
    local -a images
    mapfile -t images < <(printf '%s\n' /boot/vmlinuz-* | sort -rV)
    for f in "${images[@]}"; do
        ver=${f#/boot/vmlinuz-}
        if [ -e "/lib/modules/$ver/modules.dep" ] && [ -d "/lib/modules/$ver/build" ]; then
            echo "$ver"
            return
        fi
    done
    return 1
}

# The kernel for QEMU's -kernel, printed: an uncompressed vmlinux from /boot/vmlinuz-$1
# (cached in $2), which QEMU starts through its PVH entry point. Under TCG the bzImage's own
# XZ decompressor takes 10-12 s; this skips it. Falls back to the bzImage when the image
# cannot be unpacked or has no PVH entry (Xen ELF note 18, CONFIG_PVH).
rig_kernel_image() {
    local kver=$1 cache=$2 vmlinuz=/boot/vmlinuz-$1
    local out
    out=$cache/vmlinux-$(stat -c '%s-%Y' "$vmlinuz")
    if [ ! -f "$out" ]; then
        local magic tool off
        for magic in xz:$'\xfd7zXZ\x00' zstd:$'\x28\xb5\x2f\xfd' gzip:$'\x1f\x8b\x08'; do
            tool=${magic%%:*}
            while read -r off; do
                tail -c +$((off + 1)) "$vmlinuz" | "$tool" -dc >"$out.tmp" 2>/dev/null
                if readelf -n "$out.tmp" 2>/dev/null | grep -q 'Unknown note type: (0x00000012)'; then
                    mv "$out.tmp" "$out"
                    break 2
                fi
            done < <(LC_ALL=C grep -abo "${magic#*:}" "$vmlinuz" 2>/dev/null | cut -d: -f1)
        done
        rm -f "$out.tmp"
    fi
    if [ -f "$out" ]; then echo "$out"; else echo "$vmlinuz"; fi
}

# Builds gpio-sim.ko for kernel $1 into cache dir $2 and prints its path ("builtin" when the
# kernel ships it). Debian builds neither CONFIG_GPIO_SIM nor CONFIG_IRQ_SIM: see
# rig_build_module.
rig_build_gpio_sim() {
    local kver=$1 cache=$2
    if modinfo -k "$kver" -n gpio-sim >/dev/null 2>&1; then
        echo "builtin"
        return
    fi
    rig_build_module gpio-sim "$kver" "/lib/modules/$kver/build" "$cache"
}

# rig_build_module gpio-sim|i2c-stub KVER KBUILD-DIR CACHE-DIR [MAKE-ARG...]: builds that
# driver out of tree from /usr/src/linux-source-<major.minor>.tar.xz against the kernel
# headers in KBUILD-DIR (MAKE-ARGs such as ARCH=arm64 CROSS_COMPILE=aarch64-linux-gnu- for a
# cross build), caches it in CACHE-DIR under a hash of its inputs and prints the .ko's path.
# gpio-sim needs kernel/irq/irq_sim.c linked in (no CONFIG_IRQ_SIM either); irq_to_desc() is
# not exported to modules, hence the one-line change handle_simple_irq(irq_to_desc(n)) ->
# generic_handle_irq_safe(n), and irq_sim's exports are dropped because the module is their
# only user. i2c-stub is the file as it is (Debian's arm64 kernel does not build it).
rig_build_module() {
    local name=$1 kver=$2 kbuild=$3 cache=$4
    shift 4
    local tarball
    tarball=/usr/src/linux-source-$(echo "$kver" | cut -d. -f1,2).tar.xz
    [ -f "$tarball" ] || { echo "rig: no $tarball (package linux-source-6.1)" >&2; return 1; }
    local key
    key=$(cat "$kbuild/Module.symvers" <(declare -f rig_build_module rig_module_tree) \
        <(stat -c '%n %s %Y' "$tarball") <(echo "$name $*") | sha256sum | cut -c1-16)
    local dir=$cache/$name-$key
    if [ -f "$dir/$name.ko" ]; then
        echo "$dir/$name.ko"
        return
    fi
    rm -rf "$dir" "$dir.tmp"
    mkdir -p "$dir.tmp"
    (
        cd "$dir.tmp" && rig_module_tree "$name" "$tarball" &&
            make -s -C "$kbuild" M="$PWD" "$@" modules >build.log 2>&1 ||
            { cat build.log >&2 2>/dev/null; exit 1; }
    ) || return 1
    mv "$dir.tmp" "$dir"
    echo "$dir/$name.ko"
}
# rig_module_tree NAME TARBALL: the sources and Kbuild file of module NAME in the current
# folder (rig_build_module).
rig_module_tree() {
    local top
    top=$(basename "$2" .tar.xz)
    case $1 in
    gpio-sim)
        tar -xJf "$2" "$top/drivers/gpio/gpio-sim.c" "$top/drivers/gpio/gpiolib.h" \
            "$top/kernel/irq/irq_sim.c" >&2 || return 1
        mv "$top/drivers/gpio/gpio-sim.c" gpio_sim_main.c
        mv "$top/drivers/gpio/gpiolib.h" gpiolib.h
        sed -e 's/handle_simple_irq(irq_to_desc(irqnum))/generic_handle_irq_safe(irqnum)/' \
            -e '/^EXPORT_SYMBOL_GPL(/d' "$top/kernel/irq/irq_sim.c" >irq_sim.c
        grep -q 'generic_handle_irq_safe(irqnum)' irq_sim.c ||
            { echo "rig: irq_sim.c no longer has the line to patch" >&2; return 1; }
        printf 'obj-m := gpio-sim.o\ngpio-sim-y := gpio_sim_main.o irq_sim.o\n' >Kbuild
        ;;
    i2c-stub)
        tar -xJf "$2" "$top/drivers/i2c/i2c-stub.c" >&2 || return 1
        mv "$top/drivers/i2c/i2c-stub.c" i2c-stub.c
        echo 'obj-m := i2c-stub.o' >Kbuild
        ;;
    *) echo "rig: no recipe for module $1" >&2; return 1 ;;
    esac
    rm -rf "$top"
}

# Builds the initramfs for kernel $1 into cache dir $2 and prints its path: static busybox,
# the rig's /init and the virtio/9p modules it needs to mount the host root. Everything else
# is loaded later by the host's own modprobe inside the chroot.
rig_build_initramfs() {
    local kver=$1 cache=$2 here busybox
    here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
    busybox=$(command -v busybox) || { echo "rig: no busybox (package busybox-static)" >&2; return 1; }
    rig_initramfs_cpio "$cache" "$here/initramfs/init" "$busybox" / "$kver" \
        virtio_pci 9pnet_virtio 9p
}

# rig_initramfs_cpio CACHE-DIR INIT BUSYBOX MODULE-ROOT KVER MODULE...: an uncompressed cpio
# of a static BUSYBOX, INIT as /init and the MODULEs of kernel KVER under MODULE-ROOT (/ for
# the host's, or an unpacked kernel's tree of any architecture) with their dependencies from
# its modules.dep (modprobe --show-depends), decompressed for busybox's insmod and listed in
# /etc/rig-modules in load order; cached in CACHE-DIR under a hash of them. Prints its path.
rig_initramfs_cpio() {
    local cache=$1 init=$2 busybox=$3 base=$4 kver=$5
    shift 5
    if readelf -l "$busybox" 2>/dev/null | grep -q 'program interpreter'; then
        echo "rig: $busybox is not static (install busybox-static)" >&2
        return 1
    fi
    local key
    key=$(cat "$init" <(declare -f rig_initramfs_cpio) "$busybox" \
        "$base/lib/modules/$kver/modules.dep" <(echo "$*") | sha256sum | cut -c1-16)
    local out=$cache/initramfs-$key.cpio
    if [ -f "$out" ]; then
        echo "$out"
        return
    fi
    local root
    root=$(mktemp -d "$cache/initramfs.XXXXXX")
    mkdir -p "$root"/{bin,dev,proc,sys,host,out,etc}
    cp "$busybox" "$root/bin/busybox"
    cp "$init" "$root/init"
    chmod 755 "$root/init"
    local m line path
    : >"$root/etc/rig-modules"
    for m in "$@"; do
        modprobe -d "$base" -S "$kver" --show-depends "$m" | while read -r line path _; do
            [ "$line" = insmod ] || continue
            local ko=${path%.xz}
            ko=${ko%.zst}
            ko=${ko#"${base%/}"}
            grep -qxF "$ko" "$root/etc/rig-modules" && continue
            mkdir -p "$root$(dirname "$ko")"
            # busybox insmod takes plain .ko files only.
            case $path in
            *.xz) xz -dc "$path" >"$root$ko" ;;
            *.zst) zstd -qdc "$path" >"$root$ko" ;;
            *) cp "$path" "$root$ko" ;;
            esac
            echo "$ko" >>"$root/etc/rig-modules"
        done
    done
    [ -s "$root/etc/rig-modules" ] || { echo "rig: no modules for $kver" >&2; return 1; }
    (cd "$root" && find . -print0 | sort -z | cpio --null -o -H newc --quiet) >"$out.tmp"
    rm -rf "$root"
    mv "$out.tmp" "$out"
    echo "$out"
}

# rig_qemu_args KERNEL INITRAMFS OUT SMP: sets the array rig_qemu to the QEMU command that
# boots the rig's guest: TCG, 1 GiB, serial console on stdio, no network, the host's / shared
# read-only over 9p (mount_tag=host) and OUT writable (mount_tag=out), where /init finds
# rig.env. rig.sh and power_cut.sh add what they need after it.
rig_qemu_args() {
    # clocksource=hpet: under TCG the guest's TSC is the host's raw TSC, which on a virtual
    # host (kvm-clock, tsc=unstable) can leap: one run saw CLOCK_MONOTONIC jump 6400 s in
    # the guest. QEMU's HPET counts its own virtual clock.
    # shellcheck disable=SC2034,SC2054 # for the callers; QEMU's options are comma lists
    rig_qemu=(qemu-system-x86_64 -accel tcg -m 1024 -smp "$4" -nographic -no-reboot -nic none
        -kernel "$1" -initrd "$2"
        -append "console=ttyS0 quiet loglevel=3 panic=-1 mitigations=off clocksource=hpet"
        -virtfs local,path=/,mount_tag=host,security_model=none,readonly=on,multidevs=remap
        -virtfs local,path="$3",mount_tag=out,security_model=none,multidevs=remap)
}

# rig_env_common SOURCE-DIR BUILD-DIR OUT: the first lines of OUT/rig.env, which /init and
# the guest programs read: where the source, the build, the rig's tools and OUT are.
rig_env_common() {
    echo "export RIG_SOURCE_DIR='$1'"
    echo "export RIG_BUILD_DIR='$2'"
    echo "export RIG_TOOLS_DIR='$2/tests/system'"
    echo "export RIG_OUT='$3'"
}
