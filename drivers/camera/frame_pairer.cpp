// SPDX-License-Identifier: Apache-2.0
// Timestamp pairing of stereo frames, with the tolerance from the measured frame period.
#include "drivers/camera/frame_pairer.h"

#include <algorithm>
#include <cmath>

namespace rangefinder::drivers {
namespace {

constexpr auto kZero = std::chrono::nanoseconds::zero();

std::chrono::nanoseconds absolute(std::chrono::nanoseconds d) {
    return d < kZero ? -d : d;
}

} // namespace

FramePairer::FramePairer(PairerSettings settings) : settings_(settings) {
    settings_.depth = std::max<std::size_t>(1, settings_.depth);
}

void FramePairer::push(core::Side side, Frame frame) {
    Track& t = track(side);
    if (t.lastTime) {
        const auto interval = frame.time - *t.lastTime;
        // A smoothed interval; gaps of a second or more (a reopen) say nothing of the rate.
        if (interval > kZero && interval < std::chrono::seconds(1))
            t.period = t.period == kZero ? interval : (t.period * 7 + interval) / 8;
    }
    t.lastTime = frame.time;
    t.frames.push_back(std::move(frame));
    while (t.frames.size() > settings_.depth)
        dropFront(side);
}

std::chrono::nanoseconds FramePairer::tolerance() const {
    if (settings_.maxSkew)
        return *settings_.maxSkew;
    // Dropped frames lengthen the measured interval, never shorten it: the smaller is right.
    std::chrono::nanoseconds period{};
    for (const Track* t : {&left_, &right_})
        if (t->period > kZero && (period == kZero || t->period < period))
            period = t->period;
    if (period == kZero)
        period = std::chrono::nanoseconds(
            static_cast<std::int64_t>(std::llround(1e9 / std::max(1.0, settings_.nominalFps))));
    return period / 2;
}

void FramePairer::dropFront(core::Side side) {
    queue(side).pop_front();
    ++unpaired_;
}

std::optional<StereoFrame> FramePairer::pop() {
    const auto tol = tolerance();
    auto& l = left_.frames;
    auto& r = right_.frames;
    while (!l.empty() && !r.empty()) {
        const auto dt = l.front().time - r.front().time;
        if (absolute(dt) > tol) {
            // The earlier frame is too old for the other side's oldest frame, and so for
            // every later one.
            dropFront(dt < kZero ? core::Side::Left : core::Side::Right);
            continue;
        }
        // Within tolerance; but the earlier side's next frame may be closer still.
        if (dt < kZero && l.size() > 1 && absolute(l[1].time - r.front().time) < absolute(dt)) {
            dropFront(core::Side::Left);
            continue;
        }
        if (dt > kZero && r.size() > 1 && absolute(l.front().time - r[1].time) < absolute(dt)) {
            dropFront(core::Side::Right);
            continue;
        }
        StereoFrame pair{std::move(l.front()), std::move(r.front()), dt};
        l.pop_front();
        r.pop_front();
        return pair;
    }
    return std::nullopt;
}

void FramePairer::clear() {
    left_.frames.clear();
    right_.frames.clear();
}

} // namespace rangefinder::drivers
