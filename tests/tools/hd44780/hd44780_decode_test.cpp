// SPDX-License-Identifier: Apache-2.0
// Tests of hd44780_decode: the driver's bytes as kernel trace lines in, the screen out.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "drivers/lcd/glyphs.h"
#include "drivers/lcd/hd44780_lcd.h"
#include "tests/tools/hd44780/emulated_bus.h"
#include "ui/glyphs.h"

namespace rangefinder::tools {
namespace {

using testing::HasSubstr;

struct Decoded {
    int exitCode = -1;
    std::string out;
};

// Runs the decoder on `lines` as its stdin; stderr goes to the test's log.
Decoded decode(const std::vector<std::string>& lines, const std::string& options = "") {
    const auto input = std::filesystem::temp_directory_path() /
                       ("hd44780_decode_test_" + std::to_string(::getpid()) + ".trace");
    {
        std::ofstream file(input);
        file << "# tracer: nop\n#\n";
        for (const auto& line : lines)
            file << line << "\n";
    }
    Decoded run;
    const std::string command =
        std::string(HD44780_DECODE) + " " + options + " < " + input.string();
    FILE* pipe = ::popen(command.c_str(), "r");
    char buffer[256];
    while (pipe && std::fgets(buffer, sizeof buffer, pipe))
        run.out += buffer;
    const int status = pipe ? ::pclose(pipe) : -1;
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::filesystem::remove(input);
    return run;
}

// What the real driver writes for a few updates, as smbus_write trace lines.
// By default the driver knows the +- glyph only; `appliance` loads the daemon's set instead.
// busHz 0 makes every transfer instantaneous, as on i2c-stub.
std::vector<std::string> driverTrace(const std::vector<std::vector<std::string>>& screens,
                                     bool appliance = false, std::optional<int> busHz = {}) {
    FakeClock clock;
    EmulatorConfig config;
    Hd44780Emulator lcd(config);
    EmulatedBus bus(lcd, clock);
    if (busHz)
        bus.setBusHz(*busHz);
    bus.recordTrace(true);
    drivers::Hd44780Lcd display({}, bus, clock);
    if (appliance)
        for (const ui::Glyph& g : ui::glyphs())
            display.defineGlyph(g.code, g.rows, g.fallback);
    else
        display.defineGlyph(0, drivers::kPlusMinus.rows, drivers::kPlusMinus.fallback);
    for (const auto& screen : screens) {
        display.show(screen);
        clock.advance(std::chrono::milliseconds(500));
    }
    return bus.trace();
}

TEST(TheHd44780Decoder, PrintsTheFinalScreenOfTheDriversTrace) {
    const auto trace = driverTrace({{"READY", ""}, {"37.4 cm ±0.2", "ok"}});
    const Decoded run = decode(trace, "--strict");
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_EQ(run.out, "37.4 cm ±0.2\nok\n");
}

TEST(TheHd44780Decoder, ReadsTheAppliancesGlyphsAsTheirCharacters) {
    const Decoded run = decode(driverTrace({{"35.0 cm       ▶✓", "±0.20       n=10"}}, true));
    EXPECT_EQ(run.out, "35.0 cm       ▶✓\n±0.20       n=10\n");
}

TEST(TheHd44780Decoder, ChecksAnInstantBusTraceWithTheBusTimeOfTheRealOne) {
    // The driver leaves the 37 us an instruction takes to the bus time of the bytes after it,
    // which i2c-stub does not have: its trace is only fair to judge with that time put back.
    const auto instant = driverTrace({{"37.4 cm", "ok"}}, false, 0);
    EXPECT_EQ(decode(instant, "--strict").exitCode, 1);
    const Decoded run = decode(instant, "--strict --bus-khz 100");
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_EQ(run.out, "37.4 cm\nok\n");
}

TEST(TheHd44780Decoder, FramesTheScreenInABox) {
    const Decoded run = decode(driverTrace({{"READY", ""}}), "--box");
    EXPECT_EQ(run.out,
              "+----------------+\n|READY           |\n|                |\n+----------------+\n");
}

TEST(TheHd44780Decoder, PrintsEachSettledScreenWithTheTimeOfItsLastByte) {
    const Decoded run =
        decode(driverTrace({{"READY", ""}, {"MEASURING", ""}, {"37.4 cm", "ok"}}), "--timeline");
    const std::string frames[] = {"|READY           |                |\n",
                                  "|MEASURING       |                |\n",
                                  "|37.4 cm         |ok              |\n"};
    std::size_t at = 0;
    for (const auto& frame : frames) {
        at = run.out.find(frame, at);
        EXPECT_NE(at, std::string::npos) << frame << " in\n" << run.out;
    }
    EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 3);
}

TEST(TheHd44780Decoder, OnlyListensToItsAddress) {
    const Decoded run = decode(driverTrace({{"READY", ""}}), "--address 0x3f");
    EXPECT_EQ(run.exitCode, 2);
}

TEST(TheHd44780Decoder, FailsAStrictRunOnAProtocolViolation) {
    // EN rises together with RS: no address set-up time.
    const std::vector<std::string> lines = {
        "smbus_write: i2c-0 a=027 f=0000 c=08 BYTE l=0 []",
        "smbus_write: i2c-0 a=027 f=0000 c=4d BYTE l=0 []",
        "smbus_write: i2c-0 a=027 f=0000 c=49 BYTE l=0 []",
    };
    EXPECT_EQ(decode(lines, "--strict").exitCode, 1);
    EXPECT_EQ(decode(lines).exitCode, 0);
}

} // namespace
} // namespace rangefinder::tools
