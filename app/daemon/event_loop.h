// SPDX-License-Identifier: Apache-2.0
// A small RAII wrapper over sd-event: descriptors, timers and signals as callbacks.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <tl/expected.hpp>

#include "base/core/clock.h"

struct sd_event;
struct sd_event_source;

namespace rangefinder::daemon {

// Every time is core::Time (CLOCK_MONOTONIC), the clock sd-event's timers run on here.
class EventLoop {
public:
    EventLoop();
    ~EventLoop();
    EventLoop(const EventLoop&) = delete;
    EventLoop& operator=(const EventLoop&) = delete;

    // Calls `ready` whenever `fd` is readable (or has an error or hangup).
    [[nodiscard]] tl::expected<void, std::string> watch(int fd, std::function<void()> ready);
    // Calls `due` once at `when`. One timer per name: calling again (also from `due`)
    // re-arms it with the new time and callback.
    [[nodiscard]] tl::expected<void, std::string> at(const std::string& name, core::Time when,
                                                     std::function<void()> due);
    // Calls `due` every `interval`, the first time one interval from now; the next call is
    // due one interval after the previous one started. cancel() or at() ends it.
    [[nodiscard]] tl::expected<void, std::string>
    every(const std::string& name, core::Time interval, std::function<void()> due);
    void cancel(const std::string& name);
    // Blocks SIGTERM and SIGINT and ends the loop with `code` when one arrives.
    [[nodiscard]] tl::expected<void, std::string> exitOnSignals(int code);

    int run();           // until exit(); returns the exit code
    void exit(int code); // from a callback

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace rangefinder::daemon
