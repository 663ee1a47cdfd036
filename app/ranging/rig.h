// SPDX-License-Identifier: Apache-2.0
// The stereo rig's geometry as the software assumes it by default (the body's camera bar
// in enclosure_cad/parameters.scad must agree: a test checks it).
#pragma once

namespace rangefinder::ranging {

struct RigGeometry {
    double baselineMm = 80; // camera centre to camera centre (the thesis: 8 cm)
};

inline constexpr RigGeometry kDefaultRig{};

} // namespace rangefinder::ranging
