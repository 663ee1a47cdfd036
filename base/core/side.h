// SPDX-License-Identifier: Apache-2.0
// Which camera of the stereo pair: the left or the right one (as seen from behind the device).
#pragma once

#include <string_view>

namespace rangefinder::core {

enum class Side { Left, Right };

constexpr std::string_view toString(Side side) {
    return side == Side::Left ? "left" : "right";
}

// 0 for the left camera, 1 for the right one: the index of per-side arrays.
constexpr int indexOf(Side side) {
    return side == Side::Left ? 0 : 1;
}

} // namespace rangefinder::core
