// SPDX-License-Identifier: Apache-2.0
// The one clock of rangefinder: CLOCK_MONOTONIC, as the kernel stamps frames and GPIO edges.
#pragma once

#include <chrono>

namespace rangefinder::core {

// A moment on CLOCK_MONOTONIC, as the time since its epoch (boot). V4L2 buffer timestamps,
// GPIO edge events, sd-event timers and every deadline of the appliance are on this clock, so
// they can be compared and subtracted with one another.
using Time = std::chrono::nanoseconds;

// CLOCK_MONOTONIC now.
Time monotonicNow();

// A span of time in milliseconds, with the fraction (what logs, the journal and the history show).
inline double inMilliseconds(Time t) {
    return std::chrono::duration<double, std::milli>(t).count();
}

} // namespace rangefinder::core
