// SPDX-License-Identifier: Apache-2.0
// TerminalDisplay: the LCD box in a terminal, redrawn in place with ANSI or printed as lines.
#include "drivers/lcd/terminal_display.h"

#include <algorithm>
#include <cerrno>
#include <iostream>

#include <unistd.h>

namespace rangefinder::drivers {

TerminalDisplay::TerminalDisplay(std::ostream& out, bool ansi, int columns, int rows)
    : out_(out), ansi_(ansi), columns_(std::max(columns, 1)), rows_(std::max(rows, 1)),
      cells_(static_cast<std::size_t>(columns_ * rows_), ' ') {}

TerminalDisplay TerminalDisplay::onStdout(int columns, int rows) {
    return TerminalDisplay(std::cout, ::isatty(STDOUT_FILENO) == 1, columns, rows);
}

tl::expected<void, DeviceError> TerminalDisplay::open() {
    std::fill(cells_.begin(), cells_.end(), ' ');
    drawn_ = false;
    if (ansi_) // a log or a pipe gets screens, not the blank glass
        draw();
    return {};
}

tl::expected<void, DeviceError> TerminalDisplay::show(const std::vector<std::string>& lines) {
    std::vector<std::uint8_t> cells;
    cells.reserve(cells_.size());
    for (int row = 0; row < rows_; ++row) {
        const std::string_view text =
            static_cast<std::size_t>(row) < lines.size() ? std::string_view(lines[row]) : "";
        const auto rowCells = toCells(text, columns_, fallbacks_);
        cells.insert(cells.end(), rowCells.begin(), rowCells.end());
    }
    if (drawn_ && cells == cells_)
        return {};
    cells_ = std::move(cells);
    draw();
    return {};
}

tl::expected<void, DeviceError> TerminalDisplay::defineGlyph(int slot,
                                                             const std::array<std::uint8_t, 8>&,
                                                             std::string_view fallback) {
    if (slot < 0 || slot > 7)
        return tl::unexpected(
            DeviceError{DeviceError::Kind::Invalid, EINVAL,
                        "terminal: glyph slot " + std::to_string(slot) + " is not 0-7"});
    fallbacks_[static_cast<std::size_t>(slot)] = std::string(fallback);
    if (drawn_ && ansi_)
        draw(); // cells showing the slot change with it, as on the LCD
    return {};
}

void TerminalDisplay::setBacklight(bool on) {
    if (on == backlight_)
        return;
    backlight_ = on;
    if (drawn_ && ansi_)
        draw();
}

std::string TerminalDisplay::render(std::uint8_t code) const {
    if (code < 0x08)
        return fallbacks_[code].empty() ? "?" : fallbacks_[code];
    return romCharacter(code);
}

void TerminalDisplay::draw() {
    const std::string border = "+" + std::string(static_cast<std::size_t>(columns_), '-') + "+";
    std::string text;
    if (ansi_ && drawn_)
        text += "\x1b[" + std::to_string(rows_ + 2) + "F"; // back to the box's first line
    text += border + (ansi_ ? "\x1b[K\n" : "\n");
    for (int row = 0; row < rows_; ++row) {
        text += '|';
        if (ansi_ && !backlight_)
            text += "\x1b[2m";
        for (int column = 0; column < columns_; ++column)
            text +=
                render(cells_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
                              static_cast<std::size_t>(column)]);
        if (ansi_ && !backlight_)
            text += "\x1b[22m";
        text += ansi_ ? "|\x1b[K\n" : "|\n";
    }
    text += border + (ansi_ ? "\x1b[K\n" : "\n");
    out_ << text << std::flush;
    drawn_ = true;
}

} // namespace rangefinder::drivers
