// SPDX-License-Identifier: Apache-2.0
// Hd44780Emulator: EN-falling-edge latching, nibble pairing and the instruction set of the
// HD44780U.
#include "tests/tools/hd44780/hd44780_emulator.h"

#include <algorithm>
#include <cstdio>

#include "drivers/lcd/cells.h"

namespace rangefinder::tools {
namespace {

using namespace std::chrono_literals;
using Pins = drivers::Pcf8574Pins;

constexpr auto kInstructionTime = 37us;
constexpr auto kDataWriteTime = 41us; // 37 us + tADD
constexpr auto kClearHomeTime = 1520us;
constexpr auto kFirstFunctionSetTime = 4100us;
constexpr auto kSecondFunctionSetTime = 100us;
constexpr auto kPowerOnTime = 40ms;
constexpr auto kMinEnablePulse = 450ns;
constexpr std::size_t kMaxViolations = 200;

std::string hex(unsigned value) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%02X", value);
    return text;
}

std::string micros(std::chrono::nanoseconds t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f us", static_cast<double>(t.count()) / 1000.0);
    return text;
}

} // namespace

Hd44780Emulator::Hd44780Emulator(EmulatorConfig config)
    : config_(config), port_(config.powerOnPort), rsBit_(Pins::bit(config.pins.rs)),
      rwBit_(Pins::bit(config.pins.rw)), enBit_(Pins::bit(config.pins.en)), dataBits_(0) {
    for (int pin : config_.pins.data)
        dataBits_ |= Pins::bit(pin);
    // Undefined after power-on; a real module shows black blocks on its first line.
    ddram_.fill(0xFF);
}

void Hd44780Emulator::powerCycle(std::optional<std::chrono::nanoseconds> at) {
    EmulatorConfig fresh = config_;
    fresh.poweredAt = at;
    auto known = std::move(knownGlyphs_);
    *this = Hd44780Emulator(fresh);
    knownGlyphs_ = std::move(known);
}

bool Hd44780Emulator::backlight() const {
    const bool high = (port_ & Pins::bit(config_.pins.backlight)) != 0;
    return high != config_.pins.backlightActiveLow;
}

void Hd44780Emulator::knowGlyph(const std::array<std::uint8_t, 8>& rows, std::string_view text) {
    knownGlyphs_[rows] = std::string(text);
}

void Hd44780Emulator::violation(std::string what, std::optional<std::chrono::nanoseconds> at) {
    if (violations_.size() >= kMaxViolations)
        return;
    std::string where = "byte " + std::to_string(stats_.bytes);
    if (at)
        where += " at " + micros(*at);
    violations_.push_back(where + ": " + what);
}

void Hd44780Emulator::write(std::uint8_t port, std::optional<std::chrono::nanoseconds> at) {
    ++stats_.bytes;
    const std::uint8_t before = port_;
    port_ = port;
    const bool enBefore = (before & enBit_) != 0;
    const bool enNow = (port & enBit_) != 0;
    const std::uint8_t control = rsBit_ | rwBit_;
    // Leaving the power-on state (every pin high) is not the driver's timing to check.
    const std::uint8_t changed = stats_.bytes == 1 ? 0 : before ^ port;
    if (!enBefore && enNow) {
        if (changed & control)
            violation("RS/RW changed together with EN rising (no address set-up time)", at);
        enRoseAt_ = at;
    } else if (enBefore && enNow) {
        if (changed & control)
            violation("RS/RW changed while EN was high", at);
    } else if (enBefore && !enNow) {
        if (changed & (control | dataBits_))
            violation("RS/RW/data changed together with EN falling (no hold time)", at);
        if (at && enRoseAt_ && *at - *enRoseAt_ < kMinEnablePulse)
            violation("EN pulse of " + micros(*at - *enRoseAt_) + " (needs 450 ns)", at);
        // What the controller samples is what was on the pins while EN was high.
        std::uint8_t nibble = 0;
        for (int i = 0; i < 4; ++i)
            if (before & Pins::bit(config_.pins.data[static_cast<std::size_t>(i)]))
                nibble |= static_cast<std::uint8_t>(1 << i);
        latch(nibble, (before & rsBit_) != 0, (before & rwBit_) != 0, at);
    }
}

