# SPDX-License-Identifier: Apache-2.0
# The package builds' shared parts: the version from git describe, the source export, the
# cached build chroot (mmdebstrap) and running a command in a throwaway overlay of it.
# shellcheck shell=bash

pkg_cache_root() { echo "${RANGEFINDER_CI_CACHE:-/var/cache/rangefinder-ci}"; }

pkg_log() { echo "build_deb: $*" >&2; }

# The Debian version of the checkout $1, printed. git describe's "v0.1.0" is 0.1.0;
# "v0.1.0-3-gabc1234" (three commits later) is 0.1.0+git3.gabc1234, which dpkg orders after
# 0.1.0 and before 0.1.1, and by commit count between snapshots; uncommitted changes add
# ".dirty". Without git or a tag, debian/changelog's version.
pkg_version() {
    local src=$1 described
    if described=$(git -C "$src" describe --tags --match 'v[0-9]*' --dirty=+dirty 2>/dev/null); then
        described=${described#v}
        local dirty=
        if [[ $described == *+dirty ]]; then
            described=${described%+dirty}
            dirty=dirty
        fi
        if [[ $described =~ ^(.+)-([0-9]+)-g([0-9a-f]+)$ ]]; then
            echo "${BASH_REMATCH[1]}+git${BASH_REMATCH[2]}.g${BASH_REMATCH[3]}${dirty:+.$dirty}"
        else
            echo "$described${dirty:++$dirty}"
        fi
    else
        dpkg-parsechangelog -l "$src/debian/changelog" -S Version
    fi
}

# Unpacks the checkout $1 as it is now (tracked files, with uncommitted changes; untracked
# files are not included) into $2, and gives its debian/changelog a top entry for version $3
# unless the changelog already has it.
pkg_export_source() {
    local src=$1 dest=$2 version=$3 tree
    mkdir -p "$dest"
    if git -C "$src" rev-parse --git-dir >/dev/null 2>&1; then
        tree=$(git -C "$src" stash create 2>/dev/null || true)
        git -C "$src" archive --format=tar "${tree:-HEAD}" | tar -x -C "$dest"
    else
        tar -C "$src" --exclude='./build*' --exclude=./out -c . | tar -x -C "$dest"
    fi
    local top
    top=$(dpkg-parsechangelog -l "$dest/debian/changelog" -S Version)
    [ "$top" = "$version" ] && return 0
    local entry
    entry=$(mktemp)
    {
        echo "rangefinder ($version) unstable; urgency=medium"
        echo
        echo "  * Snapshot of $(git -C "$src" describe --tags --always --dirty 2>/dev/null || echo "the source") (git describe)."
        echo
        echo " -- $(dpkg-parsechangelog -l "$dest/debian/changelog" -S Maintainer)  $(date -R)"
        echo
        cat "$dest/debian/changelog"
    } >"$entry"
    mv "$entry" "$dest/debian/changelog"
}

# qemu-user for arm64 binaries, through binfmt_misc (mounted first where it is missing), so
# the tests' own child processes (the daemon, the CLI) run too.
pkg_ensure_binfmt() {
    [ -e /proc/sys/fs/binfmt_misc/register ] ||
        mount -t binfmt_misc binfmt_misc /proc/sys/fs/binfmt_misc
    if ! grep -qs '^enabled' /proc/sys/fs/binfmt_misc/qemu-aarch64; then
        update-binfmts --enable qemu-aarch64
    fi
    grep -qs '^flags: .*F' /proc/sys/fs/binfmt_misc/qemu-aarch64 || {
        pkg_log "qemu-aarch64 is registered without the F flag: it cannot run in a chroot"
        return 1
    }
}

# The apt sources the chroot uses: the host's Debian entries where there are any (a local
# mirror keeps working), else mmdebstrap's default (deb.debian.org with updates and security).
pkg_sources() {
    if [ -f /etc/apt/sources.list.d/debian.sources ]; then
        echo /etc/apt/sources.list.d/debian.sources
    fi
}

# The build dependency fields of debian/control in checkout $1 (what the chroot is made from).
pkg_build_depends() {
    awk '/^$/ { exit } /^[^ ]/ { keep = /^(Source|Build-)/ } keep' "$1/debian/control"
}

# The build chroot for host architecture $1, made from checkout $2's build dependencies:
# Debian 12 amd64 (the build machine) with $1 added as a foreign architecture and the
# package's build dependencies for $1 installed (apt-get build-dep -a, Debian's way of
# cross-building). Cached as $(pkg_cache_root)/chroot-<arch>-<hash>/, the hash over those
# fields, this function and the apt sources; made when missing, older ones deleted once no
# build uses them. Sets PKG_CHROOT and holds a shared lock on it until the script exits.
pkg_chroot() {
    local arch=$1 src=$2 sources key dir
    sources=$(pkg_sources)
    key=$(cat <(pkg_build_depends "$src") <(declare -f pkg_chroot) ${sources:+"$sources"} |
        sha256sum | cut -c1-16)
    dir=$(pkg_cache_root)/chroot-$arch-$key
    mkdir -p "$(pkg_cache_root)"
    exec {PKG_CHROOT_LOCK}>"$dir.lock"
    flock -x "$PKG_CHROOT_LOCK"
    if [ ! -f "$dir/.complete" ]; then
        pkg_log "making the $arch build chroot $dir (mmdebstrap)"
        rm -rf "$dir.tmp"
        local started=$SECONDS deps
        deps=$(mktemp -d)
        mkdir "$deps/debian"
        pkg_build_depends "$src" >"$deps/debian/control"
        # eatmydata (its hooks after ours, so the build-dep install runs under it too) and no
        # documentation, manuals or translations: dpkg's fsyncs and unpacking were most of the
        # chroot's minutes, and a build chroot needs neither.
        mmdebstrap --variant=buildd --architectures="amd64,$arch" \
            --include="ccache,crossbuild-essential-$arch" \
            --dpkgopt='path-exclude=/usr/share/doc/*' \
            --dpkgopt='path-include=/usr/share/doc/*/copyright' \
            --dpkgopt='path-exclude=/usr/share/man/*' --dpkgopt='path-exclude=/usr/share/locale/*' \
            --customize-hook="mkdir -p \"\$1/tmp/deps\"" \
            --customize-hook="copy-in $deps/debian /tmp/deps" \
            --customize-hook="chroot \"\$1\" apt-get build-dep -y --no-install-recommends -a $arch -Pcross /tmp/deps" \
            --customize-hook="rm -rf \"\$1/tmp/deps\"" \
            --hook-dir=/usr/share/mmdebstrap/hooks/eatmydata \
            bookworm "$dir.tmp" ${sources:+"$sources"} >&2
        rm -rf "$deps"
        touch "$dir.tmp/.complete"
        rm -rf "$dir"
        mv "$dir.tmp" "$dir"
        pkg_log "chroot made in $((SECONDS - started)) s: $(du -sh "$dir" | cut -f1)"
        pkg_prune_chroots "$arch" "$dir"
    fi
    flock -s "$PKG_CHROOT_LOCK"
    PKG_CHROOT=$dir
}

# Deletes the $1 chroots other than $2 that no build holds (their lock free).
pkg_prune_chroots() {
    local arch=$1 keep=$2 lockfile old
    for lockfile in "$(pkg_cache_root)"/chroot-"$arch"-*.lock; do
        old=${lockfile%.lock}
        [ "$old" = "$keep" ] && continue
        if flock -n -x "$lockfile" rm -rf "$old" "$old.tmp" "$lockfile"; then
            pkg_log "deleted the old chroot $old"
        fi
    done
}

# The build's environment as shell `export` lines: dpkg-buildpackage's options, ctest's labels
# for debian/rules, and ccache (its cache outside the repository) through CMake's launcher.
pkg_build_env() {
    local options=$1 labels=$2 ccache_dir=$3
    printf 'export DEB_BUILD_OPTIONS=%q RANGEFINDER_TEST_LABELS=%q CCACHE_DIR=%q\n' \
        "$options" "$labels" "$ccache_dir"
    echo "export CMAKE_CXX_COMPILER_LAUNCHER=ccache LC_ALL=C.UTF-8"
}

# Copies the package files dpkg-buildpackage left in $1 into $2.
pkg_collect() {
    local from=$1 to=$2 f
    for f in "$from"/rangefinder*.deb "$from"/rangefinder*.buildinfo "$from"/rangefinder*.changes \
        "$from"/rangefinder*.dsc "$from"/rangefinder*.tar.*; do
        [ -e "$f" ] && cp "$f" "$to/"
    done
}

# amd64 on this machine, in a fixed folder (/var/tmp/rangefinder-deb/amd64: ccache hits need
# the same paths each time), one build at a time.
pkg_build_native() {
    local src=$1 version=$2 options=$3 profiles=$4 labels=$5 out=$6
    local top=/var/tmp/rangefinder-deb/amd64
    mkdir -p "$top"
    exec {lock}>"$top.lock"
    flock "$lock"
    rm -rf "${top:?}"/*
    pkg_export_source "$src" "$top/rangefinder" "$version"
    if ! (cd "$top/rangefinder" && dpkg-checkbuilddeps ${profiles:+-P"$profiles"}); then
        pkg_log "installing the missing build dependencies (apt-get build-dep)"
        DEBIAN_FRONTEND=noninteractive apt-get build-dep -y --no-install-recommends \
            ${profiles:+-P"$profiles"} "$top/rangefinder"
    fi
    mkdir -p "$(pkg_cache_root)/ccache-amd64"
    (
        cd "$top/rangefinder"
        eval "$(pkg_build_env "$options" "$labels" "$(pkg_cache_root)/ccache-amd64")"
        dpkg-buildpackage --build=source,any -uc -us ${profiles:+-P"$profiles"}
    ) || return 1
    pkg_collect "$top" "$out"
    exec {lock}>&-
}

# arm64 (any foreign $1) cross-built in a throwaway overlay over the cached chroot, so builds
# may run side by side and the chroot stays as made. Inside it the source is always
# /build/rangefinder (ccache hits), the ccache lives in $(pkg_cache_root)/ccache-$1.
pkg_build_cross() {
    local arch=$1 src=$2 version=$3 options=$4 profiles=$5 labels=$6 out=$7
    pkg_ensure_binfmt
    pkg_chroot "$arch" "$src"
    local chroot=$PKG_CHROOT
    mkdir -p /var/tmp/rangefinder-deb
    local scratch
    scratch=$(mktemp -d /var/tmp/rangefinder-deb/"$arch".XXXXXX)
    # shellcheck disable=SC2064
    trap "rm -rf '$scratch'" RETURN
    mkdir -p "$scratch"/{upper,work,merged} "$scratch/upper/build" "$scratch/upper/ccache"
    pkg_export_source "$src" "$scratch/upper/build/rangefinder" "$version"
    local ccache_dir
    ccache_dir=$(pkg_cache_root)/ccache-$arch
    mkdir -p "$ccache_dir"
    pkg_build_env "$options" "$labels" /ccache >"$scratch/upper/build/env.sh"
    pkg_in_overlay "$chroot" "$scratch" "$ccache_dir" ". /build/env.sh && cd /build/rangefinder &&
        dpkg-buildpackage -a $arch -B -uc -us -Pcross${profiles:+,$profiles}" || return 1
    pkg_collect "$scratch/upper/build" "$out"
    pkg_copy_executables "$scratch/upper/build/rangefinder/obj-"* "$out/build-$arch"
}

# Runs the shell command $4 as root in an overlay of chroot $1 (upper and work folders in $2),
# with /dev, /proc, /sys and the ccache folder $3 at /ccache, in a private mount namespace:
# every mount goes when the command ends, however it ends.
pkg_in_overlay() {
    local chroot=$1 scratch=$2 ccache_dir=$3 command=$4
    # shellcheck disable=SC2016 # the script expands its own positional parameters
    unshare --mount --propagation private -- bash -euc '
        chroot=$1 scratch=$2 ccache_dir=$3 command=$4
        m=$scratch/merged
        mount -t overlay overlay \
            -o "lowerdir=$chroot,upperdir=$scratch/upper,workdir=$scratch/work" "$m"
        mount --rbind /dev "$m/dev"
        mount -t proc proc "$m/proc"
        mount -t sysfs sysfs "$m/sys"
        mount -t tmpfs tmpfs "$m/tmp"
        mount --bind "$ccache_dir" "$m/ccache"
        exec chroot "$m" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root \
            /bin/bash -euc "$command"
    ' pkg_in_overlay "$chroot" "$scratch" "$ccache_dir" "$command"
}

# Copies the executables of build tree $1 (not its object files) into $2, keeping their paths:
# the arm64 programs, tests and the rig's tools, for a guest to run.
pkg_copy_executables() {
    local tree=$1 dest=$2
    [ -d "$tree" ] || return 0
    mkdir -p "$dest"
    (cd "$tree" && find . -name CMakeFiles -prune -o -type f -perm -u+x ! -name '*.so*' \
        ! -name '*.sh' -print0 | xargs -0 -r cp -p --parents -t "$dest")
}
