// SPDX-License-Identifier: Apache-2.0
// Sleeper: how the LCD driver waits out the controller's timings (real, or a recording fake).
#pragma once

#include <chrono>

namespace rangefinder::drivers {

class Sleeper {
public:
    virtual ~Sleeper() = default;
    virtual void sleepFor(std::chrono::nanoseconds duration) = 0;

    // Sleeps for real (the whole duration, through signals).
    static Sleeper& real();
};

} // namespace rangefinder::drivers
