// SPDX-License-Identifier: Apache-2.0
// Poller and DeadlineTimer: how a Button with several descriptors offers one fd to the event loop.
#pragma once

#include <chrono>
#include <string>

#include <tl/expected.hpp>

#include "drivers/sys/device_error.h"
#include "drivers/sys/unique_fd.h"

namespace rangefinder::drivers {

// An epoll set (level-triggered, input only): its fd is readable while any member is.
class Poller {
public:
    tl::expected<void, DeviceError> open();
    tl::expected<void, DeviceError> add(int fd);
    void remove(int fd);
    int fd() const { return epoll_.get(); }

private:
    UniqueFd epoll_;
};

// A CLOCK_MONOTONIC timerfd armed at an absolute time; readable once that time has passed.
class DeadlineTimer {
public:
    tl::expected<void, DeviceError> open();
    void armAt(std::chrono::nanoseconds when);
    void disarm();
    // Clears an expiry so the fd stops being readable.
    void consume();
    int fd() const { return timer_.get(); }

private:
    UniqueFd timer_;
};

} // namespace rangefinder::drivers
