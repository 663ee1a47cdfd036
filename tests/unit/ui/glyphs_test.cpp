// SPDX-License-Identifier: Apache-2.0
// Tests of the custom glyphs: valid CGRAM slots, 5-pixel rows, one bitmap for each code.
#include <set>

#include <gtest/gtest.h>

#include "ui/glyphs.h"

namespace rangefinder::ui {
namespace {

TEST(EveryGlyph, FitsACgramSlotAndFivePixelRows) {
    std::set<char> codes;
    for (const Glyph& g : glyphs()) {
        EXPECT_GE(g.code, 1); // 0x00 is avoided: a line stays a C string
        EXPECT_LE(g.code, 7);
        EXPECT_TRUE(codes.insert(g.code).second) << int(g.code);
        for (const auto row : g.rows)
            EXPECT_LT(row, 0x20);
        EXPECT_FALSE(g.fallback.empty());
    }
    // Every glyph code the screens put in a line is loaded (a missing one would show whatever
    // the display's CGRAM held), and no other.
    EXPECT_EQ(codes, (std::set<char>{kPlusMinus, kCamera, kSaved, kUnsaved, kContinuous, kUnsent}));
}

TEST(ThePlusMinusGlyph, IsAPlusOverABar) {
    for (const Glyph& g : glyphs())
        if (g.code == kPlusMinus) {
            EXPECT_EQ(g.rows[2], 0x1F); // the plus' bar
            EXPECT_EQ(g.rows[6], 0x1F); // the minus
            EXPECT_EQ(g.fallback, "\u00B1");
            return;
        }
    FAIL() << "no plus-minus glyph";
}

} // namespace
} // namespace rangefinder::ui
