// SPDX-License-Identifier: Apache-2.0
// Tests of Hd44780Lcd: what the emulated HD44780 shows, how many bytes it takes, and I2C faults.
#include <cerrno>
#include <cstring>
#include <iostream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/lcd/glyphs.h"
#include "drivers/lcd/hd44780_lcd.h"
#include "tests/tools/hd44780/emulated_bus.h"
#include "tests/tools/hd44780/hd44780_emulator.h"

namespace rangefinder::drivers {
namespace {

using namespace std::chrono_literals;
using testing::HasSubstr;
using tools::EmulatedBus;
using tools::FakeClock;
using tools::Hd44780Emulator;

// The reading as the ui would put it: 0x00 is the glyph slot of the +- sign.
const std::string kReading = std::string("37.4 cm ") + '\x00' + "0.2";

struct Bench {
    explicit Bench(Hd44780Config config = {}, int busHz = 100'000)
        : lcd(emulatorFor(config)), bus(lcd, clock, config.device, 0x27),
          display(config, bus, clock) {
        bus.setBusHz(busHz);
        for (const auto& glyph : kStandardGlyphs)
            lcd.knowGlyph(glyph.rows, glyph.fallback);
    }
    static tools::EmulatorConfig emulatorFor(const Hd44780Config& config) {
        tools::EmulatorConfig e;
        e.columns = config.columns;
        e.rows = config.rows;
        e.pins = config.pins;
        e.poweredAt = std::chrono::nanoseconds(0);
        return e;
    }

    FakeClock clock;
    Hd44780Emulator lcd;
    EmulatedBus bus;
    Hd44780Lcd display;
};

Hd44780Config twentyByFour() {
    Hd44780Config config;
    config.columns = 20;
    config.rows = 4;
    return config;
}

TEST(AnHd44780Lcd, ShowsTheReadingWithAPlusMinusGlyphOnLineOneAfterAProperInitialisation) {
    Bench b;
    ASSERT_TRUE(b.display.defineGlyph(0, kPlusMinus.rows, kPlusMinus.fallback));
    ASSERT_TRUE(b.display.open());
    ASSERT_TRUE(b.display.show({kReading, "READY"}));

    EXPECT_EQ(b.lcd.line(0), "37.4 cm ±0.2    ");
    EXPECT_EQ(b.lcd.line(1), "READY           ");
    EXPECT_EQ(b.lcd.code(0, 8), 0x00);
    EXPECT_EQ(b.lcd.glyph(0), kPlusMinus.rows);
    EXPECT_TRUE(b.lcd.initialisedByInstruction());
    EXPECT_TRUE(b.lcd.fourBitMode());
    EXPECT_TRUE(b.lcd.twoLineMode());
    EXPECT_TRUE(b.lcd.displayOn());
    EXPECT_FALSE(b.lcd.cursorOn());
    EXPECT_TRUE(b.lcd.backlight());
    EXPECT_THAT(b.lcd.violations(), testing::IsEmpty());
}

TEST(AnHd44780Lcd, WaitsTheDatasheetTimesOfTheInitialisation) {
    Bench b;
    ASSERT_TRUE(b.display.open());
    // Power-on (> 40 ms), after the first and second 0x3 (> 4.1 ms, > 100 us), clear (1.52 ms).
    ASSERT_EQ(b.clock.sleeps().size(), 4u);
    EXPECT_GT(b.clock.sleeps()[0], 40ms);
    EXPECT_GT(b.clock.sleeps()[1], 4100us);
    EXPECT_GT(b.clock.sleeps()[2], 100us);
    EXPECT_GE(b.clock.sleeps()[3], 1520us);
    EXPECT_THAT(b.lcd.violations(), testing::IsEmpty());
}

TEST(AnHd44780Lcd, KeepsTheControllersTimingOnA400kHzBusToo) {
    Bench b({}, 400'000);
    ASSERT_TRUE(b.display.open());
    ASSERT_TRUE(b.display.show({kReading, "READY"}));
    EXPECT_THAT(b.lcd.violations(), testing::IsEmpty());
}

TEST(AnHd44780Lcd, ShowsAGlyphAskedForByItsFallbackText) {
    Bench b;
    ASSERT_TRUE(b.display.defineGlyph(3, kPlusMinus.rows, "±"));
    ASSERT_TRUE(b.display.show({"37.4 cm ±0.2", ""}));
    EXPECT_EQ(b.lcd.line(0), "37.4 cm ±0.2    ");
    EXPECT_EQ(b.lcd.code(0, 8), 0x03);
}

TEST(AnHd44780Lcd, RewritesOnlyTheCellThatChanged) {
    Bench b;
    ASSERT_TRUE(b.display.defineGlyph(0, kPlusMinus.rows, kPlusMinus.fallback));
    ASSERT_TRUE(b.display.show({kReading, "READY"}));
    const auto before = b.lcd.stats();

    ASSERT_TRUE(b.display.show({std::string("37.5 cm ") + '\x00' + "0.2", "READY"}));

    EXPECT_EQ(b.lcd.line(0), "37.5 cm ±0.2    ");
    EXPECT_EQ(b.lcd.stats().dataWrites - before.dataWrites, 1u);
    EXPECT_EQ(b.lcd.stats().instructions - before.instructions, 1u); // one cursor move
    // Cursor move: RS-low set-up byte + 2 nibbles x 2; the character: RS-high set-up + 4.
    EXPECT_EQ(b.lcd.stats().bytes - before.bytes, 10u);
    EXPECT_THAT(b.lcd.violations(), testing::IsEmpty());
}

TEST(AnHd44780Lcd, WritesNothingWhenNothingChanged) {
    Bench b;
    ASSERT_TRUE(b.display.show({"READY", ""}));
    const auto bytes = b.lcd.stats().bytes;
    ASSERT_TRUE(b.display.show({"READY", ""}));
    ASSERT_TRUE(b.display.show({"READY     ", "  "})); // the same cells once padded
    EXPECT_EQ(b.lcd.stats().bytes, bytes);
}

TEST(AnHd44780Lcd, MovesTheCursorOnlyWhenTheNextChangedCellIsElsewhere) {
    Bench b;
    ASSERT_TRUE(b.display.show({"12.0 cm", "ok"}));
    const auto before = b.lcd.stats();
    // Cells 0-1 change together (one move), cell 3 needs a second move, row 1 a third.
    ASSERT_TRUE(b.display.show({"34.5 cm", "no"}));
    EXPECT_EQ(b.lcd.line(0), "34.5 cm         ");
    EXPECT_EQ(b.lcd.line(1), "no              ");
    EXPECT_EQ(b.lcd.stats().dataWrites - before.dataWrites, 5u);
    EXPECT_EQ(b.lcd.stats().instructions - before.instructions, 3u);
}

TEST(AnHd44780Lcd, AddressesAllFourRowsOfA20x4Display) {
    Bench b(twentyByFour());
    ASSERT_TRUE(b.display.show({"row zero", "row one", "row two", "row three"}));
    EXPECT_EQ(b.lcd.line(0), "row zero            ");
    EXPECT_EQ(b.lcd.line(1), "row one             ");
    EXPECT_EQ(b.lcd.line(2), "row two             ");
    EXPECT_EQ(b.lcd.line(3), "row three           ");
    EXPECT_THAT(b.lcd.violations(), testing::IsEmpty());
}

TEST(AnHd44780Lcd, FollowsTheAddressCounterFromTheEndOfRowZeroIntoRowTwo) {
    Bench b(twentyByFour());
    ASSERT_TRUE(b.display.show({"", "", "", ""}));
    ASSERT_TRUE(b.display.show({"                   x", "", "y", ""}));
    const auto before = b.lcd.stats();
    // 0x13 (row 0, last column) is followed by 0x14 (row 2, first column): no cursor move.
    ASSERT_TRUE(b.display.show({"                   a", "", "b", ""}));
    EXPECT_EQ(b.lcd.stats().instructions - before.instructions, 1u);
    EXPECT_EQ(b.lcd.line(0), "                   a");
    EXPECT_EQ(b.lcd.line(2), "b                   ");
}

TEST(AnHd44780Lcd, UsesAConfiguredPinMapping) {
    Hd44780Config config;
    // A backpack wired the other way round: D4-D7 on P0-P3, control and backlight on P4-P7.
    config.pins = {.rs = 4, .rw = 5, .en = 6, .backlight = 7, .data = {0, 1, 2, 3}};
    Bench b(config);
    ASSERT_TRUE(b.display.show({"mapped", "pins"}));
    EXPECT_EQ(b.lcd.line(0), "mapped          ");
    EXPECT_EQ(b.lcd.line(1), "pins            ");
    EXPECT_THAT(b.lcd.violations(), testing::IsEmpty());
}

TEST(AnHd44780Lcd, SwitchesTheBacklightWithoutTouchingTheText) {
    Bench b;
    ASSERT_TRUE(b.display.show({"READY", ""}));
    b.display.setBacklight(false);
    EXPECT_FALSE(b.lcd.backlight());
    EXPECT_EQ(b.lcd.line(0), "READY           ");
    b.display.setBacklight(true);
    EXPECT_TRUE(b.lcd.backlight());
    ASSERT_TRUE(b.display.show({"READY!", ""}));
    EXPECT_TRUE(b.lcd.backlight());
    EXPECT_THAT(b.lcd.violations(), testing::IsEmpty());
}

TEST(AnHd44780Lcd, RedefinesAGlyphAfterOpenAndThenFindsItsWayBackToDdram) {
    Bench b;
    ASSERT_TRUE(b.display.show({"battery", ""}));
    ASSERT_TRUE(b.display.defineGlyph(1, kBatteryHalf.rows, kBatteryHalf.fallback));
    ASSERT_TRUE(b.display.show({std::string("battery ") + '\x01', ""}));
    EXPECT_EQ(b.lcd.line(0), "battery ◧       ");
    EXPECT_EQ(b.lcd.glyph(1), kBatteryHalf.rows);
}

TEST(AnHd44780Lcd, TalksOnlySmbusSendByteAndReleasesTheBusBetweenUpdates) {
    Bench b;
    ASSERT_TRUE(b.display.show({"READY", ""}));
    EXPECT_EQ(b.bus.plainIo(), 0);
    EXPECT_EQ(b.bus.openFds(), 0);
    ASSERT_TRUE(b.display.show({"READY.", ""}));
    EXPECT_EQ(b.bus.opens(), 2);
}

TEST(AnHd44780Lcd, HoldsTheBusOpenWhenAskedTo) {
    Hd44780Config config;
    config.keepOpen = true;
    Bench b(config);
    ASSERT_TRUE(b.display.show({"READY", ""}));
    ASSERT_TRUE(b.display.show({"READY.", ""}));
    EXPECT_EQ(b.bus.opens(), 1);
    EXPECT_EQ(b.bus.openFds(), 1);
}

TEST(AnHd44780Lcd, RejectsAnImpossibleGeometryWithoutTouchingTheBus) {
    Hd44780Config config;
    config.rows = 3;
    Bench b(config);
    const auto r = b.display.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("rows must be 1, 2 or 4"));
    EXPECT_EQ(b.bus.opens(), 0);
}

class AnHd44780LcdOnAFailingBus : public testing::TestWithParam<int> {};

TEST_P(AnHd44780LcdOnAFailingBus, ReportsTheErrorAndReinitialisesAtTheNextUpdate) {
    const int error = GetParam();
    Bench b;
    ASSERT_TRUE(b.display.defineGlyph(0, kPlusMinus.rows, kPlusMinus.fallback));
    ASSERT_TRUE(b.display.show({kReading, "READY"}));
    const int switches = b.lcd.fourBitSwitches();

    // The third byte of the next update fails: the controller may hold half a byte.
    b.bus.failTransfers(error, 1, 2);
    const auto failed = b.display.show({"12.3 cm", "MEASURING"});
    ASSERT_FALSE(failed);
    EXPECT_THAT(failed.error().message, HasSubstr("/dev/i2c-1 0x27"));
    EXPECT_THAT(failed.error().message, HasSubstr(std::strerror(error)));
    EXPECT_EQ(b.display.stats().failures, 1u);

    ASSERT_TRUE(b.display.show({"12.3 cm", "MEASURING"}));
    EXPECT_EQ(b.lcd.fourBitSwitches(), switches + 1);
    EXPECT_EQ(b.lcd.line(0), "12.3 cm         ");
    EXPECT_EQ(b.lcd.line(1), "MEASURING       ");
    EXPECT_EQ(b.lcd.glyph(0), kPlusMinus.rows); // glyphs uploaded again
    EXPECT_EQ(b.display.stats().initialisations, 2u);
}

INSTANTIATE_TEST_SUITE_P(NackEioAndUnplugged, AnHd44780LcdOnAFailingBus,
                         testing::Values(EREMOTEIO, ENXIO, EIO, ENODEV));

TEST(AnHd44780Lcd, RecoversWhenTheModuleIsUnpluggedAndPluggedBack) {
    Bench b;
    ASSERT_TRUE(b.display.show({"READY", ""}));
    b.bus.unplug(EREMOTEIO);
    for (int i = 0; i < 5; ++i) {
        const auto r = b.display.show({"12.3 cm", std::to_string(i)});
        ASSERT_FALSE(r);
        EXPECT_THAT(r.error().message, HasSubstr("no ACK from 0x27"));
    }
    b.bus.replug(); // power-on state again: 8-bit mode, black blocks, port all high
    b.clock.advance(100ms);
    ASSERT_TRUE(b.display.show({"12.3 cm", "back"}));
    EXPECT_TRUE(b.lcd.initialisedByInstruction());
    EXPECT_EQ(b.lcd.line(0), "12.3 cm         ");
    EXPECT_EQ(b.lcd.line(1), "back            ");
    EXPECT_THAT(b.lcd.violations(), testing::IsEmpty());
}

TEST(AnHd44780Lcd, ReportsAMissingBusAndRetries) {
    Bench b;
    b.bus.failOpens(ENOENT);
    const auto r = b.display.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("opening"));
    EXPECT_THAT(r.error().message, HasSubstr("no such I2C bus"));
    ASSERT_TRUE(b.display.show({"READY", ""}));
    EXPECT_EQ(b.lcd.line(0), "READY           ");
}

TEST(AnHd44780Lcd, ReportsAModuleAtAnotherAddress) {
    Hd44780Config config;
    config.address = 0x3F; // the bench's module answers at 0x27
    Bench b(config);
    const auto r = b.display.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("no ACK from 0x3F"));
}

TEST(AnHd44780Lcd, CostsFarFewerBytesForOneCellThanForAFullScreen) {
    Bench b;
    ASSERT_TRUE(b.display.defineGlyph(0, kPlusMinus.rows, kPlusMinus.fallback));
    ASSERT_TRUE(b.display.open());
    const auto afterInit = b.lcd.stats().bytes;
    const auto initTime = b.clock.now();

    const auto t0 = b.clock.now();
    ASSERT_TRUE(b.display.show({"0123456789abcdef", "ghijklmnopqrstuv"}));
    const auto fullBytes = b.lcd.stats().bytes - afterInit;
    const auto fullTime = b.clock.now() - t0;

    const auto t1 = b.clock.now();
    ASSERT_TRUE(b.display.show({"0123456789abcdeF", "ghijklmnopqrstuv"}));
    const auto cellBytes = b.lcd.stats().bytes - afterInit - fullBytes;
    const auto cellTime = b.clock.now() - t1;

    EXPECT_EQ(b.lcd.stats().dataWrites, 8u + 32u + 1u);  // glyph rows, screen, one cell
    EXPECT_EQ(fullBytes, 1u + 64u + 1u + 4u + 1u + 64u); // row 0, move to row 1, row 1
    EXPECT_EQ(cellBytes, 10u);
    EXPECT_EQ(fullTime, static_cast<long>(fullBytes) * b.bus.transferTime()); // no sleeps
    using ms = std::chrono::duration<double, std::milli>;
    std::cout << "[ measure  ] at 100 kHz: initialisation " << afterInit << " bytes, "
              << ms(initTime).count() << " ms (" << ms(b.clock.slept()).count()
              << " ms of it waits); full 16x2 screen " << fullBytes << " bytes, "
              << ms(fullTime).count() << " ms; one changed cell " << cellBytes << " bytes, "
              << ms(cellTime).count() << " ms\n";
}

} // namespace
} // namespace rangefinder::drivers
