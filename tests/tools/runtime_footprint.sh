#!/bin/bash
# SPDX-License-Identifier: Apache-2.0
# What programs load at run time: shared libraries, the Debian packages they come from, and
# those packages' dependency closure. With --check, fails if any of them loads OpenCV's
# imgcodecs (or videoio/highgui), which the product must not link (issue 12, deliverable 6).
#
#   tests/tools/runtime_footprint.sh build/app/cli/rangefinder build/app/daemon/rangefinderd
#   tests/tools/runtime_footprint.sh --check BINARY...
set -euo pipefail

check=0
if [[ ${1:-} == --check ]]; then
    check=1
    shift
fi
(($# > 0)) || { echo "usage: $0 [--check] BINARY..." >&2; exit 2; }

# The package owning a library path; with merged /usr, dpkg may know it by either name.
owner() {
    local path=$1 real
    real=$(readlink -f "$path")
    for p in "$path" "$real" "${real#/usr}" "/usr$path"; do
        dpkg -S "$p" 2>/dev/null | head -n1 | cut -d: -f1 && return 0
    done
    echo "no package owns $path" >&2
    return 1
}

status=0
packages=()
for bin in "$@"; do
    loaded=$(ldd "$bin")
    count=$(wc -l <<<"$loaded")
    if ((check)); then
        if bad=$(grep -E 'libopencv_(imgcodecs|videoio|highgui)' <<<"$loaded"); then
            echo "FAIL: $bin loads $(awk '{print $1}' <<<"$bad" | paste -sd' ')" >&2
            status=1
        else
            echo "ok: $bin loads $count shared libraries, none of imgcodecs/videoio/highgui"
        fi
        continue
    fi
    echo "$bin: $count lines of ldd (shared libraries loaded)"
    for soname in $(readelf -d "$bin" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
        path=$(awk -v s="$soname" '$1 == s && $2 == "=>" {print $3}' <<<"$loaded")
        packages+=("$(owner "$path")")
    done
done
((check)) && exit $status

mapfile -t packages < <(printf '%s\n' "${packages[@]}" | sort -u)
echo "packages of the NEEDED libraries (${#packages[@]}): ${packages[*]}"
closure=$(apt-cache depends --recurse --no-recommends --no-suggests --no-conflicts --no-breaks \
    --no-replaces --no-enhances "${packages[@]}" | grep -E '^[a-z0-9]' | sort -u)
echo "their dependency closure (apt-cache depends --recurse, every alternative counted): $(wc -l <<<"$closure") packages"
