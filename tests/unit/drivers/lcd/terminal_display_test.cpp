// SPDX-License-Identifier: Apache-2.0
// Tests of TerminalDisplay: the LCD box drawn as plain lines or redrawn in place with ANSI.
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/lcd/glyphs.h"
#include "drivers/lcd/terminal_display.h"

namespace rangefinder::drivers {
namespace {

using testing::HasSubstr;
using testing::Not;

TEST(ATerminalDisplay, PrintsEachScreenAsABoxWhenNotATerminal) {
    std::ostringstream out;
    TerminalDisplay display(out, false);
    ASSERT_TRUE(display.open());
    ASSERT_TRUE(display.defineGlyph(0, kPlusMinus.rows, kPlusMinus.fallback));
    EXPECT_EQ(out.str(), ""); // a log gets screens, not the blank glass or glyph loads
    ASSERT_TRUE(display.show({std::string("37.4 cm ") + '\x00' + "0.2", "READY"}));
    EXPECT_EQ(out.str(), "+----------------+\n|37.4 cm ±0.2    |\n|READY           |\n"
                         "+----------------+\n");
    EXPECT_THAT(out.str(), Not(HasSubstr("\x1b")));
}

TEST(ATerminalDisplay, PrintsNothingWhenNothingChanged) {
    std::ostringstream out;
    TerminalDisplay display(out, false);
    ASSERT_TRUE(display.show({"READY"}));
    const auto once = out.str();
    ASSERT_TRUE(display.show({"READY", ""}));
    EXPECT_EQ(out.str(), once);
}

TEST(ATerminalDisplay, RedrawsTheBoxInPlaceOnATerminal) {
    std::ostringstream out;
    TerminalDisplay display(out, true);
    ASSERT_TRUE(display.show({"READY"}));
    EXPECT_THAT(out.str(), testing::StartsWith("+----------------+\x1b[K\n|READY"));
    out.str("");
    ASSERT_TRUE(display.show({"12.3 cm"}));
    // Four lines up (border, two rows, border), then the box again.
    EXPECT_THAT(out.str(), testing::StartsWith("\x1b[4F+----------------+"));
    EXPECT_THAT(out.str(), HasSubstr("|12.3 cm         |"));
}

TEST(ATerminalDisplay, DimsTheTextWhileTheBacklightIsOff) {
    std::ostringstream out;
    TerminalDisplay display(out, true);
    ASSERT_TRUE(display.show({"READY"}));
    display.setBacklight(false);
    EXPECT_THAT(out.str(), HasSubstr("|\x1b[2mREADY"));
}

TEST(ATerminalDisplay, DrawsA20x4BoxAndAnUndefinedGlyphAsAQuestionMark) {
    std::ostringstream out;
    TerminalDisplay display(out, false, 20, 4);
    ASSERT_TRUE(display.show({std::string(1, '\x02'), "b", "c", "d"}));
    EXPECT_EQ(display.rows(), 4);
    const std::string border = "+" + std::string(20, '-') + "+\n";
    EXPECT_EQ(out.str(),
              border +
                  "|?                   |\n|b                   |\n|c                   |\n"
                  "|d                   |\n" +
                  border);
}

} // namespace
} // namespace rangefinder::drivers
