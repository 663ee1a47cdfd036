// SPDX-License-Identifier: Apache-2.0
// The daemon's telemetry part: the MQTT publisher when [mqtt] is on, woken by each committed
// reading, and the LCD's "not yet sent" mark drawn over whatever the appliance shows.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <tl/expected.hpp>

#include "app/appliance/ports.h"
#include "app/config/config.h"
#include "app/daemon/event_loop.h"
#include "app/telemetry/publisher.h"

namespace rangefinder::daemon {

// "rf-" and 12 hex digits of the machine id hashed for this application (systemd's
// sd_id128_get_machine_app_specific: the machine id itself is not given away).
tl::expected<std::string, std::string> deviceIdFromMachineId();

// The appliance's screen with the "not yet sent" mark added while readings wait.
class MarkedScreen final : public appliance::Screen {
public:
    explicit MarkedScreen(appliance::Screen& screen) : screen_(screen) {}
    void show(const ui::Lines& lines) override;
    void setUnsent(bool unsent); // redraws when it changes

private:
    appliance::Screen& screen_;
    ui::Lines lines_;
    bool unsent_ = false;
};

class TelemetryPart {
public:
    // Off ([mqtt] enabled = false): nullptr. The error is a settings problem (the password
    // file, the device id) or the history the publisher could not open.
    static tl::expected<std::unique_ptr<TelemetryPart>, std::string>
    create(const config::Config& settings, const std::filesystem::path& history);

    void committed() { publisher_->wake(); }
    // Follows the publisher's status on the loop: `unsent` on every change of the mark.
    tl::expected<void, std::string> watch(EventLoop& loop, std::function<void(bool)> unsent);
    void stop() { publisher_->stop(); } // "offline", the last marks, at most about 1 s

private:
    explicit TelemetryPart(std::unique_ptr<telemetry::Publisher> p) : publisher_(std::move(p)) {}
    std::unique_ptr<telemetry::Publisher> publisher_;
};

} // namespace rangefinder::daemon
