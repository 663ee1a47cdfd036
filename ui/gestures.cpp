// SPDX-License-Identifier: Apache-2.0
// Press-duration gestures from button edges.
#include "ui/gestures.h"

namespace rangefinder::ui {

std::optional<Gesture> GestureRecognizer::pressed(core::Time at) {
    if (!pressedAt_) { // a second press edge without a release is a bounce the debounce missed
        pressedAt_ = at;
        veryLongFired_ = false;
    }
    return std::nullopt;
}

std::optional<Gesture> GestureRecognizer::released(core::Time at) {
    if (!pressedAt_)
        return std::nullopt;
    const core::Time held = at - *pressedAt_;
    const bool fired = veryLongFired_;
    pressedAt_.reset();
    veryLongFired_ = false;
    if (fired)
        return std::nullopt;
    if (held >= settings_.veryLongPress)
        return Gesture::VeryLong; // no tick came in time; the release still says it
    if (held >= settings_.longPress)
        return Gesture::Long;
    return Gesture::Short;
}

std::optional<Gesture> GestureRecognizer::tick(core::Time now) {
    if (!pressedAt_ || veryLongFired_)
        return std::nullopt;
    if (now - *pressedAt_ >= settings_.veryLongPress) {
        veryLongFired_ = true;
        return Gesture::VeryLong;
    }
    return std::nullopt;
}

std::optional<core::Time> GestureRecognizer::deadline() const {
    if (!pressedAt_ || veryLongFired_)
        return std::nullopt;
    return *pressedAt_ + settings_.veryLongPress;
}

core::Time GestureRecognizer::heldFor(core::Time now) const {
    return pressedAt_ ? now - *pressedAt_ : core::Time{0};
}

} // namespace rangefinder::ui
