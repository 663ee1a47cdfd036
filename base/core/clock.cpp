// SPDX-License-Identifier: Apache-2.0
// CLOCK_MONOTONIC through clock_gettime.
#include "base/core/clock.h"

#include <ctime>

namespace rangefinder::core {

Time monotonicNow() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
}

} // namespace rangefinder::core
