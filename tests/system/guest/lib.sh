# SPDX-License-Identifier: Apache-2.0
# The kernel rig's guest helpers (bash, sourced by run_scenarios.sh and by every scenario):
# the simulated devices, the button, the frame feeders, the trace of the LCD bus and the GPIO
# line, background programs, waiting and checks. Runs as root in the chroot of the host root.
#
# Under TCG every fork+exec costs 100-500 ms, so the helpers use bash builtins (read, printf,
# arithmetic on $EPOCHREALTIME) wherever they can, and bash's loadable builtins (package
# bash-builtins) stand in for rm, sleep, mkdir, mktemp, realpath, basename and dirname.
# shellcheck shell=bash
for _b in rm sleep mkdir mkfifo mktemp realpath basename dirname; do
    enable -f "/usr/lib/bash/$_b" "$_b" 2>/dev/null
done
unset _b

RIG_STATE=/run/rig # devices.env, pids/, feeders/, frames/ (tmpfs in the guest)
RIG_TRACE=/sys/kernel/tracing
RIG_FRAME_W=640 # DV timings index 0 of vivid: 640x480p59.94
RIG_FRAME_H=480
RIG_LCD_ADDR=${RIG_LCD_ADDR:-0x27}
RIG_LCD_BUS_KHZ=${RIG_LCD_BUS_KHZ:-100} # the PCF8574's bus clock (see rig_lcd_screen)
RIG_GPIO_NUM_LINES=32
RIG_GPIO_LINE=17 # BCM GPIO17, the Button's default offset
RIG_GPIO_LINE_NAME=trigger
[ -d "$RIG_STATE/pids" ] || mkdir -p "$RIG_STATE"/{pids,shared,feeders,frames}
# shellcheck disable=SC1091 # written by the setup helpers below
[ -f "$RIG_STATE/devices.env" ] && . "$RIG_STATE/devices.env"

rig_sleep() { sleep "$1"; } # the loadable builtin: no fork
rig_usec() { printf -v "$1" '%s' "${EPOCHREALTIME/./}"; } # rig_usec VAR: wall clock in us
rig_log() {
    local up _
    read -r up _ </proc/uptime
    echo "[$up] $*"
}
# rig_seconds_to_usec SECONDS VAR: "1.5" -> 1500000, without awk.
rig_seconds_to_usec() {
    local s=$1 int frac=000000
    int=${s%%.*}
    [[ $s == *.* ]] && frac=${s#*.}000000
    printf -v "$2" '%d' $((${int:-0} * 1000000 + 10#${frac:0:6}))
}

# --- checks ------------------------------------------------------------------------------
# rig_check DESCRIPTION COMMAND...: runs the command; a non-zero status fails the scenario
# (it goes on, so one run shows every failed check). Prints the outcome and how long it took.
rig_check() {
    local desc=$1 t0=${EPOCHREALTIME/./} took
    shift
    if "$@"; then
        took=$((${EPOCHREALTIME/./} - t0))
        printf '  ok: %s [%d.%d s]\n' "$desc" $((took / 1000000)) $((took % 1000000 / 100000))
    else
        took=$((${EPOCHREALTIME/./} - t0))
        printf '  FAILED: %s [%d.%d s]\n' "$desc" $((took / 1000000)) $((took % 1000000 / 100000))
        echo "$desc" >>"${RIG_SCENARIO_DIR:-/tmp}/failed-checks"
    fi
}
# rig_fail DESCRIPTION: records a failure without a command.
rig_fail() { rig_check "$1" false; }
# rig_skip REASON: ends the scenario as SKIP because something it needs is missing (e.g. not
# built): a skip is not a pass, so the rig's run fails (rig.sh, arm64/boot.sh).
rig_skip() {
    echo "$1" >"${RIG_SCENARIO_DIR:-/tmp}/skipped"
    echo "  SKIP: $1"
    exit 77
}
# rig_skip_expected REASON: ends the scenario as a skip on purpose (it does not apply here, and
# REASON says why): reported as "SKIP name (T s): expected: REASON", and the run does not fail.
rig_skip_expected() {
    : >"${RIG_SCENARIO_DIR:-/tmp}/skip-expected"
    rig_skip "$1"
}

# rig_wait_until SECONDS COMMAND...: polls the command every 50 ms until it succeeds.
rig_wait_until() {
    local now deadline span
    rig_seconds_to_usec "$1" span
    shift
    rig_usec now
    deadline=$((now + span))
    until "$@"; do
        rig_usec now
        [ "$now" -lt "$deadline" ] || return 1
        rig_sleep 0.05
    done
    return 0 # (an until loop's status is its body's: the timed-out read's)
}

# rig_wait_for_line FILE REGEX [SECONDS]: waits until a line of FILE matches (bash regex).
rig_wait_for_line() { rig_wait_until "${3:-10}" rig_file_has_line "$1" "$2"; }
rig_file_has_line() {
    local line
    while IFS= read -r line; do
        [[ $line =~ $2 ]] && return 0
    done <"$1" 2>/dev/null
    return 1
}

# --- background programs -----------------------------------------------------------------
# rig_spawn NAME COMMAND...: starts the command in the background with its output in
# $RIG_SCENARIO_DIR/NAME.log; the runner stops it after the scenario if it is still running.
rig_spawn() {
    local name=$1
    shift
    "$@" >"${RIG_SCENARIO_DIR:-/tmp}/$name.log" 2>&1 &
    echo $! >"$RIG_STATE/pids/$name"
}
# rig_pid NAME VAR: the pid of a spawned program (or a shared one); fails when there is none.
rig_pid() {
    local f=$RIG_STATE/pids/$1
    [ -f "$f" ] || f=$RIG_STATE/shared/$1
    [ -f "$f" ] && read -r "$2" <"$f"
}
rig_alive() {
    local pid
    rig_pid "$1" pid && kill -0 "$pid" 2>/dev/null
}
rig_gone() { ! kill -0 "$1" 2>/dev/null; }
# rig_ready_or_gone NAME FILE: FILE exists, or the program NAME is no longer running.
rig_ready_or_gone() { [ -e "$2" ] || ! rig_alive "$1"; }
# rig_stop NAME [SIGNAL]: stops it (SIGTERM, then SIGKILL after 3 s) and reaps it.
rig_stop() {
    local pid
    rig_pid "$1" pid || return 0
    rm -f "$RIG_STATE/pids/$1" "$RIG_STATE/shared/$1"
    kill -"${2:-TERM}" "$pid" 2>/dev/null || return 0
    rig_wait_until 3 rig_gone "$pid" || kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    return 0
}
# rig_wait NAME [SECONDS]: waits for a program this shell spawned to exit; returns its status
# (124 if it is still running then).
rig_wait() {
    local pid
    rig_pid "$1" pid || return 127
    rig_wait_until "${2:-10}" rig_gone "$pid" || return 124
    rm -f "$RIG_STATE/pids/$1"
    wait "$pid"
}
rig_stop_all() {
    local f
    for f in "$RIG_STATE"/pids/*; do
        [ -e "$f" ] && rig_stop "${f##*/}"
    done
    rm -f "$RIG_STATE"/feeders/*
}

# --- cameras: vivid ----------------------------------------------------------------------
# rig_vivid_node INSTANCE cap|out VAR: VAR=/dev/videoN of that vivid node.
rig_vivid_node() {
    local f name
    for f in /sys/class/video4linux/video*; do
        read -r name <"$f/name" 2>/dev/null || continue
        if [ "$name" = "vivid-00$1-vid-$2" ]; then
            printf -v "$3" '/dev/%s' "${f##*/}"
            return 0
        fi
    done
    return 1
}

# Loads vivid (two instances, each a capture and an output node) and sets up bit-exact
# loopback on both: capture input 3 (HDMI) and output 1 (HDMI), DV timings index 0, YUYV at
# 640x480 on both sides, loop_video=1 and osd_text_mode=2 (no text drawn over the frame).
# The left camera is instance 0, the right one instance 1; /dev/rangefinder/{left,right}
# point at the capture nodes, as the project's udev rules do on the device (made here, or by
# udev itself with RIG_CAMERA_LINKS=udev: the arm64 guest runs the package's rules).
rig_vivid_load() {
    modprobe vivid n_devs=2 node_types=0x101,0x101 || return 1
    local i side cap out
    for i in 0 1; do
        side=LEFT
        [ $i -eq 1 ] && side=RIGHT
        if ! rig_vivid_node $i cap cap || ! rig_vivid_node $i out out; then
            echo "rig: vivid instance $i has no capture/output node" >&2
            return 1
        fi
        if ! v4l2-ctl -d "$cap" --set-input=3 --set-dv-bt-timings index=0 \
            --set-fmt-video=width=$RIG_FRAME_W,height=$RIG_FRAME_H,pixelformat=YUYV \
            -c loop_video=1,osd_text_mode=2 >/dev/null ||
            ! v4l2-ctl -d "$out" --set-output=1 --set-dv-bt-timings index=0 \
                --set-fmt-video-out=width=$RIG_FRAME_W,height=$RIG_FRAME_H,pixelformat=YUYV \
                >/dev/null; then
            echo "rig: configuring vivid instance $i ($cap, $out) failed" >&2
            return 1
        fi
        rig_env_set "RIG_${side}_CAP" "$cap"
        rig_env_set "RIG_${side}_OUT" "$out"
    done
    [ "${RIG_CAMERA_LINKS:-}" != udev ] || return 0
    mkdir -p /dev/rangefinder
    ln -sfn "$RIG_LEFT_CAP" /dev/rangefinder/left
    ln -sfn "$RIG_RIGHT_CAP" /dev/rangefinder/right
}

rig_vivid_unloaded() { modprobe -r vivid 2>/dev/null; }
# rig_vivid_unload [SECONDS]: stops the feeders and unloads vivid, retrying while a program
# still holds one of its nodes open (the module is busy until every fd is closed).
rig_vivid_unload() {
    local side
    for side in left right; do rig_stop "feeder-$side"; done
    rig_wait_until "${1:-10}" rig_vivid_unloaded || {
        echo "rig: vivid still in use after ${1:-10} s" >&2
        return 1
    }
}

# rig_vivid_reload [SECONDS]: a replug of both cameras: unload, load, configure, and restart
# the feeders that were running, with their frames.
rig_vivid_reload() {
    local saved f args
    mktemp -d -v saved "$RIG_STATE/saved.XXXXXX" || return 1
    cp "$RIG_STATE"/feeders/* "$saved"/ 2>/dev/null
    rig_vivid_unload "${1:-10}" && rig_vivid_load || return 1
    for f in "$saved"/*; do
        [ -e "$f" ] || continue
        mapfile -d '' -t args <"$f"
        rig_feeder_start "${f##*/}" "${args[@]}" || return 1
    done
    rm -rf "$saved"
}

