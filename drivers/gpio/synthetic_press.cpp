// SPDX-License-Identifier: Apache-2.0
// SyntheticPress: dates a stand-in's press backwards from the moment it was reported.
#include "drivers/gpio/synthetic_press.h"

#include <algorithm>

namespace rangefinder::drivers {

std::array<core::ButtonEvent, 2> SyntheticPress::next(PressKind kind,
                                                      std::chrono::nanoseconds now) {
    const std::chrono::nanoseconds duration =
        kind == PressKind::Long ? kLongPressDuration : kShortPressDuration;
    // Two presses reported closer together than one duration: the second starts right
    // after the first and so ends a little in the future, keeping its full length.
    const std::chrono::nanoseconds pressed =
        last_ == std::chrono::nanoseconds::min()
            ? now - duration
            : std::max(now - duration, last_ + std::chrono::microseconds(1));
    last_ = pressed + duration;
    return {core::ButtonEvent{core::Edge::Pressed, pressed},
            core::ButtonEvent{core::Edge::Released, last_}};
}

} // namespace rangefinder::drivers
