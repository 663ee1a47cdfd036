// SPDX-License-Identifier: Apache-2.0
// Tests of the HD44780 emulator itself, on byte streams written out by hand from the datasheet.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/tools/hd44780/hd44780_emulator.h"

namespace rangefinder::tools {
namespace {

using namespace std::chrono_literals;
using testing::Contains;
using testing::HasSubstr;
using testing::IsEmpty;

// Port bits of the default backpack: P0 RS, P1 RW, P2 EN, P3 backlight, P4-P7 D4-D7.
constexpr std::uint8_t RS = 0x01, RW = 0x02, EN = 0x04, BL = 0x08;

// Writes like a careful driver: a set-up byte, EN high, EN low, 200 us per byte.
struct Writer {
    Hd44780Emulator lcd;
    std::chrono::nanoseconds t{0};

    explicit Writer(EmulatorConfig c = withPower()) : lcd(c) {}
    static EmulatorConfig withPower() {
        EmulatorConfig c;
        c.poweredAt = 0ns;
        return c;
    }
    void byte(std::uint8_t port) {
        t += 200us;
        lcd.write(port, t);
    }
    void nibble(std::uint8_t n, std::uint8_t flags = 0) {
        const std::uint8_t base = static_cast<std::uint8_t>(n << 4 | flags | BL);
        byte(base);
        byte(base | EN);
        byte(base);
    }
    void instruction(std::uint8_t b) {
        nibble(b >> 4);
        nibble(b & 0x0F);
    }
    void data(std::uint8_t b) {
        nibble(b >> 4, RS);
        nibble(b & 0x0F, RS);
    }
    void text(std::string_view s) {
        for (char c : s)
            data(static_cast<std::uint8_t>(c));
    }
    void wait(std::chrono::nanoseconds d) { t += d; }
    // Figure 24 up to the switch to 4-bit mode, with the datasheet's waits.
    void dance() {
        wait(50ms);
        nibble(0x3);
        wait(5ms);
        nibble(0x3);
        wait(200us);
        nibble(0x3);
        nibble(0x2);
    }
    void initialise(std::uint8_t functionSet = 0x28) {
        byte(BL);
        dance();
        instruction(functionSet);
        instruction(0x08);
        instruction(0x01);
        wait(2ms);
        instruction(0x06);
        instruction(0x0C);
    }
};

TEST(AnHd44780Emulator, ShowsBlackBlocksWhenTurnedOnWithoutAClear) {
    Writer w;
    w.byte(BL);
    w.dance();
    w.instruction(0x28);
    w.instruction(0x0C);
    EXPECT_EQ(w.lcd.line(0), "████████████████");
    EXPECT_TRUE(w.lcd.initialisedByInstruction());
}

TEST(AnHd44780Emulator, CannotTurnTheDisplayOnIn8BitModeWithD0ToD3TiedLow) {
    Writer w;
    w.wait(50ms);
    w.instruction(0x0C); // two 8-bit latches: 0x00 (nothing) and 0xC0 (a DDRAM address)
    EXPECT_FALSE(w.lcd.displayOn());
    EXPECT_FALSE(w.lcd.initialisedByInstruction());
    EXPECT_EQ(w.lcd.stats().instructions, 2u);
    EXPECT_EQ(w.lcd.addressCounter(), 0x40);
}

TEST(AnHd44780Emulator, RecognisesTheInitialisationByInstructionAndRendersText) {
    Writer w;
    w.initialise();
    w.text("Hello");
    w.instruction(0x80 | 0x40);
    w.text("world");
    EXPECT_TRUE(w.lcd.initialisedByInstruction());
    EXPECT_TRUE(w.lcd.fourBitMode());
    EXPECT_EQ(w.lcd.line(0), "Hello           ");
    EXPECT_EQ(w.lcd.line(1), "world           ");
    EXPECT_THAT(w.lcd.violations(), IsEmpty());
}

TEST(AnHd44780Emulator, HidesTheSecondLineInOneLineMode) {
    Writer w;
    w.initialise(0x20);
    w.instruction(0x80 | 0x40);
    w.text("hidden");
    EXPECT_EQ(w.lcd.line(1), "                ");
    EXPECT_FALSE(w.lcd.twoLineMode());
}

TEST(AnHd44780Emulator, ShowsNothingWhileTheDisplayIsOff) {
    Writer w;
    w.initialise();
    w.text("secret");
    w.instruction(0x08);
    EXPECT_EQ(w.lcd.line(0), "                ");
    EXPECT_EQ(w.lcd.code(0, 0), 's');
}

TEST(AnHd44780Emulator, StoresCgramGlyphsAndShowsThemByTheirKnownText) {
    Writer w;
    const std::array<std::uint8_t, 8> plusMinus{0x04, 0x04, 0x1F, 0x04, 0x04, 0x00, 0x1F, 0x00};
    w.lcd.knowGlyph(plusMinus, "±");
    w.initialise();
    w.instruction(0x40 | (2 << 3));
    for (std::uint8_t row : plusMinus)
        w.data(row);
    w.instruction(0x80);
    w.data(0x02);
    w.data(0x0A); // 0x08-0x0F show CGRAM 0-7 again
    w.instruction(0x40);
    w.data(0x1F); // an unknown pattern in slot 0
    w.instruction(0x82);
    w.data(0x00);
    EXPECT_EQ(w.lcd.glyph(2), plusMinus);
    EXPECT_EQ(w.lcd.line(0), "±±▒             ");
}

TEST(AnHd44780Emulator, ClearsHomesAndWritesBackwardsInDecrementMode) {
    Writer w;
    w.initialise();
    w.text("abc");
    w.instruction(0x02); // home
    w.wait(2ms);
    w.data('X');
    w.instruction(0x80 | 0x05);
    w.instruction(0x04); // decrement
    w.text("12");
    EXPECT_EQ(w.lcd.line(0), "Xbc 21          ");
    w.instruction(0x01);
    w.wait(2ms);
    EXPECT_EQ(w.lcd.line(0), "                ");
    EXPECT_TRUE(w.lcd.increment()); // clear sets I/D
    EXPECT_EQ(w.lcd.addressCounter(), 0);
}

TEST(AnHd44780Emulator, RunsTheAddressCounterFromTheEndOfLineOneIntoLineTwo) {
    Writer w;
    w.initialise();
    w.instruction(0x80 | 0x27);
    w.text("xy");
    EXPECT_EQ(w.lcd.addressCounter(), 0x41);
    EXPECT_EQ(w.lcd.line(1), "y               ");
}

TEST(AnHd44780Emulator, MapsRowsTwoAndThreeOfA20x4DisplayAfterRowsZeroAndOne) {
    EmulatorConfig c = Writer::withPower();
    c.columns = 20;
    c.rows = 4;
    Writer w(c);
    w.initialise();
    w.instruction(0x80 | 0x14);
    w.text("two");
    w.instruction(0x80 | 0x54);
    w.text("three");
    EXPECT_EQ(w.lcd.line(2), "two                 ");
    EXPECT_EQ(w.lcd.line(3), "three               ");
}

TEST(AnHd44780Emulator, ShiftsTheDisplayWindow) {
    Writer w;
    w.initialise();
    w.text("abc");
    w.instruction(0x18); // display shift left
    EXPECT_EQ(w.lcd.line(0), "bc              ");
}

TEST(AnHd44780Emulator, FlagsRsChangingAsEnRises) {
    Writer w;
    w.initialise();
    w.byte(0x40 | RS | BL | EN); // RS goes high in the very byte that raises EN
    w.byte(0x40 | RS | BL);
    EXPECT_THAT(w.lcd.violations(), Contains(HasSubstr("together with EN rising")));
}

TEST(AnHd44780Emulator, FlagsDataChangingAsEnFalls) {
    Writer w;
    w.initialise();
    w.byte(0x40 | RS | BL);
    w.byte(0x40 | RS | BL | EN);
    w.byte(RS | BL);
    EXPECT_THAT(w.lcd.violations(), Contains(HasSubstr("together with EN falling")));
}

TEST(AnHd44780Emulator, FlagsAnInstructionSentBeforeClearHasFinished) {
    Writer w;
    w.initialise();
    w.instruction(0x01);
    w.text("x"); // no 1.52 ms wait
    EXPECT_THAT(w.lcd.violations(), Contains(HasSubstr("busy with clear display")));
}

TEST(AnHd44780Emulator, FlagsAnInitialisationThatSkipsThe4msWait) {
    Writer w;
    w.byte(BL);
    w.wait(50ms);
    w.nibble(0x3);
    w.nibble(0x3);
    EXPECT_THAT(w.lcd.violations(), Contains(HasSubstr("busy with function set")));
}

TEST(AnHd44780Emulator, FlagsAnInstructionTooSoonAfterPowerOn) {
    Writer w;
    w.byte(BL);
    w.nibble(0x3);
    EXPECT_THAT(w.lcd.violations(), Contains(HasSubstr("after power-on (needs 40 ms)")));
}

TEST(AnHd44780Emulator, FlagsAShortEnablePulse) {
    Writer w;
    w.initialise();
    w.lcd.write(0x40 | BL, w.t += 200us);
    w.lcd.write(0x40 | BL | EN, w.t += 200us);
    w.lcd.write(0x40 | BL, w.t += 100ns);
    EXPECT_THAT(w.lcd.violations(), Contains(HasSubstr("EN pulse of 0.1 us")));
}

TEST(AnHd44780Emulator, CountsTheOneReadLeftByThePortsPowerOnStateWithoutFlaggingIt) {
    Writer w;
    w.initialise();
    EXPECT_EQ(w.lcd.stats().reads, 1u);
    EXPECT_THAT(w.lcd.violations(), IsEmpty());
}

TEST(AnHd44780Emulator, ResynchronisesFromHalfWayThroughA4BitByte) {
    Writer w;
    w.initialise();
    w.nibble(0x4, RS); // half a character, then the driver starts over
    w.dance();
    w.instruction(0x28);
    w.instruction(0x80);
    w.text("ok");
    EXPECT_EQ(w.lcd.fourBitSwitches(), 2);
    EXPECT_EQ(w.lcd.line(0).substr(0, 2), "ok");
}

TEST(AnHd44780Emulator, PowerCyclesBackToEightBitModeAndBlackBlocks) {
    Writer w;
    w.initialise();
    w.text("hi");
    w.lcd.powerCycle(w.t);
    EXPECT_FALSE(w.lcd.fourBitMode());
    EXPECT_FALSE(w.lcd.displayOn());
    EXPECT_EQ(w.lcd.code(0, 0), 0xFF);
    EXPECT_EQ(w.lcd.stats().bytes, 0u);
}

} // namespace
} // namespace rangefinder::tools
