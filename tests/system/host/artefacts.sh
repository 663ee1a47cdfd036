# SPDX-License-Identifier: Apache-2.0
# The kernel rig's host-side artefacts: which kernel, the out-of-tree gpio-sim module and the
# initramfs, each built once per kernel version and input hash and then reused. Sourced by rig.sh.
# shellcheck shell=bash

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

# Builds gpio-sim.ko for kernel $1 into cache dir $2 and prints its path. Debian does not
# build CONFIG_GPIO_SIM, and CONFIG_IRQ_SIM is off too, so the module links gpio-sim.c with
# kernel/irq/irq_sim.c from linux-source; irq_to_desc() is not exported to modules, hence the
# one-line change to generic_handle_irq(), and irq_sim's exports are dropped because the
# module is their only user. A kernel that ships gpio-sim itself needs none of this.
rig_build_gpio_sim() {
    local kver=$1 cache=$2
    if modinfo -k "$kver" -n gpio-sim >/dev/null 2>&1; then
        echo "builtin"
        return
    fi
    local tarball
    tarball=/usr/src/linux-source-$(echo "$kver" | cut -d. -f1,2).tar.xz
    [ -f "$tarball" ] || { echo "rig: no $tarball (package linux-source-6.1)" >&2; return 1; }
    local key
    key=$(cat "/lib/modules/$kver/build/Module.symvers" <(declare -f rig_build_gpio_sim) \
        <(stat -c '%n %s %Y' "$tarball") | sha256sum | cut -c1-16)
    local dir=$cache/gpio-sim-$key
    if [ -f "$dir/gpio-sim.ko" ]; then
        echo "$dir/gpio-sim.ko"
        return
    fi
    rm -rf "$dir" "$dir.tmp"
    mkdir -p "$dir.tmp"
    local top
    top=$(basename "$tarball" .tar.xz)
    tar -xJf "$tarball" -C "$dir.tmp" "$top/drivers/gpio/gpio-sim.c" "$top/drivers/gpio/gpiolib.h" \
        "$top/kernel/irq/irq_sim.c" >&2
    (
        cd "$dir.tmp"
        mv "$top/drivers/gpio/gpio-sim.c" gpio_sim_main.c
        mv "$top/drivers/gpio/gpiolib.h" gpiolib.h
        sed -e 's/handle_simple_irq(irq_to_desc(irqnum))/generic_handle_irq(irqnum)/' \
            -e '/^EXPORT_SYMBOL_GPL(/d' "$top/kernel/irq/irq_sim.c" >irq_sim.c
        grep -q 'generic_handle_irq(irqnum)' irq_sim.c ||
            { echo "rig: irq_sim.c no longer has the line to patch" >&2; exit 1; }
        rm -rf "$top"
        printf 'obj-m := gpio-sim.o\ngpio-sim-y := gpio_sim_main.o irq_sim.o\n' >Kbuild
        make -s -C "/lib/modules/$kver/build" M="$PWD" modules >build.log 2>&1 ||
            { cat build.log >&2; exit 1; }
    ) || return 1
    mv "$dir.tmp" "$dir"
    echo "$dir/gpio-sim.ko"
}

# Builds the initramfs for kernel $1 into cache dir $2 and prints its path: static busybox,
# the rig's /init and the virtio/9p modules it needs to mount the host root (with their
# dependencies from modules.dep via modprobe --show-depends). Everything else is loaded later
# by the host's own modprobe inside the chroot.
rig_build_initramfs() {
    local kver=$1 cache=$2 here
    here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
    local busybox
    busybox=$(command -v busybox) || { echo "rig: no busybox (package busybox-static)" >&2; return 1; }
    if readelf -l "$busybox" 2>/dev/null | grep -q 'program interpreter'; then
        echo "rig: $busybox is not static (install busybox-static)" >&2
        return 1
    fi
    local modules="virtio_pci 9pnet_virtio 9p"
    local key
    key=$(cat "$here/initramfs/init" <(declare -f rig_build_initramfs) "$busybox" \
        "/lib/modules/$kver/modules.dep" <(echo "$modules") | sha256sum | cut -c1-16)
    local out=$cache/initramfs-$key.cpio
    if [ -f "$out" ]; then
        echo "$out"
        return
    fi
    local root
    root=$(mktemp -d "$cache/initramfs.XXXXXX")
    mkdir -p "$root"/{bin,dev,proc,sys,host,out,etc}
    cp "$busybox" "$root/bin/busybox"
    cp "$here/initramfs/init" "$root/init"
    chmod 755 "$root/init"
    local m line path
    : >"$root/etc/rig-modules"
    for m in $modules; do
        modprobe -S "$kver" --show-depends "$m" | while read -r line path _; do
            [ "$line" = insmod ] || continue
            local ko=${path%.xz}
            ko=${ko%.zst}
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
