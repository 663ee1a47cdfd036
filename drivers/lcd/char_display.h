// SPDX-License-Identifier: Apache-2.0
// CharDisplay: a character LCD (HD44780 16x2 or 20x4) or a stand-in that draws the same cells.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <tl/expected.hpp>

#include "drivers/sys/device_error.h"

namespace rangefinder::drivers {

// Characters 0x00-0x07 in a line are the custom glyphs defined with defineGlyph (CGRAM).
class CharDisplay {
public:
    virtual ~CharDisplay() = default;

    virtual std::string name() const = 0;
    virtual int columns() const = 0;
    virtual int rows() const = 0;

    // Initialises the controller. The constructor touches nothing. The error's kind says
    // what to do: Missing (no such bus, or nothing answers at the address), Denied (the
    // group), Io (a transfer failed: the next call retries), Gone, Invalid (the settings).
    [[nodiscard]] virtual tl::expected<void, DeviceError> open() = 0;

    // Shows `lines` (one per row, padded with spaces or cut to the width). Only cells that
    // differ from what is on the glass are written. An error (NACK, EIO, unplugged) is
    // returned, never thrown; the next call tries again from a fresh initialisation.
    [[nodiscard]] virtual tl::expected<void, DeviceError>
    show(const std::vector<std::string>& lines) = 0;

    // Defines custom glyph `slot` (0-7) from 8 rows of 5 pixels (bit 4 is the left pixel);
    // `fallback` is the UTF-8 a terminal stand-in prints for it (e.g. "±").
    [[nodiscard]] virtual tl::expected<void, DeviceError>
    defineGlyph(int slot, const std::array<std::uint8_t, 8>& rows, std::string_view fallback) = 0;

    virtual void setBacklight(bool on) = 0;
};

} // namespace rangefinder::drivers
