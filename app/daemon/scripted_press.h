// SPDX-License-Identifier: Apache-2.0
// Presses from a timer instead of a finger: the unattended demo's one press and the soak's
// press every N ms. Drivers of a Daemon from outside, not part of its own wiring.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include <tl/expected.hpp>

#include "app/daemon/daemon.h"

namespace rangefinder::daemon {

// Presses once the ring holds a reading's pairs, prints the result screen (unless the
// terminal LCD drew it already) and ends the loop: result() 0, or 1 when no result came
// within 30 s.
class PressOnce {
public:
    explicit PressOnce(Daemon& daemon) : daemon_(daemon) {}
    [[nodiscard]] tl::expected<void, std::string> start();
    int result() const { return result_; }

private:
    void step();

    Daemon& daemon_;
    core::Time aimed_{0}, giveUp_{0};
    std::optional<core::Time> readySince_;
    bool pressed_ = false;
    int result_ = 1;
};

// A press every `every` while the appliance is ready or showing (soak and power-cut tests).
class Soak {
public:
    Soak(Daemon& daemon, std::chrono::milliseconds every) : daemon_(daemon), every_(every) {}
    [[nodiscard]] tl::expected<void, std::string> start();

private:
    Daemon& daemon_;
    std::chrono::milliseconds every_;
};

} // namespace rangefinder::daemon
