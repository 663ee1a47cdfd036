// SPDX-License-Identifier: Apache-2.0
// A history row as JSON: what `rangefinder history --json` prints and MQTT publishes.
#pragma once

#include <nlohmann/json.hpp>

#include "app/history/history_record.h"

namespace rangefinder::history {

// {"id","time","unix_ms","status","distance_cm","stddev_cm","stderr_cm","pairs","measured",
//  "left":{"area","cx","cy"},"right":{...},"model","latency_ms","skew_ms","config_sha256"};
// a missing number is null. Not whether it was sent: that changes, the row does not.
nlohmann::ordered_json entryJson(const HistoryEntry& entry);

} // namespace rangefinder::history