rig_side_cap() { if [ "$1" = left ]; then echo "$RIG_LEFT_CAP"; else echo "$RIG_RIGHT_CAP"; fi; }
rig_side_out() { if [ "$1" = left ]; then echo "$RIG_LEFT_OUT"; else echo "$RIG_RIGHT_OUT"; fi; }

# rig_vivid_control left|right NAME=VALUE...: sets vivid controls on a camera, e.g.
# disconnect=1, inject_vidioc_streamon_error=1, inject_fatal_streaming_error=1.
rig_vivid_control() {
    local cap side=$1
    shift
    cap=$RIG_RIGHT_CAP
    [ "$side" = left ] && cap=$RIG_LEFT_CAP
    local IFS=,
    v4l2-ctl -d "$cap" -c "$*"
}
# rig_camera_disconnect left|right: a simulated unplug. Every open fd of that vivid instance
# gets POLLERR/ENODEV and new opens fail; when the last fd is closed vivid reconnects the
# instance by itself (vivid_fop_release), with its input, timings and format kept.
rig_camera_disconnect() { rig_vivid_control "$1" disconnect=1; }

# rig_frames DATASET left|right VAR: VAR=a folder of that side's frames as YUYV; a relative
# DATASET is taken from the source tree (tests/data/...), as in rig-dataset lines. rig.sh
# converts the datasets scenarios declare ("# rig-dataset: PATH") on the host before the
# boot; any other is converted here, once per boot, which costs 7-10 s of OpenCV loading.
rig_frames() {
    local dir=$1 key
    [[ $dir == /* ]] || dir=$RIG_SOURCE_DIR/$dir # as in "# rig-dataset:" lines
    local resolved
    realpath -q -a resolved "$dir" 2>/dev/null && dir=${resolved[0]} || return 1
    key=${dir//\//_}
    if [ -d "$RIG_OUT/frames/$key/$2" ]; then
        printf -v "$3" '%s' "$RIG_OUT/frames/$key/$2"
        return 0
    fi
    if [ ! -d "$RIG_STATE/frames/$key/$2" ]; then
        echo "rig: converting $dir ($2) in the guest; declare '# rig-dataset: $1' to do it on the host" >&2
        "$RIG_TOOLS_DIR/rig_frame_convert" --dataset "$dir" --side "$2" \
            --out "$RIG_STATE/frames/$key/$2.tmp" >&2 || return 1
        mv "$RIG_STATE/frames/$key/$2.tmp" "$RIG_STATE/frames/$key/$2"
    fi
    printf -v "$3" '%s' "$RIG_STATE/frames/$key/$2"
}

# rig_dataset_rows DATASET COLUMN=VALUE VAR: VAR=the 0-based manifest rows of DATASET (as in
# rig-dataset lines) whose COLUMN is VALUE ("actual_cm=40.0", "expect=no_target"), an array.
rig_dataset_rows() {
    local dir=$1 column=${2%%=*} value=${2#*=} header line i=0 k=-1
    local -a names fields
    [[ $dir == /* ]] || dir=$RIG_SOURCE_DIR/$dir
    local -n _rig_rows=$3 # (a name the caller's array cannot have)
    _rig_rows=()
    {
        IFS= read -r header || return 1
        IFS=, read -r -a names <<<"${header%$'\r'}"
        for i in "${!names[@]}"; do [ "${names[$i]}" = "$column" ] && k=$i; done
        [ "$k" -ge 0 ] || { echo "rig: $dir/manifest.csv has no column $column" >&2; return 1; }
        i=0
        while IFS= read -r line; do
            IFS=, read -r -a fields <<<"${line%$'\r'}"
            [ "${fields[$k]:-}" = "$value" ] && _rig_rows+=("$i")
            i=$((i + 1))
        done
    } <"$dir/manifest.csv"
    [ ${#_rig_rows[@]} -gt 0 ] || { echo "rig: no row of $dir has $column=$value" >&2; return 1; }
}

# rig_feeder_start left|right [--no-wait] [--hold N] [--rows COLUMN=VALUE] DATASET: keeps
# writing the dataset's frames for that side (looping, each shown N output frames; only the
# manifest rows whose COLUMN is VALUE with --rows, e.g. one distance) to the camera's vivid
# output node, and waits until it streams (--no-wait: rig_feeder_wait does). The images must
# be 640x480.
rig_feeder_start() {
    local side=$1 hold=1 select='' frames out wait=1
    shift
    [ "$1" = --no-wait ] && { wait=0; shift; }
    [ "$1" = --hold ] && { hold=$2; shift 2; }
    [ "$1" = --rows ] && { select=$2; shift 2; }
    rig_frames "$1" "$side" frames || return 1
    local -a files=("$frames")
    if [ -n "$select" ]; then
        local -a rows
        rig_dataset_rows "$1" "$select" rows || return 1
        files=()
        local r
        for r in "${rows[@]}"; do printf -v r '%s/frame-%04d.yuyv' "$frames" "$r"; files+=("$r"); done
    fi
    out=$RIG_RIGHT_OUT
    [ "$side" = left ] && out=$RIG_LEFT_OUT
    rm -f "$RIG_STATE/feeder-$side.ready"
    printf '%s\0' --hold "$hold" ${select:+--rows "$select"} "$1" >"$RIG_STATE/feeders/$side"
    rig_spawn "feeder-$side" "${RIG_FRAME_FEEDER:-$RIG_TOOLS_DIR/rig_frame_feeder}" --device "$out" --hold "$hold" \
        --ready-file "$RIG_STATE/feeder-$side.ready" "${files[@]}"
    [ $wait -eq 0 ] || rig_feeder_wait "$side"
}
# rig_feeder_wait left|right: waits (RIG_FEEDER_WAIT_S, 10 s) for a feeder started with
# --no-wait to stream.
rig_feeder_wait() {
    rig_wait_until "${RIG_FEEDER_WAIT_S:-10}" rig_ready_or_gone "feeder-$1" "$RIG_STATE/feeder-$1.ready"
    [ -e "$RIG_STATE/feeder-$1.ready" ] || {
        echo "rig: the $1 feeder did not start:" >&2
        cat "${RIG_SCENARIO_DIR:-/tmp}/feeder-$1.log" >&2
        return 1
    }
}
rig_feeder_stop() {
    rig_stop "feeder-$1"
    rm -f "$RIG_STATE/feeders/$1"
}

# rig_loopback_check left|right DATASET: feeds the dataset's frames for that side and checks
# that frames captured from the camera are byte for byte frames the feeder wrote, and that
# more than one of them came through (the loop is live, not one stuck frame). Under TCG vivid
# drops frames, so give it at least three different frames: with two, the drops can line up
# with the loop and show one frame only.
rig_loopback_check() {
    local side=$1 dataset=$2 frames cap
    rig_frames "$dataset" "$side" frames || return 1
    rig_feeder_start "$side" "$dataset" || return 1
    cap=$RIG_RIGHT_CAP
    [ "$side" = left ] && cap=$RIG_LEFT_CAP
    "$RIG_TOOLS_DIR/rig_frame_grab" --device "$cap" --skip 2 --frames 8 --match "$frames" \
        --min-distinct 2 --out "${RIG_SCENARIO_DIR:-/tmp}/loopback-$side" \
        >"${RIG_SCENARIO_DIR:-/tmp}/loopback-$side.log" 2>&1
    local rc=$? line last
    rig_feeder_stop "$side"
    while IFS= read -r line; do last=$line; done <"${RIG_SCENARIO_DIR:-/tmp}/loopback-$side.log"
    echo "  $side: $last"
    return $rc
}

# --- button: gpio-sim --------------------------------------------------------------------
# A gpio-sim chip with one bank of 32 lines; line 17 is named "trigger". Its pull stands for
# the button: pull-up is released (the Button is active-low with a pull-up), pull-down is
# pressed, and each flip is a real edge on the GPIO character device.
rig_gpio_sim_setup() {
    modprobe configfs || return 1
    mountpoint -q /sys/kernel/config || mount -t configfs configfs /sys/kernel/config || return 1
    if [ "$RIG_GPIO_SIM_KO" = builtin ]; then
        modprobe gpio-sim || return 1
    else
        [ -d /sys/module/gpio_sim ] || insmod "$RIG_GPIO_SIM_KO" || return 1
    fi
    local d=/sys/kernel/config/gpio-sim/rig
    if [ ! -d $d ]; then
        mkdir -p $d/bank0/line$RIG_GPIO_LINE &&
            echo $RIG_GPIO_NUM_LINES >$d/bank0/num_lines &&
            echo rig-gpio >$d/bank0/label &&
            echo $RIG_GPIO_LINE_NAME >$d/bank0/line$RIG_GPIO_LINE/name &&
            echo 1 >$d/live || return 1
    fi
    local dev chip base f
    read -r dev <$d/dev_name && read -r chip <$d/bank0/chip_name || return 1
    for f in /sys/devices/platform/"$dev"/gpio/gpiochip*/base; do read -r base <"$f"; done
    [ -n "$base" ] || return 1
    rig_env_set RIG_GPIO_CHIP "/dev/$chip"
    rig_env_set RIG_GPIO_CHIP_NAME "$chip"
    rig_env_set RIG_GPIO_PULL "/sys/devices/platform/$dev/$chip/sim_gpio$RIG_GPIO_LINE/pull"
    rig_env_set RIG_GPIO_NUMBER $((base + RIG_GPIO_LINE)) # as the gpio trace events print it
    rig_release
}
rig_press() { echo pull-down >"$RIG_GPIO_PULL"; }
rig_release() { echo pull-up >"$RIG_GPIO_PULL"; }
# rig_press_for SECONDS: a press held that long (>= 1 s is a long press).
rig_press_for() {
    rig_press
    rig_sleep "$1"
    rig_release
}
rig_gpio_value() { cat "${RIG_GPIO_PULL%/pull}/value"; }
# rig_gpio_line_used CONSUMER: a program (gpiomon, rangefinderd) holds the trigger line.
rig_gpio_line_used() {
    local line
    while IFS= read -r line; do
        [[ $line =~ ^[[:space:]]+line[[:space:]]+$RIG_GPIO_LINE:.*\"$1\" ]] && return 0
    done < <(gpioinfo "$RIG_GPIO_CHIP_NAME")
    return 1
}

# The Linux irq of the trigger line. gpio-sim maps it when a consumer first asks for edge
# events and keeps the mapping while the chip lives, so a short gpiomon creates it; the
# irq_handler_entry filter then keeps the trace to that line (every virtio and serial
# interrupt would swamp it otherwise).
rig_gpio_irq_mapped() {
    local d chip hwirq
    for d in /sys/kernel/irq/*; do
        if ! read -r chip <"$d/chip_name" 2>/dev/null || [ "$chip" != irq_sim ]; then continue; fi
        if ! read -r hwirq <"$d/hwirq" || [ "$hwirq" != "$RIG_GPIO_LINE" ]; then continue; fi
        printf -v "$1" '%s' "${d##*/}"
        return 0
    done
    return 1
}
rig_gpio_irq() { # rig_gpio_irq VAR
    rig_gpio_irq_mapped "$1" && return 0
    gpiomon "$RIG_GPIO_CHIP_NAME" "$RIG_GPIO_LINE" >/dev/null 2>&1 &
    local pid=$!
    rig_wait_until 10 rig_gpio_irq_mapped "$1"
    local rc=$?
    kill $pid 2>/dev/null
    wait $pid 2>/dev/null
    return $rc
}

# --- LCD bus: i2c-stub -------------------------------------------------------------------
# i2c-dev and i2c-stub with one chip at 0x27 (the PCF8574 backpack's address): /dev/i2c-N
# takes SMBus transfers, and the smbus_write trace event logs each byte the driver sends.
# i2c-stub is the kernel's, or the module $RIG_I2C_STUB_KO (built out of tree for arm64).
rig_i2c_setup() {
    modprobe i2c-dev || return 1
    if [ -n "${RIG_I2C_STUB_KO:-}" ]; then
        [ -d /sys/module/i2c_stub ] || insmod "$RIG_I2C_STUB_KO" chip_addr="$RIG_LCD_ADDR" || return 1
    else
        modprobe i2c-stub chip_addr="$RIG_LCD_ADDR" || return 1
    fi
    local a name
    for a in /sys/class/i2c-adapter/i2c-*; do
        read -r name <"$a/name"
        if [ "$name" = "SMBus stub driver" ]; then
            rig_env_set RIG_I2C_BUS "${a##*i2c-}"
            rig_env_set RIG_I2C_DEV "/dev/i2c-${a##*i2c-}"
            return 0
        fi
    done
    echo "rig: no i2c-stub adapter" >&2
    return 1
}

# --- trace: kernel timestamps of GPIO edges and LCD bytes -------------------------------
# Clock "mono" is CLOCK_MONOTONIC, the clock of the GPIO event timestamps and of the
# daemon's own figures. Events: smbus/smbus_write (each byte to the LCD), gpio/gpio_value
# (the irq thread reading the line's level at an edge), irq/irq_handler_entry (the edge's
# hard interrupt), each filtered to the rig's line.
rig_trace_setup() {
    mountpoint -q $RIG_TRACE || mount -t tracefs tracefs $RIG_TRACE || return 1
    local irq
    rig_gpio_irq irq || { echo "rig: no irq for the trigger line" >&2; return 1; }
    rig_env_set RIG_GPIO_IRQ "$irq"
    local e=$RIG_TRACE/events
    echo 0 >$RIG_TRACE/tracing_on &&
        echo mono >$RIG_TRACE/trace_clock &&
        echo 4096 >$RIG_TRACE/buffer_size_kb &&
        echo 1 >$e/smbus/smbus_write/enable &&
        echo "gpio == $RIG_GPIO_NUMBER" >$e/gpio/gpio_value/filter &&
        echo 1 >$e/gpio/gpio_value/enable &&
        echo "irq == $irq" >$e/irq/irq_handler_entry/filter &&
        echo 1 >$e/irq/irq_handler_entry/enable &&
        echo 1 >$RIG_TRACE/tracing_on
}
rig_trace_clear() { : >$RIG_TRACE/trace; }
rig_trace_mark() { echo "rig: $*" >$RIG_TRACE/trace_marker; }
# rig_trace_save FILE: a snapshot of the trace so far.
rig_trace_save() { cat $RIG_TRACE/trace >"$1"; }

# rig_lcd_bytes [TRACE]: the bytes sent to the LCD's address, one "SECONDS HEX" a line (two
# lower-case hex digits), in order. TRACE defaults to the live trace.
rig_lcd_bytes() {
    awk -v bus="i2c-$RIG_I2C_BUS" -v addr="$(printf 'a=%03x' "$RIG_LCD_ADDR")" '
        $0 ~ /smbus_write:/ {
            for (i = 1; i <= NF; i++) if ($i == "smbus_write:") break
            if ($(i + 1) != bus || $(i + 2) != addr) next
            ts = $(i - 1); sub(/:$/, "", ts)
            c = tolower($(i + 4)); sub(/^c=/, "", c)
            if (length(c) == 1) c = "0" c
            if ($(i + 5) == "BYTE") print ts, c
            else print "rig: smbus_write that is not a send byte: " $0 > "/dev/stderr"
        }' "${1:-$RIG_TRACE/trace}"
}

# rig_lcd_send HEX...: bytes to the LCD's address, each one SMBus send-byte, 2 ms apart.
rig_lcd_send() {
    "$RIG_TOOLS_DIR/rig_i2c_send" --device "$RIG_I2C_DEV" --address "$RIG_LCD_ADDR" \
        --delay-us 2000 "$@"
}

# rig_lcd_decoder VAR: VAR=the HD44780 decoder (hd44780_decode from tests/tools/hd44780, or
# $RIG_LCD_DECODER); fails when it is not built.
rig_lcd_decoder() {
    printf -v "$1" '%s' "${RIG_LCD_DECODER:-$RIG_BUILD_DIR/tests/tools/hd44780/hd44780_decode}"
    [ -x "${!1}" ]
}
# rig_lcd_screen [TRACE [DECODER-OPTION...]]: what the LCD shows after the bytes in TRACE
# (default: the live trace), one row a line, as a person would read it. Options go to the
# decoder: --timeline prints every screen that stayed with the time of its last byte,
# --strict fails on an HD44780 protocol violation. i2c-stub transfers take no time, so the
# decoder puts back the bus time of a real backpack's (RIG_LCD_BUS_KHZ, 100 kHz: 200 us a
# byte), which the driver counts on for the 37 us an instruction takes.
rig_lcd_screen() {
    local decoder trace=${1:-$RIG_TRACE/trace}
    shift
    rig_lcd_decoder decoder || { echo "rig: $decoder is not built" >&2; return 2; }
    "$decoder" --adapter "$RIG_I2C_BUS" --address "$RIG_LCD_ADDR" --bus-khz "$RIG_LCD_BUS_KHZ" \
        "$@" <"$trace"
}

# rig_gpio_edges [TRACE]: the trigger line's edges, one "SECONDS LEVEL" a line (LEVEL 0 is
# a press, 1 a release). The time is the edge's hard interrupt (irq_handler_entry), the
# level the one the irq thread then read (gpio_value from task "irq/N-consumer"). The kernel
# reads the level only for a consumer of both edges (as the Button is); for any other the
# LEVEL is "?".
rig_gpio_edges() {
    awk -v irq="$RIG_GPIO_IRQ" '
        function ts(   i) { for (i = 1; i <= NF; i++) if ($i ~ /^[0-9]+\.[0-9]+:$/) return substr($i, 1, length($i) - 1) }
        / irq_handler_entry: irq=/ {
            if ($0 !~ ("irq=" irq " ")) next
            if (hard != "") print hard, "?"
            hard = ts(); next
        }
        / gpio_value: / {
            for (i = 1; i <= NF; i++) if ($i == "gpio_value:") break
            if ($(i + 2) != "get" || $1 !~ ("^irq/" irq "-")) next
            print (hard != "" ? hard : ts()), $(i + 3)
            hard = ""
        }
        END { if (hard != "") print hard, "?" }' "${1:-$RIG_TRACE/trace}"
}

# rig_edge_latency [TRACE]: for each press edge, the time from it to the last LCD byte
# before the next press (or the end of TRACE), from the kernel's own timestamps:
#   press 1: edge 12.345678 s, last LCD byte 12.456789 s, latency 111.111 ms (42 bytes)
# Save the trace once the result is on the screen and before anything else is drawn.
rig_edge_latency() {
    local trace=${1:-$RIG_TRACE/trace}
    { rig_gpio_edges "$trace" | awk '{ print $1, "edge", $2 }'
      rig_lcd_bytes "$trace" | awk '{ print $1, "lcd", $2 }'; } | sort -s -n -k1,1 | awk '
        function flush() {
            if (!open) return
            if (n) printf "press %d: edge %s s, last LCD byte %s s, latency %.3f ms (%d bytes)\n", k, e, last, (last - e) * 1000, n
            else printf "press %d: edge %s s, no LCD byte after it\n", k, e
        }
        $2 == "edge" && $3 == 0 { flush(); open = 1; k++; e = $1; n = 0; next }
        $2 == "lcd" && open { last = $1; n++ }
        END { flush() }'
}

# --- the daemon ----------------------------------------------------------------------------
RIG_DAEMON=${RIG_DAEMON:-$RIG_BUILD_DIR/app/daemon/rangefinderd}
# rig_notify_start: a stand-in for systemd's end of sd_notify; NOTIFY_SOCKET is exported and
# each message lands in $RIG_SCENARIO_DIR/notify.log as "MONOTONIC-SECONDS MESSAGE".
rig_notify_start() {
    rig_alive notify && return 0
    export NOTIFY_SOCKET=$RIG_STATE/notify.sock
    rm -f "$NOTIFY_SOCKET"
    rig_spawn notify "$RIG_TOOLS_DIR/rig_notify_sink" "$NOTIFY_SOCKET"
    rig_wait_until 10 test -S "$NOTIFY_SOCKET"
}
# rig_daemon_start [--no-wait] ARG...: starts rangefinderd (log: daemon.log) with
# NOTIFY_SOCKET set and waits up to 60 s for READY=1 (loading OpenCV alone takes 7-10 s
# under TCG). Skips the scenario while the daemon is not built.
rig_daemon_start() {
    local wait=1
    [ "${1:-}" = --no-wait ] && { wait=0; shift; }
    [ -x "$RIG_DAEMON" ] || rig_skip "$RIG_DAEMON is not built yet"
    rig_notify_start || return 1
    rig_spawn daemon "$RIG_DAEMON" "$@"
    [ $wait -eq 0 ] || rig_wait_for_line "$RIG_SCENARIO_DIR/notify.log" ' READY=1' 60
}

# --- the shared daemon (scenarios 1?_daemon_*) -------------------------------------------
# rangefinderd takes 2-10 s to start under TCG (OpenCV's shared libraries), so the daemon
# scenarios share one: the first to call rig_daemon_up starts it with the rig's settings
# (rig_daemon_config), in a session of its own, and it runs on across scenarios (the runner's
# rig_stop_all leaves it) until a scenario stops it (rig_daemon_stop) or the runner does after
# the last one. A scenario that finds it gone fails a check and starts a new one. Its files:
# $RIG_DAEMON_DIR/daemon.log (each scenario's part is also saved as its shared-daemon.log),
# notify.log, rangefinder.toml, exit-status; its state (history.db, control.sock) is in
# $RIG_DAEMON_STATE. While it runs the runner does not clear the trace, so its LCD can always
# be decoded from the daemon's first byte on.
RIG_DAEMON_DIR=$RIG_OUT/daemon
RIG_DAEMON_STATE=$RIG_STATE/daemon
RIG_DAEMON_LOG=$RIG_DAEMON_DIR/daemon.log
RIG_DAEMON_NOTIFY=$RIG_DAEMON_DIR/notify.log
RIG_DAEMON_HISTORY=$RIG_DAEMON_STATE/history.db
RIG_DAEMON_SOCKET=$RIG_DAEMON_STATE/control.sock
# Under TCG the daemon measures a few pairs a second, so a reading takes fewer pairs and vivid
# drops most of its 59.94 Hz frames (the capture path would otherwise eat the CPU copying
# frames nobody measures): each camera delivers about RIG_CAMERA_FPS, the ring then holds a
# reading's pairs and a press is answered from it, as on the device.
RIG_PAIRS_PER_READING=${RIG_PAIRS_PER_READING:-5}  # [measure] pairs_per_reading (default 10)
RIG_RING_MAX_AGE_MS=${RIG_RING_MAX_AGE_MS:-1500}   # [measure] ring_max_age_ms (default 1000)
RIG_VIVID_DROPPED_PCT=${RIG_VIVID_DROPPED_PCT:-90} # vivid's percentage_of_dropped_buffers
RIG_WATCHDOG_USEC=4000000 # as systemd's WatchdogSec=4: a keep-alive every 2 s
RIG_CLI=${RIG_CLI:-$RIG_BUILD_DIR/app/cli/rangefinder}

# The settings the rig runs the daemon with: the rig's devices, everything else the defaults
# but for the idle sleep (off), the reopen interval of a lost camera (500 ms) and the frame
# rate (vivid's HDMI input runs at its DV timings' 59.94 Hz and has no rate control).
rig_daemon_config() {
    cat <<EOF
# rangefinderd in the kernel rig (tests/system/guest/lib.sh rig_daemon_config)
[cameras]
source = "v4l2"
left = "/dev/rangefinder/left"
right = "/dev/rangefinder/right"
input = 3
width = $RIG_FRAME_W
height = $RIG_FRAME_H
format = "yuyv"
fps = 0.0
retry_ms = 500

[button]
gpio = true
chip = "$RIG_GPIO_CHIP"
line = "$RIG_GPIO_LINE"
socket = true
socket_path = "$RIG_DAEMON_SOCKET"

[lcd]
driver = "hd44780"
device = "$RIG_I2C_DEV"
address = $RIG_LCD_ADDR

[measure]
pairs_per_reading = $RIG_PAIRS_PER_READING
continuous_window = $RIG_PAIRS_PER_READING
ring_max_age_ms = $RIG_RING_MAX_AGE_MS

[power]
idle_timeout_s = 0

[history]
path = "$RIG_DAEMON_HISTORY"

[log]
levels = "info"
EOF
}

# rig_lines FILE VAR: VAR=how many lines FILE has (0 when there is no FILE).
rig_lines() {
    local -a _rig_l=()
    [ -f "$1" ] && mapfile -t _rig_l <"$1"
    printf -v "$2" '%d' ${#_rig_l[@]}
}
# rig_line_after FILE N REGEX [VAR]: a line after the first N of FILE matches the bash REGEX
# (VAR=the first that does).
rig_line_after() {
    local line i=0
    while IFS= read -r line; do
        i=$((i + 1))
        if [ $i -gt "$2" ] && [[ $line =~ $3 ]]; then
            [ -z "${4:-}" ] || printf -v "$4" '%s' "$line"
            return 0
        fi
    done <"$1" 2>/dev/null
    return 1
}

# rig_daemon_up: makes sure the shared daemon runs (starting it and waiting up to 60 s for its
# READY=1 when it does not) and marks where this scenario's part of its log and of its
# sd_notify messages begins (rig_daemon_logged, rig_daemon_notified).
rig_daemon_up() {
    rig_lines "$RIG_DAEMON_LOG" RIG_DAEMON_FROM
    rig_lines "$RIG_DAEMON_NOTIFY" RIG_NOTIFY_FROM
    rig_alive shared-daemon && return 0
    [ -x "$RIG_DAEMON" ] || rig_skip "$RIG_DAEMON is not built yet"
    if [ -e "$RIG_STATE/shared-daemon.started" ]; then
        local status=unknown
        read -r status <"$RIG_DAEMON_DIR/exit-status" 2>/dev/null
        rig_fail "the shared daemon still runs (it ended after an earlier scenario, exit status $status)"
    fi
    mkdir -p "$RIG_DAEMON_DIR" "$RIG_DAEMON_STATE"
    rig_daemon_config >"$RIG_DAEMON_DIR/rangefinder.toml"
    local socket=$RIG_DAEMON_STATE/notify.sock
    if ! rig_alive shared-notify; then
        rm -f "$socket"
        setsid "$RIG_TOOLS_DIR/rig_notify_sink" "$socket" >>"$RIG_DAEMON_NOTIFY" 2>&1 </dev/null &
        echo $! >"$RIG_STATE/shared/shared-notify"
        rig_wait_until 10 test -S "$socket" || return 1
    fi
    local side
    for side in left right; do
        rig_vivid_control "$side" percentage_of_dropped_buffers="$RIG_VIVID_DROPPED_PCT" || return 1
    done
    rm -f "$RIG_DAEMON_DIR/exit-status" "$RIG_STATE/shared/shared-daemon"
    : >"$RIG_STATE/shared-daemon.started"
    rig_trace_mark "daemon start"
    rig_usec RIG_DAEMON_STARTED_US
    # A wrapper in its own session keeps the exit status; a scenario's timeout cannot end it.
    # shellcheck disable=SC2016 # the wrapper's own bash expands its script
    NOTIFY_SOCKET=$socket WATCHDOG_USEC=$RIG_WATCHDOG_USEC setsid bash -c \
        '"${@:4}" >>"$1" 2>&1 </dev/null & echo $! >"$2"; wait $!; echo $? >"$3"' _ \
        "$RIG_DAEMON_LOG" "$RIG_STATE/shared/shared-daemon" "$RIG_DAEMON_DIR/exit-status" \
        "$RIG_DAEMON" --config "$RIG_DAEMON_DIR/rangefinder.toml" --state-dir "$RIG_DAEMON_STATE" \
        >/dev/null 2>&1 </dev/null &
    rig_wait_until 10 test -s "$RIG_STATE/shared/shared-daemon" &&
        rig_wait_until 60 rig_daemon_notified ' READY=1'
}

# rig_daemon_stop [SECONDS]: SIGTERM to the shared daemon; waits up to SECONDS (10) for it to
# end and returns its exit status (124: still running, then it is killed).
rig_daemon_stop() {
    local pid status
    rig_pid shared-daemon pid || return 127
    kill -TERM "$pid" 2>/dev/null
    if ! rig_wait_until "${1:-10}" test -s "$RIG_DAEMON_DIR/exit-status"; then
        kill -KILL "$pid" 2>/dev/null
        rm -f "$RIG_STATE/shared/shared-daemon" "$RIG_STATE/shared-daemon.started"
        return 124
    fi
    rm -f "$RIG_STATE/shared/shared-daemon" "$RIG_STATE/shared-daemon.started"
    read -r status <"$RIG_DAEMON_DIR/exit-status"
    return "$status"
}

# rig_daemon_logged REGEX [VAR]: the daemon logged a matching line in this scenario.
rig_daemon_logged() { rig_line_after "$RIG_DAEMON_LOG" "${RIG_DAEMON_FROM:-0}" "$1" "${2:-}"; }
# rig_daemon_wait_for REGEX [SECONDS [VAR]]: waits (10 s) for such a line.
rig_daemon_wait_for() { rig_wait_until "${2:-10}" rig_daemon_logged "$1" "${3:-}"; }
# rig_daemon_notified REGEX: the daemon sent a matching sd_notify message in this scenario.
rig_daemon_notified() { rig_line_after "$RIG_DAEMON_NOTIFY" "${RIG_NOTIFY_FROM:-0}" "$1"; }
# rig_daemon_mark: later rig_daemon_logged/notified calls look only at what comes after now.
rig_daemon_mark() {
    rig_lines "$RIG_DAEMON_LOG" RIG_DAEMON_FROM
    rig_lines "$RIG_DAEMON_NOTIFY" RIG_NOTIFY_FROM
}

# rig_trace_since MARK FILE: the trace from the last "rig: MARK" marker (rig_trace_mark) on;
# fails when there is no such marker. One pass over the live trace: under TCG every program
# started costs, so the helpers below read the trace once each.
rig_trace_since() {
    awk -v m="rig: $1" '
        substr($0, length($0) - length(m) + 1) == m && index($0, "tracing_mark_write: " m) { found = 1; n = 0 }
        found { line[++n] = $0 }
        END { for (i = 1; i <= n; i++) print line[i]; exit !found }' "$RIG_TRACE/trace" >"$2"
}
# rig_trace_time MARK FILE VAR: VAR=the trace time (seconds) of the last "rig: MARK" in FILE.
rig_trace_time() {
    local line _rig_t=
    while IFS= read -r line; do
        [[ $line == *"tracing_mark_write: rig: $1" ]] || continue
        [[ $line =~ \ ([0-9]+\.[0-9]+):\ tracing_mark_write ]] && _rig_t=${BASH_REMATCH[1]}
    done <"$2"
    printf -v "$3" '%s' "$_rig_t"
    [ -n "$_rig_t" ]
}

# rig_daemon_screen [FILE]: the daemon's LCD now, framed (--box: "|" + 16 cells + "|" a
# row), decoded strictly from its trace since it started; also saved to FILE. Fails on an
# HD44780 protocol violation.
rig_daemon_screen() {
    local trace=$RIG_STATE/daemon-lcd.trace out=${1:-$RIG_STATE/screen.txt} rc
    rig_trace_since "daemon start" "$trace" || return 2
    rig_lcd_screen "$trace" --box --strict >"$out" 2>"$out.err"
    rc=$?
    cat "$out"
    [ $rc -eq 0 ] || cat "$out.err"
    return $rc
}
# rig_daemon_timeline MARK FILE: every screen the daemon's LCD showed since "rig: MARK", one
# a line: "TIME|row 0|row 1|" (TIME: the trace time of its last byte).
rig_daemon_timeline() {
    local trace=$RIG_STATE/daemon-lcd.trace t
    rig_trace_since "daemon start" "$trace" && rig_trace_time "$1" "$trace" t || return 2
    rig_lcd_screen "$trace" --timeline 2>/dev/null | awk -F'|' -v t="$t" '$1 >= t' >"$2"
    [ -s "$2" ]
}
# rig_daemon_showed MARK ROW0-REGEX [ROW1-REGEX]: since "rig: MARK" the LCD showed (if only
# for a moment) a screen whose rows match the bash regexes; rig_daemon_shows is for now.
rig_daemon_showed() {
    local line
    local -a f
    rig_daemon_timeline "$1" "$RIG_STATE/timeline.txt" || return 1
    while IFS='|' read -r -a f; do
        [[ ${f[1]:-} =~ $2 ]] && [[ ${f[2]:-} =~ ${3:-} ]] && return 0
    done <"$RIG_STATE/timeline.txt"
    return 1
}
# rig_screen_row FILE N: row N (0, 1) of a framed screen, without the frame.
rig_screen_row() {
    local -a rows
    mapfile -t rows <"$1"
    local row=${rows[$(($2 + 1))]:-}
    row=${row#|}
    printf '%s\n' "${row%|}"
}

# rig_daemon_shows ROW0-REGEX [ROW1-REGEX]: the daemon's LCD shows rows matching the bash
# regexes now (16 cells each, trailing blanks kept); the screen goes to $RIG_STATE/screen.txt.
rig_daemon_shows() {
    rig_daemon_screen "$RIG_STATE/screen.txt" >/dev/null || return 1
    [[ $(rig_screen_row "$RIG_STATE/screen.txt" 0) =~ $1 ]] &&
        [[ $(rig_screen_row "$RIG_STATE/screen.txt" 1) =~ ${2:-} ]]
}

# rig_daemon_settle: waits until the daemon's ring holds only pairs of the frames fed now
# (ring_max_age_ms plus a margin for vivid's and the capture thread's buffers).
rig_daemon_settle() { rig_sleep "$(((RIG_RING_MAX_AGE_MS + 600) / 1000)).$((((RIG_RING_MAX_AGE_MS + 600) % 1000) / 100))"; }

# rig_feed_both [--rows COLUMN=VALUE] DATASET: both cameras' feeders on the dataset's frames
# (restarting running ones), then rig_daemon_settle if the daemon runs.
rig_feed_both() {
    rig_feeder_stop left
    rig_feeder_stop right
    rig_feeder_start left --no-wait "$@" && rig_feeder_start right "$@" &&
        rig_feeder_wait left || return 1
    if rig_alive shared-daemon; then rig_daemon_settle; fi
}

# rig_daemon_press [HOLD-SECONDS]: presses the trigger (gpio-sim) for HOLD s (0.1) and waits up
# to 20 s for the daemon's reading line. Then RIG_READING is that line, RIG_STATUS its status
# word (ok, out_of_range, ...; empty without a line), RIG_DISTANCE its distance (empty without
# one), RIG_PRESS_TRACE the trace from just before the press, and the
# press's two latency figures are printed and kept in $RIG_OUT/latency.txt: the kernel's, from
# the trigger's edge interrupt to the last LCD byte (trace timestamps), and the daemon's own
# ("latency X ms" in its line: the edge event's timestamp to the end of its LCD update).
rig_daemon_press() {
    local hold=${1:-0.1} from n mark
    RIG_PRESSES=$((${RIG_PRESSES:-0} + 1))
    n=$RIG_PRESSES
    mark="${RIG_SCENARIO_DIR##*/} press $n"
    rig_lines "$RIG_DAEMON_LOG" from
    rig_trace_mark "$mark"
    rig_press_for "$hold"
    RIG_READING=
    RIG_STATUS=
    RIG_DISTANCE=
    if ! rig_wait_until 20 rig_line_after "$RIG_DAEMON_LOG" "$from" 'Appliance: reading ' RIG_READING; then
        echo "  press $n: no reading logged within 20 s"
        return 1
    fi
    # shellcheck disable=SC2034 # RIG_STATUS, RIG_DISTANCE: for the scenarios
    [[ $RIG_READING =~ reading\ ([a-z_]+) ]] && RIG_STATUS=${BASH_REMATCH[1]}
    # shellcheck disable=SC2034
    [[ $RIG_READING =~ reading\ [a-z_]+\ ([0-9.]+)\ cm ]] && RIG_DISTANCE=${BASH_REMATCH[1]}
    RIG_PRESS_TRACE=$RIG_SCENARIO_DIR/press-$n.trace
    rig_trace_since "$mark" "$RIG_PRESS_TRACE"
    rig_latency_note "$mark" "$RIG_PRESS_TRACE" "$RIG_READING"
}
# rig_press_latency TRACE: "MS BYTES": the time from the first press edge in TRACE (the hard
# interrupt of the trigger line, whose level the irq thread then read as 0) to the last LCD
# byte after it, and how many bytes; "none 0" without an edge or a byte. rig_edge_latency
# does the same for every press, with more programs.
rig_press_latency() {
    awk -v irq="$RIG_GPIO_IRQ" -v bus="i2c-$RIG_I2C_BUS" -v addr="$(printf 'a=%03x' "$RIG_LCD_ADDR")" '
        function ts(   i) { for (i = 1; i <= NF; i++) if ($i ~ /^[0-9]+\.[0-9]+:$/) return substr($i, 1, length($i) - 1) }
        / irq_handler_entry: irq=/ { if ($0 ~ ("irq=" irq " ")) hard = ts(); next }
        / gpio_value: / && edge == "" {
            for (i = 1; i <= NF; i++) if ($i == "gpio_value:") break
            if ($(i + 2) == "get" && $(i + 3) == 0 && $1 ~ ("^irq/" irq "-")) edge = hard != "" ? hard : ts()
            next
        }
        / smbus_write: / && edge != "" {
            for (i = 1; i <= NF; i++) if ($i == "smbus_write:") break
            if ($(i + 1) == bus && $(i + 2) == addr) { last = ts(); n++ }
        }
        END { if (n) printf "%.3f %d\n", (last - edge) * 1000, n; else print "none 0" }' "$1"
}
# rig_latency_note WHAT TRACE LINE: prints and keeps the latency figures of one press.
rig_latency_note() {
    local kernel bytes daemon=none
    read -r kernel bytes < <(rig_press_latency "$2")
    [[ $3 =~ latency\ ([0-9.]+)\ ms ]] && daemon=${BASH_REMATCH[1]}
    # shellcheck disable=SC2034 # for the scenarios
    RIG_KERNEL_MS=$kernel RIG_DAEMON_MS=$daemon
    local figure="kernel $kernel ms (edge to the last of $bytes LCD bytes)"
    [ "$bytes" != 0 ] || figure="kernel none (no LCD byte after the edge)"
    local note="$1: $figure, daemon $daemon ms | ${3#*Appliance: }"
    echo "  $note"
    echo "$note" >>"$RIG_OUT/latency.txt"
}

# rig_screen_distance FILE VAR: VAR=the distance the first row of a framed screen shows
# ("39.9 cm ..." -> 39.9); fails when it shows none.
rig_screen_distance() {
    local row
    row=$(rig_screen_row "$1" 0)
    [[ $row =~ ^([0-9]+\.[0-9])\ cm ]] || return 1
    printf -v "$2" '%s' "${BASH_REMATCH[1]}"
}
# rig_near VALUE EXPECTED DIFFERENCE: |VALUE - EXPECTED| <= DIFFERENCE.
rig_near() {
    awk -v v="$1" -v e="$2" -v d="$3" 'BEGIN { x = v - e; if (x < 0) x = -x; exit !(v != "" && x <= d) }'
}
# rig_within VALUE EXPECTED PERCENT: |VALUE - EXPECTED| <= PERCENT % of EXPECTED.
rig_within() {
    awk -v v="$1" -v e="$2" -v p="$3" 'BEGIN { d = v - e; if (d < 0) d = -d; exit !(v != "" && d <= e * p / 100) }'
}

# --- setup of everything -----------------------------------------------------------------
rig_env_set() { # rig_env_set NAME VALUE: sets it here and for every later scenario
    printf -v "$1" '%s' "$2"
    export "${1?}"
    printf 'export %s=%q\n' "$1" "$2" >>"$RIG_STATE/devices.env" # the last line wins
}

rig_devices_setup() {
    local part
    for part in vivid_load gpio_sim_setup i2c_setup trace_setup; do
        rig_log "rig: $part"
        rig_$part || { echo "rig: $part failed" >&2; return 1; }
    done
    rig_log "rig: devices ready"
}

rig_node_works() { [ -e "$1" ] && v4l2-ctl -d "$1" --info >/dev/null 2>&1; }
# Before each scenario: puts back what the previous one took away (a disconnected or
# unloaded vivid, an unloaded i2c-stub) and releases the button.
rig_devices_ensure() {
    local n
    for n in "${RIG_LEFT_CAP:-}" "${RIG_RIGHT_CAP:-}" "${RIG_LEFT_OUT:-}" "${RIG_RIGHT_OUT:-}"; do
        rig_node_works "$n" && continue
        rig_log "rig: $n does not answer: reloading vivid"
        if [ -d /sys/module/vivid ]; then rig_vivid_unload || return 1; fi
        rig_vivid_load || return 1
        break
    done
    [ -e "${RIG_I2C_DEV:-/nonexistent}" ] || rig_i2c_setup || return 1
    rig_release
}
