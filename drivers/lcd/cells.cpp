// SPDX-License-Identifier: Apache-2.0
// Cells: UTF-8 text to HD44780 A00 ROM codes and back, for the driver and the stand-in.
#include "drivers/lcd/cells.h"

#include <algorithm>
#include <utility>

namespace rangefinder::drivers {
namespace {

// The A00 (Japanese standard) ROM's codes outside plain ASCII that have a Unicode twin.
constexpr std::pair<std::uint8_t, std::string_view> kRom[] = {
    {0x5C, "¥"}, {0x7E, "→"}, {0x7F, "←"}, {0xDF, "°"}, {0xE0, "α"}, {0xE1, "ä"}, {0xE2, "β"},
    {0xE3, "ε"}, {0xE4, "µ"}, {0xE5, "σ"}, {0xE6, "ρ"}, {0xE8, "√"}, {0xEE, "ñ"}, {0xEF, "ö"},
    {0xF3, "∞"}, {0xF4, "Ω"}, {0xF5, "ü"}, {0xF6, "Σ"}, {0xF7, "π"}, {0xFD, "÷"}, {0xFF, "█"},
};

// Length of the UTF-8 sequence starting at `s` (0 if it is not a valid one).
std::size_t sequenceLength(std::string_view s) {
    const auto lead = static_cast<unsigned char>(s[0]);
    const std::size_t n = lead >= 0xF0 && lead < 0xF8   ? 4
                          : lead >= 0xE0 && lead < 0xF0 ? 3
                          : lead >= 0xC2 && lead < 0xE0 ? 2
                                                        : 0;
    if (n == 0 || s.size() < n)
        return 0;
    for (std::size_t i = 1; i < n; ++i)
        if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80)
            return 0;
    return n;
}

std::uint8_t codeOf(std::string_view character, const GlyphFallbacks& glyphs) {
    for (std::size_t slot = 0; slot < glyphs.size(); ++slot)
        if (!glyphs[slot].empty() && glyphs[slot] == character)
            return static_cast<std::uint8_t>(slot);
    for (const auto& [code, text] : kRom)
        if (text == character)
            return code;
    return '?';
}

} // namespace

std::vector<std::uint8_t> toCells(std::string_view line, int width, const GlyphFallbacks& glyphs) {
    std::vector<std::uint8_t> cells;
    cells.reserve(static_cast<std::size_t>(std::max(width, 0)));
    while (!line.empty() && std::cmp_less(cells.size(), width)) {
        const auto byte = static_cast<unsigned char>(line[0]);
        if (byte < 0x80) {
            cells.push_back(byte < 0x08 || (byte >= 0x20 && byte < 0x7F) ? byte : '?');
            line.remove_prefix(1);
            continue;
        }
        const std::size_t n = sequenceLength(line);
        cells.push_back(n ? codeOf(line.substr(0, n), glyphs) : '?');
        line.remove_prefix(n ? n : 1);
    }
    cells.resize(static_cast<std::size_t>(std::max(width, 0)), ' ');
    return cells;
}

std::string romCharacter(std::uint8_t code) {
    for (const auto& [rom, text] : kRom)
        if (rom == code)
            return std::string(text);
    if (code >= 0x20 && code < 0x7F)
        return std::string(1, static_cast<char>(code));
    return "?";
}

} // namespace rangefinder::drivers
