// SPDX-License-Identifier: Apache-2.0
// TerminalDisplay: the desktop stand-in that draws the LCD's cells as a box in a terminal.
#pragma once

#include <ostream>

#include "drivers/lcd/cells.h"
#include "drivers/lcd/char_display.h"

namespace rangefinder::drivers {

// Shows the same cells an Hd44780Lcd would (toCells), glyphs as their UTF-8 fallbacks and
// ROM characters as their Unicode twins. With ANSI (a terminal) the box is redrawn in place
// and dimmed while the backlight is off; without (a pipe, a log) each change prints the rows
// as plain lines between bars. Nothing is printed when nothing changed.
class TerminalDisplay final : public CharDisplay {
public:
    TerminalDisplay(std::ostream& out, bool ansi, int columns = 16, int rows = 2);
    // On std::cout, with ANSI when stdout is a terminal.
    static TerminalDisplay onStdout(int columns = 16, int rows = 2);

    std::string name() const override { return "terminal"; }
    int columns() const override { return columns_; }
    int rows() const override { return rows_; }

    tl::expected<void, DeviceError> open() override;
    tl::expected<void, DeviceError> show(const std::vector<std::string>& lines) override;
    tl::expected<void, DeviceError> defineGlyph(int slot, const std::array<std::uint8_t, 8>& rows,
                                                std::string_view fallback) override;
    void setBacklight(bool on) override;

private:
    void draw();
    std::string render(std::uint8_t code) const;

    std::ostream& out_;
    bool ansi_;
    int columns_;
    int rows_;
    bool backlight_ = true;
    bool drawn_ = false;
    std::vector<std::uint8_t> cells_;
    GlyphFallbacks fallbacks_;
};

} // namespace rangefinder::drivers
