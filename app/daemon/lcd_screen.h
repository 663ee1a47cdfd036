// SPDX-License-Identifier: Apache-2.0
// The appliance's Screen on a CharDisplay: errors go to the log (rate-limited) and a failed
// update is retried, so an I2C glitch or an unplugged LCD never stops the daemon.
#pragma once

#include <chrono>
#include <optional>

#include "app/appliance/ports.h"
#include "base/core/clock.h"
#include "drivers/lcd/char_display.h"

namespace rangefinder::daemon {

class LcdScreen final : public appliance::Screen {
public:
    explicit LcdScreen(drivers::CharDisplay& display) : display_(display) {}

    // Initialises the display and loads the ui's glyphs; false (logged) if it failed, in
    // which case show() keeps trying.
    bool open();
    void show(const ui::Lines& lines) override;
    // Retries a failed update; call it from a timer.
    void retry();
    bool failing() const { return failing_; }
    std::uint64_t errors() const { return errors_; }

private:
    bool write();
    void report(const std::string& error);

    drivers::CharDisplay& display_;
    ui::Lines lines_;
    bool opened_ = false;
    bool failing_ = false;
    std::uint64_t errors_ = 0;
    std::optional<core::Time> lastReport_;
};

// The appliance's Screen when the settings ask for no display ([lcd] driver = "none").
class NullScreen final : public appliance::Screen {
public:
    void show(const ui::Lines&) override {}
};

} // namespace rangefinder::daemon