void Hd44780Emulator::latch(std::uint8_t nibble, bool rs, bool rw,
                            std::optional<std::chrono::nanoseconds> at) {
    ++stats_.latches;
    if (rw) {
        // A read: the controller drives the bus; nothing is written. It still takes a
        // nibble slot in 4-bit mode, and a data read moves the address counter.
        // The first EN fall after power-on is the PCF8574's all-high state going away,
        // with RW high: that one read no driver can avoid.
        if (stats_.latches > 1)
            violation(std::string("read cycle (RW=1)") + (rs ? ", data" : ", busy flag"), at);
        ++stats_.reads;
        if (!eightBit_ && !pendingNibble_) {
            pendingNibble_ = nibble;
            pendingRs_ = rs;
            pendingRw_ = true;
            return;
        }
        pendingNibble_.reset();
        if (rs)
            advance();
        return;
    }
    if (at && busyUntil_ && *at < *busyUntil_)
        violation("latched while busy with " + busyWith_ + " for another " +
                      micros(*busyUntil_ - *at),
                  at);
    if (at && config_.poweredAt && writeInstructions_ == 0 && !pendingNibble_ &&
        *at - *config_.poweredAt < kPowerOnTime)
        violation("first instruction " + micros(*at - *config_.poweredAt) +
                      " after power-on (needs 40 ms)",
                  at);
    if (eightBit_) {
        execute(rs, static_cast<std::uint8_t>(nibble << 4), at);
        return;
    }
    if (!pendingNibble_) {
        pendingNibble_ = nibble;
        pendingRs_ = rs;
        pendingRw_ = false;
        return;
    }
    const std::uint8_t high = *pendingNibble_;
    const bool highRs = pendingRs_;
    const bool highRw = pendingRw_;
    pendingNibble_.reset();
    if (highRw) {
        violation("write nibble paired with a read nibble", at);
        return;
    }
    if (highRs != rs)
        violation("RS differs between the two nibbles of one byte", at);
    execute(rs, static_cast<std::uint8_t>(high << 4 | nibble), at);
}

void Hd44780Emulator::execute(bool rs, std::uint8_t byte,
                              std::optional<std::chrono::nanoseconds> at) {
    if (!rs) {
        instruction(byte, at);
        return;
    }
    ++stats_.dataWrites;
    if (acInCgram_)
        cgram_[ac_ & 0x3F] = byte & 0x1F;
    else
        ddram_[ac_ & 0x7F] = byte;
    advance();
    if (shiftOnEntry_ && !acInCgram_)
        shift_ += increment_ ? 1 : -1;
    if (at) {
        busyUntil_ = *at + kDataWriteTime;
        busyWith_ = "a data write";
    }
}

