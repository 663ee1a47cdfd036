// SPDX-License-Identifier: Apache-2.0
// Hd44780Emulator: an HD44780 behind a PCF8574 backpack, fed the exact port bytes a driver writes.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/lcd/pcf8574.h"

namespace rangefinder::tools {

struct EmulatorConfig {
    int columns = 16;
    int rows = 2;
    drivers::Pcf8574Pins pins;
    // The PCF8574's port after power-on: every pin high (so EN is high and falls on the
    // driver's first write).
    std::uint8_t powerOnPort = 0xFF;
    // When the module was powered, if known: the first instruction must come >= 40 ms after.
    std::optional<std::chrono::nanoseconds> poweredAt;
};

// Modelled on the HD44780U datasheet, independently of the driver: the controller latches
// D7-D4, RS and RW on EN's falling edge; it starts in 8-bit mode (D3-D0 are tied low on a
// backpack, so each latch is a whole instruction), one-line, display off, with undefined
// DDRAM (shown as black blocks); a function set with DL=0 switches it to 4-bit, where
// nibbles pair high then low. It executes every instruction (clear, home, entry mode,
// display control, cursor/display shift, function set, CGRAM/DDRAM address) and data
// writes to DDRAM or CGRAM, and renders what a person sees on the glass.
//
// It reports protocol violations rather than failing: RS/RW changing as EN rises (no
// address set-up time) or while EN is high, RS/RW/data changing as EN falls (hold time),
// reads (RW=1), a DDRAM address that does not exist; and, when bytes carry times, an EN
// pulse under 450 ns, an instruction latched while the previous one still executes
// (37 us; clear and home 1.52 ms; the first two function sets after power-on 4.1 ms and
// 100 us) and one within 40 ms of power-on.
class Hd44780Emulator {
public:
    struct Stats {
        std::uint64_t bytes = 0;        // port writes
        std::uint64_t latches = 0;      // EN falling edges
        std::uint64_t instructions = 0; // instructions executed (RS=0)
        std::uint64_t dataWrites = 0;   // bytes written to DDRAM or CGRAM (RS=1)
        std::uint64_t reads = 0;        // latches with RW=1
    };

    explicit Hd44780Emulator(EmulatorConfig config = {});

    // One byte the PCF8574 put on its port, at time `at` (unknown: timing is not checked).
    void write(std::uint8_t port, std::optional<std::chrono::nanoseconds> at = std::nullopt);

    // The module loses power and comes back at `at`: power-on state, glyphs it knows kept.
    void powerCycle(std::optional<std::chrono::nanoseconds> at);

    // Renders CGRAM cells holding exactly `rows` as `text`; others show as "▒".
    void knowGlyph(const std::array<std::uint8_t, 8>& rows, std::string_view text);

    // The rows as a person reads them (UTF-8, one character per cell): blank while the
    // display is off and for a row the controller does not drive (one-line mode).
    std::vector<std::string> screen() const;
    std::string line(int row) const { return screen().at(static_cast<std::size_t>(row)); }
    // The character code shown at a cell (0x00-0x0F: CGRAM), as if the display were on.
    std::uint8_t code(int row, int column) const;
    std::array<std::uint8_t, 8> glyph(int slot) const;

    bool displayOn() const { return displayOn_; }
    bool cursorOn() const { return cursorOn_; }
    bool backlight() const;
    bool fourBitMode() const { return !eightBit_; }
    bool twoLineMode() const { return twoLines_; }
    bool increment() const { return increment_; }
    std::uint8_t addressCounter() const { return ac_; }
    // The datasheet's initialisation by instruction was the first thing after power-on:
    // three 8-bit function sets, then the switch to 4-bit.
    bool initialisedByInstruction() const { return initialisedByInstruction_; }
    // How many times the interface was switched from 8-bit to 4-bit.
    int fourBitSwitches() const { return fourBitSwitches_; }

    const EmulatorConfig& config() const { return config_; }
    const Stats& stats() const { return stats_; }
    const std::vector<std::string>& violations() const { return violations_; }

private:
    void latch(std::uint8_t nibble, bool rs, bool rw, std::optional<std::chrono::nanoseconds> at);
    void execute(bool rs, std::uint8_t byte, std::optional<std::chrono::nanoseconds> at);
    void instruction(std::uint8_t byte, std::optional<std::chrono::nanoseconds> at);
    void advance();
    std::uint8_t next(std::uint8_t address, bool forward) const;
    int visibleAddress(int row, int column) const;
    void violation(std::string what, std::optional<std::chrono::nanoseconds> at);

    EmulatorConfig config_;
    std::uint8_t port_;
    std::uint8_t rsBit_, rwBit_, enBit_, dataBits_;
    std::optional<std::chrono::nanoseconds> enRoseAt_;
    std::optional<std::chrono::nanoseconds> busyUntil_;
    std::string busyWith_;

    bool eightBit_ = true;
    std::optional<std::uint8_t> pendingNibble_;
    bool pendingRs_ = false;
    bool pendingRw_ = false;
    bool twoLines_ = false;
    bool displayOn_ = false;
    bool cursorOn_ = false;
    bool blinkOn_ = false;
    bool increment_ = true;
    bool shiftOnEntry_ = false;
    int shift_ = 0;
    std::uint8_t ac_ = 0;
    bool acInCgram_ = false;
    std::array<std::uint8_t, 128> ddram_;
    std::array<std::uint8_t, 64> cgram_{};

    std::uint64_t writeInstructions_ = 0; // since power-on
    std::vector<std::uint8_t> firstInstructions_;
    bool initialisedByInstruction_ = false;
    int fourBitSwitches_ = 0;
    std::map<std::array<std::uint8_t, 8>, std::string> knownGlyphs_;
    Stats stats_;
    std::vector<std::string> violations_;
};

} // namespace rangefinder::tools
