// SPDX-License-Identifier: Apache-2.0
// LineSource: where a GpioButton's raw edges come from (libgpiod, or a scripted line in tests).
#pragma once

#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "drivers/gpio/debouncer.h"
#include "drivers/sys/device_error.h"

namespace rangefinder::drivers {

class LineSource {
public:
    virtual ~LineSource() = default;

    // "gpiochip0:17 (GPIO17)", for messages.
    virtual std::string name() const = 0;
    // Requests the line for both-edge events; the constructor touches nothing.
    virtual tl::expected<void, DeviceError> open() = 0;
    // Readable when edges are queued; -1 when not open.
    virtual int fd() const = 0;
    // The logical level now (true = active = pressed).
    virtual tl::expected<bool, DeviceError> active() = 0;
    // The queued edges, oldest first, without blocking.
    virtual tl::expected<std::vector<LineEdge>, DeviceError> read() = 0;
};

} // namespace rangefinder::drivers
