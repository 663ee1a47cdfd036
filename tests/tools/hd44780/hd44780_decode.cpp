// SPDX-License-Identifier: Apache-2.0
// hd44780_decode: reads the kernel's smbus_write trace lines on stdin and prints the LCD's screen.
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "drivers/lcd/glyphs.h"
#include "tests/tools/hd44780/hd44780_emulator.h"
#include "tests/tools/hd44780/smbus_trace.h"
#include "ui/glyphs.h"

namespace {

using namespace rangefinder;

std::string trimmed(std::string row) {
    while (!row.empty() && row.back() == ' ')
        row.pop_back();
    return row;
}

std::string stamp(const std::optional<std::chrono::nanoseconds>& t) {
    if (!t)
        return "-";
    char text[32];
    std::snprintf(text, sizeof text, "%.6f", static_cast<double>(t->count()) / 1e9);
    return text;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Decodes the bytes a PCF8574 LCD backpack received (the kernel's smbus_write "
                 "trace events, e.g. from /sys/kernel/tracing/trace) with an HD44780 emulator "
                 "and prints the screen a person would see."};
    std::string address = "0x27";
    int adapter = -1;
    tools::EmulatorConfig config;
    bool box = false;
    bool timeline = false;
    bool strict = false;
    double quietMs = 20;
    app.add_option("--address", address, "The backpack's 7-bit address (hex)")
        ->capture_default_str();
    app.add_option("--adapter", adapter, "Only this i2c-N (default: any)");
    app.add_option("--columns", config.columns, "Display columns")->capture_default_str();
    app.add_option("--rows", config.rows, "Display rows")->capture_default_str();
    app.add_flag("--box", box, "Frame the screen");
    app.add_flag("--timeline", timeline,
                 "Print every screen that stayed unchanged for --quiet-ms, with the trace time of "
                 "its last byte, as 'TIME|row0|row1|'");
    app.add_option("--quiet-ms", quietMs, "Bus silence that ends a timeline frame")
        ->capture_default_str();
    app.add_flag("--strict", strict, "Exit 1 if the byte stream breaks the HD44780 protocol");
    double busKhz = 0;
    app.add_option("--bus-khz", busKhz,
                   "Check the timing as on an I2C bus of this clock, where each byte takes 20 bit "
                   "times and delays what follows (i2c-stub takes no time at all; a PCF8574 "
                   "runs at up to 100 kHz). 0: the trace times as they are")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.footer("Exit codes: 0 decoded, 1 protocol violations with --strict, 2 no bytes for the "
               "address or bad usage. Violations and a summary go to stderr.");
    CLI11_PARSE(app, argc, argv);

    const int wanted = static_cast<int>(std::stoul(address, nullptr, 16));
    tools::Hd44780Emulator lcd(config);
    for (const auto& glyph : drivers::kStandardGlyphs)
        lcd.knowGlyph(glyph.rows, glyph.fallback);
    // The appliance's own set (saved tick, continuous mode), so the daemon's screens read
    // as a person sees them rather than as unknown-glyph blocks.
    for (const auto& glyph : ui::glyphs())
        lcd.knowGlyph(glyph.rows, glyph.fallback);

    std::vector<std::string> shown = lcd.screen();
    std::vector<std::string> printed = shown;
    std::optional<std::chrono::nanoseconds> changedAt;
    std::optional<std::chrono::nanoseconds> lastByte;
    bool pending = false;
    auto printFrame = [&] {
        std::cout << stamp(changedAt) << '|';
        for (const auto& row : shown)
            std::cout << row << '|';
        std::cout << '\n';
        printed = shown;
        pending = false;
    };

    // Start, address, ACK, data, ACK and stop: about 20 clock periods a send-byte. On the
    // real bus each transfer holds the driver that long, so everything after it, the
    // driver's own waits included, happens that much later than on an instant bus.
    const std::chrono::nanoseconds byteTime(
        static_cast<std::int64_t>(busKhz > 0 ? 2e7 / busKhz : 0));
    std::chrono::nanoseconds onWire{0}; // the bus time of the bytes so far

    std::string text;
    while (std::getline(std::cin, text)) {
        const auto write = tools::parseSmbusWrite(text);
        if (!write || write->address != wanted || (adapter >= 0 && write->adapter != adapter))
            continue;
        if (timeline && pending && write->time && lastByte &&
            *write->time - *lastByte >= std::chrono::duration<double, std::milli>(quietMs))
            printFrame();
        for (std::uint8_t byte : write->bytes) {
            std::optional<std::chrono::nanoseconds> at = write->time;
            if (at)
                *at += onWire; // every byte before it took its bus time
            onWire += byteTime;
            lcd.write(byte, at);
        }
        lastByte = write->time;
        if (auto now = lcd.screen(); now != shown) {
            shown = std::move(now);
            changedAt = write->time;
            pending = shown != printed;
        }
    }
    if (timeline && pending)
        printFrame();

    if (!timeline) {
        const std::string border =
            "+" + std::string(static_cast<std::size_t>(config.columns), '-') + "+";
        if (box)
            std::cout << border << '\n';
        for (const auto& row : shown)
            std::cout << (box ? "|" + row + "|" : trimmed(row)) << '\n';
        if (box)
            std::cout << border << '\n';
    }

    const auto& stats = lcd.stats();
    std::cerr << "hd44780_decode: " << stats.bytes << " bytes, " << stats.instructions
              << " instructions, " << stats.dataWrites
              << " data writes; initialised by instruction: "
              << (lcd.initialisedByInstruction() ? "yes" : "no") << "; display "
              << (lcd.displayOn() ? "on" : "off") << ", backlight "
              << (lcd.backlight() ? "on" : "off") << "\n";
    for (const auto& v : lcd.violations())
        std::cerr << "hd44780_decode: violation: " << v << "\n";
    if (stats.bytes == 0) {
        std::cerr << "hd44780_decode: no smbus_write lines for address " << address << "\n";
        return 2;
    }
    return strict && !lcd.violations().empty() ? 1 : 0;
}
