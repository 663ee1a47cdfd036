// SPDX-License-Identifier: Apache-2.0
// Reopener: the "a lost source reopens itself" part of the FrameSource contract, for the backends.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "drivers/camera/frame_source.h"

namespace rangefinder::drivers {

class Reopener {
public:
    explicit Reopener(std::chrono::milliseconds interval) : interval_(interval) {}

    bool streaming() const { return state_ == State::Streaming; }

    // open() succeeded. True when that ended a loss (or a failed open): a reopen to count.
    bool opened();
    // open() failed or the stream broke: lost until a reopen succeeds.
    void lost(std::string message);
    // close() was called: next() says "not open" instead of retrying.
    void closed();

    // The start of next(): nullopt when streaming. While lost, waits for the next retry (at
    // most one per interval) and calls `reopen`; when that is not due within the deadline it
    // sleeps the timeout out, so a caller looping on next() does not spin. Otherwise the
    // error next() returns: Lost (with the last reason) or Failed when closed. A failed
    // retry is logged (Camera, warning) when its reason differs from the one before.
    std::optional<FrameError> ready(core::Time deadline, const std::string& name,
                                    const std::function<tl::expected<void, FrameError>()>& reopen);

private:
    enum class State { Closed, Streaming, Lost };
    std::chrono::milliseconds interval_;
    State state_ = State::Closed;
    bool recovering_ = false;
    std::string lastError_;
    core::Time lastAttempt_{};
};

} // namespace rangefinder::drivers
