// SPDX-License-Identifier: Apache-2.0
// Hd44780Lcd: an HD44780 character LCD (16x2, 20x4) behind a PCF8574 I2C backpack, via i2c-dev.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "drivers/lcd/cells.h"
#include "drivers/lcd/char_display.h"
#include "drivers/lcd/pcf8574.h"
#include "drivers/lcd/sleeper.h"
#include "drivers/sys/sys.h"
#include "drivers/sys/unique_fd.h"

namespace rangefinder::drivers {

struct Hd44780Config {
    std::string device = "/dev/i2c-1";
    int address = 0x27; // PCF8574; the PCF8574A boards answer at 0x3F
    int columns = 16;
    int rows = 2; // 1, 2 or 4 (4 rows: at most 20 columns)
    Pcf8574Pins pins;
    // Open the bus for each update and close it after, so the daemon never pins the I2C
    // adapter (an adapter module, e.g. i2c-stub, cannot be unloaded while a /dev/i2c-N is
    // open); it costs three system calls per update. True keeps it open.
    bool keepOpen = false;
};

// Every byte is one SMBus "send byte" (I2C_SMBUS ioctl), which the PCF8574 latches onto its
// port and which adapters without plain I2C transfers (i2c-stub) also take. The controller
// runs in 4-bit mode: each nibble is two port writes, EN high then EN low (the controller
// latches on the falling edge), preceded by one write with EN low whenever RS changes, so
// RS is settled before EN rises. Waits come only from the datasheet's long operations
// (power-on, the 4-bit initialisation, clear); a 100 kHz PCF8574 byte (~0.2 ms) is longer
// than any other instruction's 37 us. The driver keeps a copy of the glass and writes only
// cells that differ, moving the cursor only when the next changed cell is not where the
// address counter already points. Any I2C error closes the bus and marks the controller
// for a fresh initialisation at the next call.
class Hd44780Lcd final : public CharDisplay {
public:
    struct Stats {
        std::uint64_t bytes = 0;           // SMBus writes that succeeded
        std::uint64_t cellsWritten = 0;    // characters written to DDRAM
        std::uint64_t initialisations = 0; // complete initialisation sequences
        std::uint64_t failures = 0;        // I2C errors
    };

    explicit Hd44780Lcd(Hd44780Config config = {}, Sys& sys = Sys::real(),
                        Sleeper& sleeper = Sleeper::real());

    std::string name() const override;
    int columns() const override { return config_.columns; }
    int rows() const override { return config_.rows; }

    tl::expected<void, DeviceError> open() override;
    tl::expected<void, DeviceError> show(const std::vector<std::string>& lines) override;
    tl::expected<void, DeviceError> defineGlyph(int slot, const std::array<std::uint8_t, 8>& rows,
                                                std::string_view fallback) override;
    // Applied at once when open; an I2C error is logged and the next show() re-initialises.
    void setBacklight(bool on) override;

    const Stats& stats() const { return stats_; }

private:
    tl::expected<void, DeviceError> begin();
    void end();
    tl::expected<void, DeviceError> openBus();
    bool initialise();
    bool uploadGlyph(int slot);
    bool send(std::uint8_t value);
    bool nibble(std::uint8_t value, bool rs);
    bool instruction(std::uint8_t byte);
    bool character(std::uint8_t byte);
    std::uint8_t port(std::uint8_t nibble, bool rs, bool en) const;
    std::uint8_t address(int row, int column) const;
    std::uint8_t following(std::uint8_t at) const;
    tl::unexpected<DeviceError> fail(const std::string& doing, int error);
    void recovered();

    Hd44780Config config_;
    Sys& sys_;
    Sleeper& sleeper_;
    std::string configError_;
    UniqueFd bus_;
    bool opened_ = false;
    bool ready_ = false; // initialised, and glass_ is what the controller holds
    bool backlight_ = true;
    std::optional<std::uint8_t> lastPort_; // what the PCF8574 drives now
    std::optional<std::uint8_t> cursor_;   // the DDRAM address counter, when known
    std::vector<std::uint8_t> glass_;
    std::array<std::optional<std::array<std::uint8_t, 8>>, 8> glyphs_;
    GlyphFallbacks fallbacks_;
    int failStreak_ = 0;
    Stats stats_;
};

} // namespace rangefinder::drivers
