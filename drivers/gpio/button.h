// SPDX-License-Identifier: Apache-2.0
// Button: the trigger as debounced press and release edges with their times.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "base/core/button_event.h"
#include "drivers/sys/device_error.h"

namespace rangefinder::drivers {

// One source of trigger edges: the GPIO line, a key in the terminal, or the control socket.
// What a press means (short, long, very long) is decided in ui/, from these edges.
class Button {
public:
    virtual ~Button() = default;

    virtual std::string name() const = 0;

    // Requests the line (or opens the terminal / socket). The constructor touches nothing.
    // The error's kind says what to do: Missing (the settings name no such line, chip or
    // folder), Denied (a group), Busy (another program holds it), ...
    [[nodiscard]] virtual tl::expected<void, DeviceError> open() = 0;

    // A descriptor that becomes readable when edges may be pending, for the daemon's
    // event loop; -1 when not open.
    virtual int fd() const = 0;

    // The debounced edges that have arrived, oldest first, without blocking.
    [[nodiscard]] virtual tl::expected<std::vector<core::ButtonEvent>, DeviceError> read() = 0;
};

} // namespace rangefinder::drivers
