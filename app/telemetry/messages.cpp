// SPDX-License-Identifier: Apache-2.0
// Topic names and the JSON payloads.
#include "app/telemetry/messages.h"

#include "app/history/history_json.h"

namespace rangefinder::telemetry {
namespace {

using Json = nlohmann::ordered_json;

} // namespace

Topics topicsFor(const MqttSettings& s, const std::string& device) {
    const std::string base = s.topicPrefix + "/" + device + "/";
    return {base + "reading", base + "status",
            s.discoveryPrefix + "/sensor/" + device + "_distance/config"};
}

std::string readingPayload(const history::HistoryEntry& entry, const std::string& device) {
    Json j;
    j["device"] = device;
    j["uid"] = device + ":" + std::to_string(entry.id);
    j.update(history::entryJson(entry));
    return j.dump();
}

std::string discoveryPayload(const Topics& topics, const std::string& device,
                             std::string_view version) {
    Json j;
    j["name"] = "Distance";
    j["unique_id"] = device + "_distance";
    j["object_id"] = device + "_distance";
    j["state_topic"] = topics.reading;
    // A reading without a distance (no target) has null: Home Assistant shows "unknown".
    j["value_template"] = "{{ value_json.distance_cm }}";
    j["json_attributes_topic"] = topics.reading;
    j["device_class"] = "distance";
    j["unit_of_measurement"] = "cm";
    j["state_class"] = "measurement";
    j["suggested_display_precision"] = 1;
    j["availability_topic"] = topics.status;
    j["payload_available"] = kOnline;
    j["payload_not_available"] = kOffline;
    j["device"] = {{"identifiers", Json::array({device})},
                   {"name", "rangefinder " + device},
                   {"manufacturer", "rangefinder"},
                   {"model", "handheld stereo rangefinder"},
                   {"sw_version", version}};
    return j.dump();
}

} // namespace rangefinder::telemetry
