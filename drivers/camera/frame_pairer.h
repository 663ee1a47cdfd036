// SPDX-License-Identifier: Apache-2.0
// FramePairer: matches left and right frames by timestamp into stereo pairs (no threads, no I/O).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "base/core/side.h"
#include "drivers/camera/frame_source.h"

namespace rangefinder::drivers {

struct StereoFrame {
    Frame left;
    Frame right;
    std::chrono::nanoseconds skew{}; // left.time - right.time
};

struct PairerSettings {
    // The largest |left.time - right.time| of a pair. Unset: half the frame period, the
    // period measured from the frames' timestamps (nominalFps until there are two frames).
    std::optional<std::chrono::nanoseconds> maxSkew;
    double nominalFps = 30;
    std::size_t depth = 4; // frames kept per side; older ones are dropped
};

class FramePairer {
public:
    explicit FramePairer(PairerSettings settings = {});

    // Frames of one side must come in capture order.
    void push(core::Side side, Frame frame);

    // The oldest pair within the tolerance, if any. A frame that can no longer be paired
    // (every frame of the other side is too late for it, or a closer one follows it) is
    // dropped and counted in unpaired().
    std::optional<StereoFrame> pop();

    void clear();
    std::chrono::nanoseconds tolerance() const;
    std::size_t queued(core::Side side) const { return queue(side).size(); }
    std::uint64_t unpaired() const { return unpaired_; }

private:
    struct Track {
        std::deque<Frame> frames;
        std::optional<std::chrono::nanoseconds> lastTime;
        std::chrono::nanoseconds period{}; // smoothed frame interval; 0 until measured
    };
    std::deque<Frame>& queue(core::Side side) { return track(side).frames; }
    const std::deque<Frame>& queue(core::Side side) const {
        return side == core::Side::Left ? left_.frames : right_.frames;
    }
    Track& track(core::Side side) { return side == core::Side::Left ? left_ : right_; }
    void dropFront(core::Side side);

    PairerSettings settings_;
    Track left_, right_;
    std::uint64_t unpaired_ = 0;
};

} // namespace rangefinder::drivers
