// SPDX-License-Identifier: Apache-2.0
// A trigger edge and when it happened: what a button driver reports and the appliance reads.
#pragma once

#include "base/core/clock.h"

namespace rangefinder::core {

enum class Edge { Pressed, Released };

struct ButtonEvent {
    Edge edge = Edge::Pressed;
    Time time{}; // CLOCK_MONOTONIC (the kernel's timestamp for GPIO)
};

} // namespace rangefinder::core
