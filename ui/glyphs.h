// SPDX-License-Identifier: Apache-2.0
// The custom LCD glyphs (HD44780 CGRAM, 5x8) the screens use, with terminal fallbacks.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace rangefinder::ui {

struct Glyph {
    char code;                        // the character the screens put in a line (0x00-0x07)
    std::array<std::uint8_t, 8> rows; // 5 pixels per row, bit 4 is the leftmost
    std::string_view fallback;        // UTF-8 for a terminal
};

// Codes 0x00 is avoided so a line stays a printable C string to most tools.
inline constexpr char kPlusMinus = '\x01';
inline constexpr char kCamera = '\x02';
inline constexpr char kSaved = '\x03';   // a tick: the reading is in the history
inline constexpr char kUnsaved = '\x04'; // a crossed disk: it is not (disk full, ...)
inline constexpr char kContinuous = '\x05';
inline constexpr char kUnsent = '\x06'; // an arrow up: readings wait to reach the MQTT broker

// Every glyph the screens may use, to load into the display once at start.
std::span<const Glyph> glyphs();

} // namespace rangefinder::ui
