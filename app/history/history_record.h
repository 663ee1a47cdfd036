// SPDX-License-Identifier: Apache-2.0
// One stored reading as the history keeps it: plain values, no vision or ranging types.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace rangefinder::history {

// One camera's target over the measured pairs of a reading (means); empty without a blob.
struct SideRecord {
    std::optional<double> area; // px
    std::optional<double> cx, cy;
    // The camera's own distance (its area alone through the model), mean over the pairs; kept
    // for an inconsistent reading too, which has no distance of its own.
    std::optional<double> distanceCm;
};

// What the daemon hands the store for one reading. Non-finite numbers are stored as NULL.
struct HistoryRecord {
    std::int64_t unixMs = 0; // wall-clock time of the reading, ms since the epoch (UTC)
    std::string status;      // the contract's status word: ok, no_target, ...
    std::optional<double> distanceCm;
    std::optional<double> stddevCm; // sample standard deviation s of the per-pair distances
    std::optional<double> stderrCm; // s / sqrt(n)
    std::int64_t pairs = 0;         // pairs looked at
    std::int64_t measured = 0;      // pairs that gave a distance
    SideRecord left, right;
    std::string model;               // the model or method name, e.g. "area_cubic"
    std::string dropped;             // methods the agreeing majority left out, joined by '+'
    std::optional<double> tiltDeg;   // the disc's tilt, mean over the pairs, when the model sees it
    std::optional<double> latencyMs; // press -> result
    std::optional<double> skewMs;    // time between the two frames of a pair
    std::string config;              // the config text that produced it (stored once per text)
};

// A reading read back: its id, its time as text and its config's key.
struct HistoryEntry {
    std::int64_t id = 0;
    std::string timeUtc;      // 2026-12-14T10:00:00.123Z
    std::string configSha256; // lowercase hex
    HistoryRecord record;
    // When the broker acknowledged it (MQTT PUBACK), ms since the epoch; nullopt: not sent.
    std::optional<std::int64_t> publishedUnixMs;
};

} // namespace rangefinder::history
