// SPDX-License-Identifier: Apache-2.0
// StereoSource: the left and right cameras streaming continuously, handed out as timed pairs.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>

#include "base/core/side.h"
#include "drivers/camera/frame_pairer.h"
#include "drivers/camera/frame_source.h"

namespace rangefinder::drivers {

struct StereoSettings {
    PairerSettings pairing;
    // How long each capture thread waits in its source's next() before looking at stop.
    std::chrono::milliseconds captureTimeout{200};
};

struct StereoError {
    FrameErrorKind kind = FrameErrorKind::Failed;
    std::optional<core::Side> side; // the camera concerned; empty when it is both
    std::string message;
};

struct StereoStats {
    FrameStats left, right;
    std::uint64_t pairs = 0;                // handed out by next()
    std::uint64_t unpaired = 0;             // frames dropped without a partner
    std::chrono::nanoseconds largestSkew{}; // largest |skew| of a pair handed out
};

// Each camera gets a capture thread that keeps calling its source's next(), so both keep
// streaming between presses (no stale driver buffers, a lost camera reopens by itself),
// and feeds a FramePairer that holds a few frames per side. The sources are used only by
// their threads between start() and stop().
class StereoSource {
public:
    StereoSource(std::unique_ptr<FrameSource> left, std::unique_ptr<FrameSource> right,
                 StereoSettings settings = {});
    ~StereoSource();
    StereoSource(const StereoSource&) = delete;
    StereoSource& operator=(const StereoSource&) = delete;

    // Opens both sources and starts the capture threads. The threads run even when a source
    // failed to open: that side is then lost and retried like a lost camera. The error
    // names the side(s) that did not open.
    [[nodiscard]] tl::expected<void, StereoError> start();
    // Stops the threads and closes both sources.
    void stop();
    bool running() const { return running_; }

    // The next pair, waiting up to `timeout`. A side that becomes lost is reported (Lost,
    // with the side) at once; while it stays lost, next() waits out its timeout and says Lost
    // again, so a caller looping on next() does not spin. Timeout names the silent side.
    [[nodiscard]] tl::expected<StereoFrame, StereoError> next(std::chrono::milliseconds timeout);

    // Drops every queued frame and any frame captured before now: the next pair is one taken
    // after this call (the press that asked for it).
    void discard();

    bool lost(core::Side side) const;
    std::string name(core::Side side) const;
    StereoStats stats() const;

private:
    struct Channel {
        std::unique_ptr<FrameSource> source;
        std::string name;
        bool lost = false;
        std::string error;
        std::uint64_t losses = 0;   // times it became lost
        std::uint64_t reported = 0; // losses next() has reported
        FrameStats stats;
    };
    Channel& channel(core::Side side) { return side == core::Side::Left ? left_ : right_; }
    const Channel& channel(core::Side side) const {
        return side == core::Side::Left ? left_ : right_;
    }
    void capture(core::Side side, std::stop_token stop);
    std::optional<StereoError> lossToReport(bool all);

    StereoSettings settings_;
    mutable std::mutex mutex_;
    std::condition_variable_any changed_;
    Channel left_, right_;
    FramePairer pairer_;
    std::chrono::nanoseconds notBefore_{};
    StereoStats counts_;
    bool running_ = false;
    std::jthread leftThread_, rightThread_; // last: they stop before the rest is destroyed
};

} // namespace rangefinder::drivers
