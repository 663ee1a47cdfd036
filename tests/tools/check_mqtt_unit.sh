#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The unit with the MQTT drop-in `rangefinder config --mqtt-unit` makes: verified, exposure at most 1.5.
set -euo pipefail
rangefinder=$1 unit=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { grep -qx -- "$2" "$1" || { echo "check_mqtt_unit: $1 lacks '$2'"; cat "$1"; fail=1; }; }

# A broker at an address (TEST-NET-1: never contacted) with a user: its address only, IPv4 only.
printf '[mqtt]\nenabled = true\nhost = "192.0.2.10"\nusername = "dev1"\n' >"$work/ip.toml"
"$rangefinder" config --mqtt-unit "$work/ip.toml" >"$work/ip.conf"
check "$work/ip.conf" "PrivateNetwork=no"
check "$work/ip.conf" "RestrictAddressFamilies=AF_UNIX AF_INET"
check "$work/ip.conf" "IPAddressAllow=192.0.2.10"
check "$work/ip.conf" "LoadCredential=mqtt-password:/etc/rangefinder/mqtt-password"
[ "$(grep -c '^IPAddressAllow=' "$work/ip.conf")" = 1 ] || { echo "check_mqtt_unit: more than the broker allowed"; fail=1; }

# A unix socket broker: no network at all.
printf '[mqtt]\nenabled = true\nsocket = "/run/mosquitto/mqtt.sock"\n' >"$work/sock.toml"
"$rangefinder" config --mqtt-unit "$work/sock.toml" >"$work/sock.conf"
if grep -Eq '^(PrivateNetwork|RestrictAddressFamilies|IPAddressAllow)=' "$work/sock.conf"; then
    echo "check_mqtt_unit: a unix socket broker must not open the network"; cat "$work/sock.conf"; fail=1
fi

# MQTT off: it says so and exits 2.
printf '[mqtt]\nenabled = false\n' >"$work/off.toml"
code=0; "$rangefinder" config --mqtt-unit "$work/off.toml" >/dev/null 2>&1 || code=$?
[ "$code" = 2 ] || { echo "check_mqtt_unit: MQTT off exited $code, not 2"; fail=1; }

# The drop-in's settings come after the unit's, as systemd reads a drop-in.
mkdir "$work/unit"
cat "$unit" "$work/ip.conf" >"$work/unit/rangefinderd.service"
systemd-analyze verify "$work/unit/rangefinderd.service" || fail=1
systemd-analyze security --offline=yes --threshold=15 "$work/unit/rangefinderd.service" | tail -1 || fail=1
[ $fail -eq 0 ] && echo "check_mqtt_unit: ok"
exit $fail
