// SPDX-License-Identifier: Apache-2.0
// Tests of toCells and romCharacter: text to HD44780 character codes and back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/lcd/cells.h"

namespace rangefinder::drivers {
namespace {

using testing::ElementsAre;

std::vector<std::uint8_t> cells(std::string_view text, int width = 6,
                                const GlyphFallbacks& glyphs = {}) {
    return toCells(text, width, glyphs);
}

TEST(Cells, PadAndCutALineToTheWidth) {
    EXPECT_THAT(cells("ab"), ElementsAre('a', 'b', ' ', ' ', ' ', ' '));
    EXPECT_THAT(cells("abcdefgh", 3), ElementsAre('a', 'b', 'c'));
    EXPECT_THAT(cells("", 2), ElementsAre(' ', ' '));
}

TEST(Cells, KeepGlyphSlotBytesAndReplaceOtherControlCharacters) {
    EXPECT_THAT(cells(std::string("a") + '\x00' + '\x07' + "\t\x1b", 5),
                ElementsAre('a', 0x00, 0x07, '?', '?'));
}

TEST(Cells, CountOneCellPerUtf8Character) {
    EXPECT_THAT(cells("20°C µs"), ElementsAre('2', '0', 0xDF, 'C', ' ', 0xE4));
}

TEST(Cells, UseADefinedGlyphForItsFallbackText) {
    GlyphFallbacks glyphs;
    glyphs[4] = "±";
    EXPECT_THAT(cells("1±2", 3, glyphs), ElementsAre('1', 0x04, '2'));
    EXPECT_THAT(cells("1±2", 3), ElementsAre('1', '?', '2')); // not defined: no such ROM char
}

TEST(Cells, ReplaceInvalidUtf8ByOneQuestionMarkPerByte) {
    EXPECT_THAT(cells("a\xC3(b", 4), ElementsAre('a', '?', '(', 'b'));
    EXPECT_THAT(cells("\xE2\x82", 3), ElementsAre('?', '?', ' '));
}

TEST(TheRom, ShowsWhatTheA00CharacterSetHas) {
    EXPECT_EQ(romCharacter('A'), "A");
    EXPECT_EQ(romCharacter('\\'), "¥");
    EXPECT_EQ(romCharacter(0xDF), "°");
    EXPECT_EQ(romCharacter(0xFF), "█");
    EXPECT_EQ(romCharacter(0xB1), "?");
}

} // namespace
} // namespace rangefinder::drivers
