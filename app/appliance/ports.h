// SPDX-License-Identifier: Apache-2.0
// What the appliance drives and reports to: interfaces the daemon implements, tests fake.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <tl/expected.hpp>

#include "app/ranging/reading.h"
#include "base/core/clock.h"
#include "base/core/side.h"
#include "ui/screens.h"

namespace rangefinder::appliance {

// Both frames of a pair, kept only when readings are recorded.
struct StereoFrames {
    cv::Mat left, right; // BGR
};

// One stereo pair as the camera thread hands it over, already through the vision stage.
struct Sample {
    ranging::PairReading pair;
    core::Time time{0}; // capture time of the pair
    core::Time skew{0}; // |left - right| capture times
    std::shared_ptr<const StereoFrames> frames;
};

// What a reading was taken for, which decides whether it is stored.
enum class ReadingKind {
    Press,  // a press measured it: stored, shown with its tick
    Freeze, // a press in continuous mode froze the live reading: stored
    Live,   // continuous mode's refresh: shown, not stored
};

// A finished reading: what is stored, logged and shown.
struct Completed {
    ranging::Reading reading;
    std::vector<Sample> samples; // the pairs it was made of, oldest first
    core::Time pressedAt{0};     // the trigger edge (or the frame, in continuous mode)
    core::Time resultAt{0};      // when the reading was made from its pairs
    core::Time shownAt{0};       // when the result went to the display
    ReadingKind kind = ReadingKind::Press;
    std::string method; // the distance model's name

    bool continuous() const { return kind != ReadingKind::Press; }
    // Press -> result: the history's latency_ms (taken before the reading is committed).
    core::Time pressToResult() const { return resultAt - pressedAt; }
    // Press -> LCD: the journal's RANGEFINDER_LATENCY_MS (the result is on the display).
    core::Time pressToScreen() const { return shownAt - pressedAt; }
    // The largest |left - right| capture time of its pairs; nullopt without pairs.
    std::optional<core::Time> largestSkew() const {
        std::optional<core::Time> largest;
        for (const Sample& s : samples)
            largest = std::max(largest.value_or(s.skew), s.skew);
        return largest;
    }
};

enum class SaveFailure { DiskFull, Other };

struct SaveError {
    SaveFailure kind = SaveFailure::Other;
    std::string message;
};

// The history row's id, or why the reading was not saved.
using Saved = tl::expected<std::int64_t, SaveError>;

class Cameras {
public:
    virtual ~Cameras() = default;
    virtual void start() = 0; // begin streaming (samples follow)
    virtual void stop() = 0;  // stop streaming to save the battery
};

class Screen {
public:
    virtual ~Screen() = default;
    virtual void show(const ui::Lines& lines) = 0; // errors are the adapter's to log
};

class Store {
public:
    virtual ~Store() = default;
    // Commits the reading durably and returns the id of its history row. A reading it
    // cannot save (disk full) it keeps and saves later, before newer ones.
    [[nodiscard]] virtual Saved save(const Completed& reading) = 0;
};

class Recorder {
public:
    virtual ~Recorder() = default;
    // Saves the frames of a reading as a dataset; where, or why not.
    [[nodiscard]] virtual tl::expected<std::string, std::string>
    record(const Completed& reading) = 0;
};

class Power {
public:
    virtual ~Power() = default;
    virtual void powerOff() = 0;
};

class Observer {
public:
    virtual ~Observer() = default;
    virtual void reading(const Completed& /*reading*/, const Saved& /*saved*/) {}
    virtual void status(const std::string& /*text*/) {} // for sd_notify STATUS=
};

struct Ports {
    std::function<core::Time()> clock; // monotonic now
    Cameras& cameras;
    Screen& screen;
    Store& store;
    Recorder* recorder = nullptr; // only when recording
    Power& power;
    Observer& observer;
};

} // namespace rangefinder::appliance
