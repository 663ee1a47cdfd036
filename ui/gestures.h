// SPDX-License-Identifier: Apache-2.0
// What a press of the trigger means: short, long (>= 1 s) or very long (>= 5 s).
#pragma once

#include <chrono>
#include <optional>

#include "base/core/clock.h"

namespace rangefinder::ui {

enum class Gesture {
    Short,    // released before the long threshold: take a reading
    Long,     // released after it: toggle continuous mode
    VeryLong, // held past the shutdown threshold: reported while still held
};

struct GestureSettings {
    std::chrono::milliseconds longPress{1000};
    std::chrono::milliseconds veryLongPress{5000};
};

// Turns debounced edges (with their monotonic times) into gestures. A very long press is
// reported by tick() as soon as it is reached, so the device can say "powering off" while
// the user still holds the button; its release is then ignored.
class GestureRecognizer {
public:
    explicit GestureRecognizer(GestureSettings settings = {}) : settings_(settings) {}

    std::optional<Gesture> pressed(core::Time at);
    std::optional<Gesture> released(core::Time at);
    std::optional<Gesture> tick(core::Time now);

    bool held() const { return pressedAt_.has_value(); }
    // When tick() next has something to say (the very-long threshold), if held.
    std::optional<core::Time> deadline() const;
    // How long the button has been held at `now` (0 when not held).
    core::Time heldFor(core::Time now) const;

private:
    GestureSettings settings_;
    std::optional<core::Time> pressedAt_;
    bool veryLongFired_ = false;
};

} // namespace rangefinder::ui
