// SPDX-License-Identifier: Apache-2.0
// A plausible stored reading for the history and `rangefinder history` tests.
#pragma once

#include <string>

#include "app/history/history_record.h"

namespace rangefinder::history::test {

inline constexpr const char* kSampleConfig = "[ranging]\nbaseline_mm = 80\n";

inline HistoryRecord sampleRecord(std::int64_t unixMs, double distanceCm = 32.58,
                                  std::string config = kSampleConfig) {
    HistoryRecord r;
    r.unixMs = unixMs;
    r.status = "ok";
    r.distanceCm = distanceCm;
    r.stddevCm = 0.4;
    r.stderrCm = 0.125;
    r.pairs = 10;
    r.measured = 9;
    r.left = {13466.0, 320.5, 240.25, std::nullopt};
    r.right = {13380.5, 301.0, 241.0, std::nullopt};
    r.model = "area_cubic";
    r.latencyMs = 42.5;
    r.skewMs = 3.25;
    r.config = std::move(config);
    return r;
}

} // namespace rangefinder::history::test
