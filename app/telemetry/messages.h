// SPDX-License-Identifier: Apache-2.0
// What the device publishes: the topics, a reading's payload and Home Assistant's discovery.
#pragma once

#include <string>
#include <string_view>

#include "app/history/history_record.h"
#include "app/telemetry/settings.h"

namespace rangefinder::telemetry {

inline constexpr std::string_view kOnline = "online";
inline constexpr std::string_view kOffline = "offline";

struct Topics {
    std::string reading;   // <prefix>/<device>/reading, QoS 1
    std::string status;    // <prefix>/<device>/status, retained online/offline (the will)
    std::string discovery; // <discovery prefix>/sensor/<device>_distance/config, retained
};

Topics topicsFor(const MqttSettings& settings, const std::string& device);

// The history row as `rangefinder history --json` has it (without its sent state), after
// "device" and "uid" ("<device>:<id>"), the stable id a consumer drops duplicates by.
std::string readingPayload(const history::HistoryEntry& entry, const std::string& device);

// The retained config that makes the device appear in Home Assistant as a distance sensor.
std::string discoveryPayload(const Topics& topics, const std::string& device,
                             std::string_view version);

} // namespace rangefinder::telemetry
