// SPDX-License-Identifier: Apache-2.0
// Two capture threads feeding a FramePairer; pairs, losses and timeouts handed to the caller.
#include "drivers/camera/stereo_source.h"

#include <time.h>

#include "base/log/log.h"

namespace rangefinder::drivers {
namespace {

std::chrono::nanoseconds absolute(std::chrono::nanoseconds d) {
    return d < d.zero() ? -d : d;
}

} // namespace

StereoSource::StereoSource(std::unique_ptr<FrameSource> left, std::unique_ptr<FrameSource> right,
                           StereoSettings settings)
    : settings_(settings), pairer_(settings.pairing) {
    left_.source = std::move(left);
    right_.source = std::move(right);
    left_.name = left_.source->name();
    right_.name = right_.source->name();
}

StereoSource::~StereoSource() {
    stop();
}

tl::expected<void, StereoError> StereoSource::start() {
    if (running_)
        return {};
    std::optional<StereoError> failure;
    for (core::Side side : {core::Side::Left, core::Side::Right}) {
        Channel& c = channel(side);
        auto r = c.source->open();
        std::lock_guard lock(mutex_);
        c.lost = !r;
        c.error = r ? std::string() : r.error().message;
        if (!r) {
            ++c.losses;
            log::get(log::Category::Camera)
                ->warn("{} camera did not open: {}", toString(side), c.error);
            if (failure) {
                failure->side.reset();
                failure->message += "; " + c.error;
            } else {
                failure = StereoError{r.error().kind, side, c.error};
            }
        }
    }
    running_ = true;
    leftThread_ = std::jthread([this](std::stop_token st) { capture(core::Side::Left, st); });
    rightThread_ = std::jthread([this](std::stop_token st) { capture(core::Side::Right, st); });
    if (failure)
        return tl::unexpected(*failure);
    return {};
}

void StereoSource::stop() {
    if (!running_)
        return;
    leftThread_.request_stop();
    rightThread_.request_stop();
    changed_.notify_all();
    leftThread_ = {};
    rightThread_ = {};
    left_.source->close();
    right_.source->close();
    running_ = false;
}

void StereoSource::capture(core::Side side, std::stop_token stop) {
    Channel& c = channel(side);
    while (!stop.stop_requested()) {
        auto r = c.source->next(settings_.captureTimeout);
        const FrameStats stats = c.source->stats();
        std::unique_lock lock(mutex_);
        c.stats = stats;
        if (r) {
            if (r->time >= notBefore_)
                pairer_.push(side, std::move(*r));
            c.lost = false;
            c.error.clear();
        } else if (r.error().kind != FrameErrorKind::Timeout) {
            if (!c.lost)
                ++c.losses;
            c.lost = true;
            c.error = r.error().message;
        }
        changed_.notify_all();
        // A source that fails at once (not open, bad dataset) must not make this spin.
        if (!r && r.error().kind == FrameErrorKind::Failed)
            changed_.wait_for(lock, stop, settings_.captureTimeout, [] { return false; });
    }
}

std::optional<StereoError> StereoSource::lossToReport(bool all) {
    std::optional<StereoError> e;
    for (core::Side side : {core::Side::Left, core::Side::Right}) {
        Channel& c = channel(side);
        if (!c.lost || (!all && c.reported == c.losses))
            continue;
        c.reported = c.losses;
        if (e) {
            e->side.reset();
            e->message += "; " + c.error;
        } else {
            e = StereoError{FrameErrorKind::Lost, side, c.error};
        }
    }
    return e;
}

tl::expected<StereoFrame, StereoError> StereoSource::next(std::chrono::milliseconds timeout) {
    const core::Time deadline = core::monotonicNow() + timeout;
    std::unique_lock lock(mutex_);
    if (!running_)
        return tl::unexpected(
            StereoError{FrameErrorKind::Failed, std::nullopt, "stereo source not started"});
    for (;;) {
        if (auto pair = pairer_.pop()) {
            ++counts_.pairs;
            counts_.largestSkew = std::max(counts_.largestSkew, absolute(pair->skew));
            return std::move(*pair);
        }
        if (auto loss = lossToReport(false))
            return tl::unexpected(*loss);
        if (changed_.wait_for(lock, deadline - core::monotonicNow()) == std::cv_status::timeout)
            break;
    }
    if (auto pair = pairer_.pop()) {
        ++counts_.pairs;
        return std::move(*pair);
    }
    if (auto loss = lossToReport(true))
        return tl::unexpected(*loss);
    const bool leftSilent = pairer_.queued(core::Side::Left) == 0;
    const bool rightSilent = pairer_.queued(core::Side::Right) == 0;
    std::optional<core::Side> side;
    if (leftSilent != rightSilent)
        side = leftSilent ? core::Side::Left : core::Side::Right;
    // pop() leaves at most one side with frames.
    const std::string what = leftSilent && rightSilent ? "no frame from either camera"
                             : leftSilent ? "no frame from the left camera (" + left_.name + ")"
                                          : "no frame from the right camera (" + right_.name + ")";
    return tl::unexpected(StereoError{FrameErrorKind::Timeout, side, what});
}

void StereoSource::discard() {
    std::lock_guard lock(mutex_);
    pairer_.clear();
    notBefore_ = core::monotonicNow();
}

bool StereoSource::lost(core::Side side) const {
    std::lock_guard lock(mutex_);
    return channel(side).lost;
}

std::string StereoSource::name(core::Side side) const {
    return channel(side).name;
}

StereoStats StereoSource::stats() const {
    std::lock_guard lock(mutex_);
    StereoStats s = counts_;
    s.left = left_.stats;
    s.right = right_.stats;
    s.unpaired = pairer_.unpaired();
    return s;
}

} // namespace rangefinder::drivers
