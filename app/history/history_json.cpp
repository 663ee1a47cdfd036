// SPDX-License-Identifier: Apache-2.0
// The JSON of one history row.
#include "app/history/history_json.h"

namespace rangefinder::history {
namespace {

using Json = nlohmann::ordered_json;

Json optionalJson(const std::optional<double>& x) {
    return x ? Json(*x) : Json(nullptr);
}

Json sideJson(const SideRecord& side) {
    Json j;
    j["area"] = optionalJson(side.area);
    j["cx"] = optionalJson(side.cx);
    j["cy"] = optionalJson(side.cy);
    j["distance_cm"] = optionalJson(side.distanceCm);
    return j;
}

} // namespace

nlohmann::ordered_json entryJson(const HistoryEntry& e) {
    const HistoryRecord& r = e.record;
    Json j;
    j["id"] = e.id;
    j["time"] = e.timeUtc;
    j["unix_ms"] = r.unixMs;
    j["status"] = r.status;
    j["distance_cm"] = optionalJson(r.distanceCm);
    j["stddev_cm"] = optionalJson(r.stddevCm);
    j["stderr_cm"] = optionalJson(r.stderrCm);
    j["pairs"] = r.pairs;
    j["measured"] = r.measured;
    j["left"] = sideJson(r.left);
    j["right"] = sideJson(r.right);
    j["model"] = r.model;
    j["dropped"] = r.dropped;
    j["tilt_deg"] = optionalJson(r.tiltDeg);
    j["latency_ms"] = optionalJson(r.latencyMs);
    j["skew_ms"] = optionalJson(r.skewMs);
    j["config_sha256"] = e.configSha256;
    return j;
}

} // namespace rangefinder::history
