// SPDX-License-Identifier: Apache-2.0
// The appliance's settings: how many pairs a reading takes, timings, units, layout.
#pragma once

#include <chrono>
#include <cstddef>

#include "ui/gestures.h"
#include "ui/screens.h"

namespace rangefinder::appliance {

enum class Capture {
    Ring,       // a press measures the pairs seen while aiming (zero shutter lag)
    AfterPress, // a press waits for the next pairs
};

struct ApplianceSettings {
    std::size_t pairsPerReading = 10; // the thesis' ten captures
    Capture capture = Capture::Ring;
    // Pairs older than this at the press are stale (the user was not aiming yet).
    std::chrono::milliseconds ringMaxAge{1000};
    std::chrono::milliseconds measureTimeout{3000};
    std::chrono::milliseconds splashTime{800};
    std::chrono::seconds idleTimeout{120}; // 0: never sleep
    std::chrono::milliseconds continuousRefresh{250};
    std::size_t continuousWindow = 10;
    ui::GestureSettings gestures;
    ui::Layout layout;
    ui::Units units = ui::Units::Centimetres;
    ui::Uncertainty uncertainty = ui::Uncertainty::StandardError;
    bool record = false;
};

} // namespace rangefinder::appliance
