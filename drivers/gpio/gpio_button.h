// SPDX-License-Identifier: Apache-2.0
// GpioButton: the trigger on a GPIO line, debounced in software, behind the Button interface.
#pragma once

#include <chrono>
#include <memory>

#include "drivers/gpio/button.h"
#include "drivers/gpio/debouncer.h"
#include "drivers/gpio/gpiod_line.h"
#include "drivers/gpio/line_source.h"
#include "drivers/gpio/poller.h"

namespace rangefinder::drivers {

struct GpioButtonConfig {
    GpioLineConfig line;
    std::chrono::nanoseconds debounce = std::chrono::milliseconds(20);
};

// fd() is an epoll set of the line's event fd and a timer armed when a debounced edge is
// pending, so the event loop only waits on one descriptor and the release after the last
// bounce is reported even though no further kernel event arrives.
class GpioButton final : public Button {
public:
    // The line through libgpiod.
    explicit GpioButton(GpioButtonConfig config);
    // Any line source (tests script one).
    GpioButton(std::unique_ptr<LineSource> line, std::chrono::nanoseconds debounce);

    std::string name() const override;
    tl::expected<void, DeviceError> open() override;
    int fd() const override;
    tl::expected<std::vector<core::ButtonEvent>, DeviceError> read() override;

    bool pressed() const { return debouncer_.pressed(); }

private:
    std::unique_ptr<LineSource> line_;
    Debouncer debouncer_;
    Poller poller_;
    DeadlineTimer timer_;
    bool open_ = false;
};

} // namespace rangefinder::drivers
