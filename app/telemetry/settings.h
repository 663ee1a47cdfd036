// SPDX-License-Identifier: Apache-2.0
// The [mqtt] settings: which broker, who the device is there, TLS, topics and the drain rate.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

namespace rangefinder::telemetry {

struct MqttSettings {
    bool enabled = false;
    std::string host;     // name or address of the broker; empty with `socket` set
    int port = 1883;      // 8883 is the usual TLS port
    std::string socket;   // a unix socket of a broker on this machine, instead of host/port
    std::string device;   // the topic's <device>; empty: derived from /etc/machine-id
    std::string clientId; // empty: the device
    std::string username;
    // The password is never in the settings: this file, else the systemd credential
    // "mqtt-password" ($CREDENTIALS_DIRECTORY/mqtt-password, LoadCredential=).
    std::string passwordFile;
    std::string caFile;   // TLS with this CA (PEM); empty: no TLS
    std::string certFile; // optional client certificate (PEM), with keyFile
    std::string keyFile;
    std::chrono::seconds keepAlive{60};
    std::string topicPrefix = "rangefinder";
    bool discovery = true; // Home Assistant MQTT discovery
    std::string discoveryPrefix = "homeassistant";
    int rate = 20;                    // readings per second at most while a backlog drains
    int inFlight = 20;                // QoS 1 messages sent and not yet acknowledged, at most
    std::chrono::seconds retryMin{1}; // reconnect backoff: the first wait, doubled up to max
    std::chrono::seconds retryMax{60};
    std::chrono::seconds connectTimeout{10}; // no CONNACK by then: drop it and retry
};

// Why a device name or topic prefix cannot be used in a topic, or empty when it can:
// a device is 1-64 of A-Z a-z 0-9 _ -; a prefix has no wildcards, no empty level.
std::string badDevice(std::string_view device);
std::string badPrefix(std::string_view prefix);

} // namespace rangefinder::telemetry
