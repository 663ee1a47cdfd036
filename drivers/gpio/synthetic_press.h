// SPDX-License-Identifier: Apache-2.0
// SyntheticPress: the Pressed/Released pair a stand-in button (keyboard, socket) reports.
#pragma once

#include <array>
#include <chrono>

#include "drivers/gpio/button.h"

namespace rangefinder::drivers {

enum class PressKind { Short, Long };

// How long a synthetic press lasts: a tap, and one long enough for the ui's long press
// (>= 1 s) but short of a very long one.
inline constexpr std::chrono::milliseconds kShortPressDuration{100};
inline constexpr std::chrono::milliseconds kLongPressDuration{1500};

// A stand-in learns of a press only when it is over (a terminal sees no key release, the
// socket gets one message), so the pair is dated backwards from `now`: Released at now,
// Pressed one duration earlier. Edges never go back past the last pair reported.
class SyntheticPress {
public:
    std::array<core::ButtonEvent, 2> next(PressKind kind, std::chrono::nanoseconds now);

private:
    std::chrono::nanoseconds last_{std::chrono::nanoseconds::min()};
};

} // namespace rangefinder::drivers