void Hd44780Emulator::instruction(std::uint8_t byte, std::optional<std::chrono::nanoseconds> at) {
    ++stats_.instructions;
    ++writeInstructions_;
    if (firstInstructions_.size() < 4) {
        firstInstructions_.push_back(byte);
        // Figure 24: 0x3x three times, then 0x2x, received in 8-bit mode.
        if (firstInstructions_.size() == 4)
            initialisedByInstruction_ = eightBit_ && (firstInstructions_[0] & 0xF0) == 0x30 &&
                                        (firstInstructions_[1] & 0xF0) == 0x30 &&
                                        (firstInstructions_[2] & 0xF0) == 0x30 &&
                                        (firstInstructions_[3] & 0xF0) == 0x20;
    }
    std::chrono::nanoseconds busy = kInstructionTime;
    std::string name;
    if (byte & 0x80) {
        name = "set DDRAM address " + hex(byte & 0x7F);
        const std::uint8_t address = byte & 0x7F;
        const bool exists =
            twoLines_ ? (address <= 0x27 || (address >= 0x40 && address <= 0x67)) : address <= 0x4F;
        if (!exists)
            violation("DDRAM address " + hex(address) + " does not exist in " +
                          (twoLines_ ? "two-line" : "one-line") + " mode",
                      at);
        ac_ = address;
        acInCgram_ = false;
    } else if (byte & 0x40) {
        name = "set CGRAM address " + hex(byte & 0x3F);
        ac_ = byte & 0x3F;
        acInCgram_ = true;
    } else if (byte & 0x20) {
        name = "function set " + hex(byte);
        const bool dl = byte & 0x10;
        if (eightBit_ && !dl) {
            ++fourBitSwitches_;
            pendingNibble_.reset();
        }
        eightBit_ = dl;
        twoLines_ = byte & 0x08;
        if (writeInstructions_ == 1)
            busy = kFirstFunctionSetTime;
        else if (writeInstructions_ == 2)
            busy = kSecondFunctionSetTime;
    } else if (byte & 0x10) {
        name = "cursor/display shift";
        const bool display = byte & 0x08;
        const bool right = byte & 0x04;
        if (display)
            shift_ += right ? -1 : 1;
        else
            ac_ = acInCgram_ ? static_cast<std::uint8_t>((ac_ + (right ? 1 : 63)) & 0x3F)
                             : next(ac_, right);
    } else if (byte & 0x08) {
        name = "display control";
        displayOn_ = byte & 0x04;
        cursorOn_ = byte & 0x02;
        blinkOn_ = byte & 0x01;
    } else if (byte & 0x04) {
        name = "entry mode set";
        increment_ = byte & 0x02;
        shiftOnEntry_ = byte & 0x01;
    } else if (byte & 0x02) {
        name = "return home";
        ac_ = 0;
        acInCgram_ = false;
        shift_ = 0;
        busy = kClearHomeTime;
    } else if (byte & 0x01) {
        name = "clear display";
        std::fill(ddram_.begin(), ddram_.end(), ' ');
        ac_ = 0;
        acInCgram_ = false;
        increment_ = true;
        shift_ = 0;
        busy = kClearHomeTime;
    } else {
        name = "0x00 (no instruction)";
        violation("instruction 0x00 does not exist", at);
    }
    if (at) {
        busyUntil_ = *at + busy;
        busyWith_ = name;
    }
}

std::uint8_t Hd44780Emulator::next(std::uint8_t address, bool forward) const {
    if (!twoLines_)
        return static_cast<std::uint8_t>(forward ? (address + 1) % 0x50 : (address + 0x4F) % 0x50);
    if (forward)
        return static_cast<std::uint8_t>(address == 0x27   ? 0x40
                                         : address >= 0x67 ? 0x00
                                                           : address + 1);
    return static_cast<std::uint8_t>(address == 0x40 ? 0x27 : address == 0x00 ? 0x67 : address - 1);
}

void Hd44780Emulator::advance() {
    if (acInCgram_)
        ac_ = static_cast<std::uint8_t>((ac_ + (increment_ ? 1 : 63)) & 0x3F);
    else
        ac_ = next(ac_, increment_);
}

int Hd44780Emulator::visibleAddress(int row, int column) const {
    if (!twoLines_) {
        if (row > 0)
            return -1;
        return ((column + shift_) % 80 + 80) % 80;
    }
    const int position = (((row / 2) * config_.columns + column + shift_) % 40 + 40) % 40;
    return (row % 2) * 0x40 + position;
}

std::uint8_t Hd44780Emulator::code(int row, int column) const {
    const int address = visibleAddress(row, column);
    return address < 0 ? ' ' : ddram_[static_cast<std::size_t>(address)];
}

std::array<std::uint8_t, 8> Hd44780Emulator::glyph(int slot) const {
    std::array<std::uint8_t, 8> rows{};
    std::copy_n(cgram_.begin() + (slot & 7) * 8, 8, rows.begin());
    return rows;
}

std::vector<std::string> Hd44780Emulator::screen() const {
    std::vector<std::string> rows;
    for (int row = 0; row < config_.rows; ++row) {
        std::string text;
        for (int column = 0; column < config_.columns; ++column) {
            if (!displayOn_) {
                text += ' ';
                continue;
            }
            const std::uint8_t c = code(row, column);
            if (c < 0x10) {
                const auto known = knownGlyphs_.find(glyph(c & 7));
                text += known != knownGlyphs_.end() ? known->second : "▒";
            } else {
                text += drivers::romCharacter(c);
            }
        }
        rows.push_back(std::move(text));
    }
    return rows;
}

} // namespace rangefinder::tools
