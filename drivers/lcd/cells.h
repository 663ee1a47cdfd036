// SPDX-License-Identifier: Apache-2.0
// Cells: the HD44780 character codes (A00 ROM) a line of text puts in a row of the display.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rangefinder::drivers {

// The UTF-8 fallback of each defined CGRAM glyph slot; "" = slot not defined.
using GlyphFallbacks = std::array<std::string, 8>;

// `line` as exactly `width` character codes, padded with spaces or cut:
// bytes 0x00-0x07 are glyph slots; printable ASCII is itself (the ROM shows '\' as the yen
// sign and '~' as an arrow); a UTF-8 character equal to a defined glyph's fallback is that
// glyph (so "±" shows the +- glyph once it is defined); a few others are their ROM codes
// (° µ Ω √ ∞ Σ π ÷ ä ö ü ñ α β ε σ ρ → ← █); anything else, and invalid UTF-8, is '?'.
// One cell per character, not per byte.
std::vector<std::uint8_t> toCells(std::string_view line, int width, const GlyphFallbacks& glyphs);

// How an A00 ROM code looks, as UTF-8 ("?" for one with no close equivalent). Glyph slots
// (0x00-0x0F) are the caller's to render.
std::string romCharacter(std::uint8_t code);

} // namespace rangefinder::drivers
