// SPDX-License-Identifier: Apache-2.0
// Which camera of the stereo pair: the left or the right one (as seen from behind the device).
#pragma once

#include <string_view>

namespace rangefinder::drivers {

enum class Side { Left, Right };

constexpr std::string_view toString(Side side) {
    return side == Side::Left ? "left" : "right";
}

} // namespace rangefinder::drivers
