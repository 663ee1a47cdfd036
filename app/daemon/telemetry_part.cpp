// SPDX-License-Identifier: Apache-2.0
// The publisher made from the settings, its status on the event loop, the marked screen.
#include "app/daemon/telemetry_part.h"

#include <cstdio>

#include <systemd/sd-id128.h>

#include "app/version/version.h"
#include "base/core/errno_text.h"
#include "base/log/log.h"
#include "ui/screens.h"

namespace rangefinder::daemon {

tl::expected<std::string, std::string> deviceIdFromMachineId() {
    // A fixed application id: the same machine always gets the same device id.
    constexpr sd_id128_t kApp = // SD_ID128_MAKE without its C compound literal
        SD_ID128_ARRAY(7a, 3c, 51, 0e, 9b, 24, 4f, 6d, 8e, 12, c4, 5a, 0b, 77, e3, 19);
    sd_id128_t id;
    if (const int r = sd_id128_get_machine_app_specific(kApp, &id); r < 0)
        return tl::unexpected(std::string("cannot derive a device id from /etc/machine-id (") +
                              core::errnoText(-r) + "): set mqtt.device");
    char hex[SD_ID128_STRING_MAX];
    sd_id128_to_string(id, hex);
    return "rf-" + std::string(hex, 12);
}

void MarkedScreen::show(const ui::Lines& lines) {
    lines_ = lines;
    screen_.show(unsent_ ? ui::withUnsentMark(lines) : lines);
}

void MarkedScreen::setUnsent(bool unsent) {
    if (unsent == unsent_)
        return;
    unsent_ = unsent;
    if (!lines_.empty())
        show(lines_);
}

tl::expected<std::unique_ptr<TelemetryPart>, std::string>
TelemetryPart::create(const config::Config& settings, const std::filesystem::path& history) {
    const telemetry::MqttSettings& m = settings.mqtt;
    if (!m.enabled)
        return nullptr;
    telemetry::PublisherOptions o;
    o.mqtt = m;
    o.device = m.device;
    if (o.device.empty()) {
        auto derived = deviceIdFromMachineId();
        if (!derived)
            return tl::unexpected(derived.error());
        o.device = *derived;
    }
    o.clientId = m.clientId;
    auto password = telemetry::readPassword(m.passwordFile);
    if (!password)
        return tl::unexpected("mqtt.password_file: " + password.error());
    o.password = *password;
    o.history = history;
    o.version = std::string(version());
    auto publisher = telemetry::Publisher::start(std::move(o));
    if (!publisher)
        return tl::unexpected("MQTT: " + publisher.error());
    log::get(log::Category::Telemetry)
        ->info("MQTT: readings go to {} (oldest first, at most {}/s)",
               m.socket.empty() ? m.host + ":" + std::to_string(m.port) : m.socket, m.rate);
    return std::unique_ptr<TelemetryPart>(new TelemetryPart(std::move(*publisher)));
}

tl::expected<void, std::string> TelemetryPart::watch(EventLoop& loop,
                                                     std::function<void(bool)> unsent) {
    telemetry::Publisher* p = publisher_.get();
    return loop.watch(p->statusFd(), [p, unsent = std::move(unsent)] {
        p->takeStatusEvent();
        unsent(p->status().unsent);
    });
}

} // namespace rangefinder::daemon
