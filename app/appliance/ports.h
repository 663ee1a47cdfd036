// SPDX-License-Identifier: Apache-2.0
// What the appliance drives and reports to: interfaces the daemon implements, tests fake.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <tl/expected.hpp>

#include "app/ranging/reading.h"
#include "ui/screens.h"

namespace rangefinder::appliance {

using Time = std::chrono::nanoseconds; // CLOCK_MONOTONIC

enum class Side { Left, Right };

// Both frames of a pair, kept only when readings are recorded.
struct StereoFrames {
    cv::Mat left, right; // BGR
};

// One stereo pair as the camera thread hands it over, already through the vision stage.
struct Sample {
    ranging::PairReading pair;
    Time time{0}; // capture time of the pair
    Time skew{0}; // |left - right| capture times
    std::shared_ptr<const StereoFrames> frames;
};

// A finished reading: what is stored, logged and shown.
struct Completed {
    ranging::Reading reading;
    std::vector<Sample> samples; // the pairs it was made of, oldest first
    Time pressedAt{0};           // the trigger edge (or the frame, in continuous mode)
    Time shownAt{0};             // when the result went to the display
    bool continuous = false;
    std::string method; // the distance model's name
};

enum class SaveFailure { DiskFull, Other };

struct SaveError {
    SaveFailure kind = SaveFailure::Other;
    std::string message;
};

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
    virtual tl::expected<std::int64_t, SaveError> save(const Completed& reading) = 0;
};

class Recorder {
public:
    virtual ~Recorder() = default;
    // Saves the frames of a reading as a dataset; where, or why not.
    virtual tl::expected<std::string, std::string> record(const Completed& reading) = 0;
};

class Power {
public:
    virtual ~Power() = default;
    virtual void powerOff() = 0;
};

class Observer {
public:
    virtual ~Observer() = default;
    virtual void reading(const Completed& /*reading*/, const tl::expected<std::int64_t, SaveError>&
                         /*saved*/) {}
    virtual void status(const std::string& /*text*/) {} // for sd_notify STATUS=
};

struct Ports {
    std::function<Time()> clock; // monotonic now
    Cameras& cameras;
    Screen& screen;
    Store& store;
    Recorder* recorder = nullptr; // only when recording
    Power& power;
    Observer& observer;
};

} // namespace rangefinder::appliance
