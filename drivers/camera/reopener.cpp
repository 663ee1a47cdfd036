// SPDX-License-Identifier: Apache-2.0
// The retry timing of lost cameras.
#include "drivers/camera/reopener.h"

#include <thread>

#include "base/log/log.h"

namespace rangefinder::drivers {

bool Reopener::opened() {
    state_ = State::Streaming;
    lastError_.clear();
    return std::exchange(recovering_, false);
}

void Reopener::lost(std::string message) {
    state_ = State::Lost;
    recovering_ = true;
    lastError_ = std::move(message);
    lastAttempt_ = core::monotonicNow();
}

void Reopener::closed() {
    state_ = State::Closed;
    recovering_ = false;
}

std::optional<FrameError>
Reopener::ready(core::Time deadline, const std::string& name,
                const std::function<tl::expected<void, FrameError>()>& reopen) {
    if (state_ == State::Streaming)
        return std::nullopt;
    if (state_ == State::Closed)
        return FrameError{FrameErrorKind::Failed, name + ": not open (call open() first)"};
    const auto due = lastAttempt_ + interval_;
    if (due > deadline) {
        std::this_thread::sleep_for(deadline - core::monotonicNow());
        return FrameError{FrameErrorKind::Lost, lastError_};
    }
    std::this_thread::sleep_for(due - core::monotonicNow());
    const std::string previous = lastError_;
    if (auto r = reopen(); !r) {
        // Each new reason once (a camera unplugged for an hour is one line, not thousands),
        // so a reopen that fails differently, e.g. at VIDIOC_STREAMON, is not silent.
        if (r.error().message != previous)
            log::get(log::Category::Camera)
                ->warn("{}: reopening failed: {}; retrying every {} ms", name, r.error().message,
                       interval_.count());
        return FrameError{FrameErrorKind::Lost, r.error().message};
    }
    return std::nullopt;
}

} // namespace rangefinder::drivers
