// SPDX-License-Identifier: Apache-2.0
// A small RAII wrapper over sd-event: descriptors, one-shot timers and signals as callbacks.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include <tl/expected.hpp>

struct sd_event;
struct sd_event_source;

namespace rangefinder::daemon {

using Time = std::chrono::nanoseconds; // CLOCK_MONOTONIC

Time monotonicNow();

class EventLoop {
public:
    class Source; // kept alive by the loop; destroyed with it

    EventLoop();
    ~EventLoop();
    EventLoop(const EventLoop&) = delete;
    EventLoop& operator=(const EventLoop&) = delete;

    // Calls `ready` whenever `fd` is readable (or has an error or hangup).
    tl::expected<void, std::string> watch(int fd, std::function<void()> ready);
    // Calls `due` at `at` (monotonic); calling again re-arms it. One timer per name.
    tl::expected<void, std::string> at(const std::string& name, Time when,
                                       std::function<void()> due);
    void cancel(const std::string& name);
    // Blocks SIGTERM and SIGINT and ends the loop with `code` when one arrives.
    tl::expected<void, std::string> exitOnSignals(int code);

    int run();           // until exit(); returns the exit code
    void exit(int code); // from a callback

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace rangefinder::daemon
