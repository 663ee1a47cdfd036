// SPDX-License-Identifier: Apache-2.0
// The real Sleeper: std::this_thread::sleep_for, which resumes after a signal.
#include "drivers/lcd/sleeper.h"

#include <thread>

namespace rangefinder::drivers {
namespace {

class RealSleeper final : public Sleeper {
public:
    void sleepFor(std::chrono::nanoseconds duration) override {
        std::this_thread::sleep_for(duration);
    }
};

} // namespace

Sleeper& Sleeper::real() {
    static RealSleeper sleeper;
    return sleeper;
}

} // namespace rangefinder::drivers
