// SPDX-License-Identifier: Apache-2.0
// Hd44780Lcd: the 4-bit initialisation, nibble writes over SMBus, and the changed-cell update.
#include "drivers/lcd/hd44780_lcd.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>

#include <fcntl.h>

#include "base/core/errno_text.h"
#include "base/log/log.h"
#include "drivers/lcd/i2c_dev.h"

namespace rangefinder::drivers {
namespace {

using namespace std::chrono_literals;

// Instructions (HD44780U datasheet, table 6).
constexpr std::uint8_t kClearDisplay = 0x01;
constexpr std::uint8_t kEntryModeIncrement = 0x06; // I/D=1, no display shift
constexpr std::uint8_t kDisplayOff = 0x08;
constexpr std::uint8_t kDisplayOn = 0x0C;       // cursor and blink off
constexpr std::uint8_t kFunctionSet4Bit = 0x20; // DL=0, 5x8 dots
constexpr std::uint8_t kTwoLines = 0x08;        // N=1
constexpr std::uint8_t kSetCgramAddress = 0x40;
constexpr std::uint8_t kSetDdramAddress = 0x80;

// Waits of the initialisation by instruction (figure 24), each the datasheet's minimum
// plus a margin for a slow oscillator.
constexpr auto kPowerOnWait = 50ms;            // > 40 ms after VCC reaches 2.7 V
constexpr auto kFirstFunctionSetWait = 4500us; // > 4.1 ms
constexpr auto kSecondFunctionSetWait = 150us; // > 100 us
constexpr auto kClearWait = 2ms;               // 1.52 ms at 270 kHz

std::string hintFor(int error, int address) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", address);
    switch (error) {
    case EREMOTEIO:
    case ENXIO:
        return std::string("no ACK from ") + hex +
               ": LCD unplugged, unpowered or at another address (backpacks use 0x27 or 0x3F)";
    case ENODEV:
        return "the I2C adapter or device is gone";
    case EIO:
        return "bus error";
    case ENOENT:
        return "no such I2C bus (i2c-dev loaded? dtparam=i2c_arm=on?)";
    case EACCES:
        return "permission denied (is the service user in group i2c?)";
    case EBUSY:
        return std::string("a kernel driver has claimed ") + hex;
    case ETIMEDOUT:
        return "the bus timed out (SDA/SCL stuck?)";
    default:
        return {};
    }
}

} // namespace

Hd44780Lcd::Hd44780Lcd(Hd44780Config config, Sys& sys, Sleeper& sleeper)
    : config_(std::move(config)), sys_(sys), sleeper_(sleeper) {
    if (config_.rows != 1 && config_.rows != 2 && config_.rows != 4)
        configError_ = "rows must be 1, 2 or 4";
    else if (config_.columns < 1 || config_.columns > (config_.rows == 4 ? 20 : 40))
        configError_ = "columns must be 1-40 (1-20 with 4 rows)";
    else if (config_.address < 0x03 || config_.address > 0x77)
        configError_ = "the I2C address must be 0x03-0x77";
    else if (!config_.pins.valid())
        configError_ = "the PCF8574 pin mapping must use each of P0-P7 once";
    glass_.assign(
        static_cast<std::size_t>(config_.rows) * static_cast<std::size_t>(config_.columns), ' ');
}

std::string Hd44780Lcd::name() const {
    char address[8];
    std::snprintf(address, sizeof address, "0x%02X", config_.address);
    return "hd44780 " + config_.device + " " + address;
}

tl::expected<void, DeviceError> Hd44780Lcd::open() {
    opened_ = true;
    ready_ = false;
    auto r = begin();
    if (r) {
        log::get(log::Category::Lcd)
            ->info("{}: {}x{} ready", name(), config_.columns, config_.rows);
        recovered();
    }
    end();
    return r;
}

tl::expected<void, DeviceError> Hd44780Lcd::show(const std::vector<std::string>& lines) {
    opened_ = true;
    if (auto r = begin(); !r)
        return r;
    for (int row = 0; row < config_.rows; ++row) {
        const std::string_view text =
            static_cast<std::size_t>(row) < lines.size() ? std::string_view(lines[row]) : "";
        const std::vector<std::uint8_t> cells = toCells(text, config_.columns, fallbacks_);
        for (int column = 0; column < config_.columns; ++column) {
            const std::uint8_t code = cells[static_cast<std::size_t>(column)];
            std::uint8_t& onGlass =
                glass_[static_cast<std::size_t>(row) * static_cast<std::size_t>(config_.columns) +
                       static_cast<std::size_t>(column)];
            if (code == onGlass)
                continue;
            const std::uint8_t at = address(row, column);
            if (cursor_ != at && !instruction(kSetDdramAddress | at))
                return fail("moving the cursor", errno);
            if (!character(code))
                return fail("writing a character", errno);
            onGlass = code;
            cursor_ = following(at);
            ++stats_.cellsWritten;
        }
    }
    recovered();
    end();
    return {};
}

tl::expected<void, DeviceError> Hd44780Lcd::defineGlyph(int slot,
                                                        const std::array<std::uint8_t, 8>& rows,
                                                        std::string_view fallback) {
    if (slot < 0 || slot > 7)
        return tl::unexpected(
            DeviceError{DeviceError::Kind::Invalid, EINVAL,
                        name() + ": glyph slot " + std::to_string(slot) + " is not 0-7"});
    std::array<std::uint8_t, 8> masked{};
    for (std::size_t i = 0; i < rows.size(); ++i)
        masked[i] = rows[i] & 0x1F;
    glyphs_[static_cast<std::size_t>(slot)] = masked;
    fallbacks_[static_cast<std::size_t>(slot)] = std::string(fallback);
    if (!opened_)
        return {}; // open() uploads it with the others
    const auto initialisations = stats_.initialisations;
    if (auto r = begin(); !r)
        return r;
    if (stats_.initialisations == initialisations && !uploadGlyph(slot))
        return fail("defining a glyph", errno);
    recovered();
    end();
    return {};
}

void Hd44780Lcd::setBacklight(bool on) {
    backlight_ = on;
    if (!opened_)
        return;
    if (!begin())
        return;
    const std::uint8_t light = Pcf8574Pins::bit(config_.pins.backlight);
    const bool high = on != config_.pins.backlightActiveLow;
    if (!send(static_cast<std::uint8_t>(high ? (*lastPort_ | light) : (*lastPort_ & ~light)))) {
        (void)fail("switching the backlight", errno); // logged; setBacklight reports nothing
        return;
    }
    recovered();
    end();
}

tl::expected<void, DeviceError> Hd44780Lcd::begin() {
    if (!configError_.empty())
        return tl::unexpected(
            DeviceError{DeviceError::Kind::Invalid, EINVAL, name() + ": " + configError_});
    if (!bus_) {
        if (auto r = openBus(); !r)
            return r;
    }
    if (!ready_ && !initialise())
        return fail("initialising", errno);
    return {};
}

void Hd44780Lcd::end() {
    if (!config_.keepOpen)
        bus_.reset();
}

tl::expected<void, DeviceError> Hd44780Lcd::openBus() {
    const int fd = sys_.open(config_.device.c_str(), O_RDWR);
    if (fd < 0)
        return fail("opening", errno);
    UniqueFd bus(sys_, fd);
    unsigned long functions = 0;
    if (i2c::functions(sys_, fd, functions) == 0 && !(functions & i2c::kFuncSmbusWriteByte))
        return fail("the adapter cannot do SMBus send-byte", EOPNOTSUPP);
    if (i2c::setAddress(sys_, fd, config_.address) < 0)
        return fail("selecting the address", errno);
    bus_ = std::move(bus);
    return {};
}

bool Hd44780Lcd::initialise() {
    ready_ = false;
    lastPort_.reset();
    cursor_.reset();
    // The PCF8574 powers up with every pin high, EN included: bring EN low first, then give
    // a just-powered controller its power-on time.
    if (!send(port(0, false, false)))
        return false;
    sleeper_.sleepFor(kPowerOnWait);
    // Whatever mode the controller is in (8-bit after power-on, or 4-bit and possibly
    // half-way through a byte after an interrupted update), three 0x3 nibbles leave it in
    // 8-bit mode and 0x2 then switches it to 4-bit with the nibble phase known.
    if (!nibble(0x3, false))
        return false;
    sleeper_.sleepFor(kFirstFunctionSetWait);
    if (!nibble(0x3, false))
        return false;
    sleeper_.sleepFor(kSecondFunctionSetWait);
    if (!nibble(0x3, false) || !nibble(0x2, false))
        return false;
    const std::uint8_t lines = config_.rows > 1 ? kTwoLines : 0;
    if (!instruction(kFunctionSet4Bit | lines) || !instruction(kDisplayOff))
        return false;
    for (int slot = 0; slot < 8; ++slot)
        if (glyphs_[static_cast<std::size_t>(slot)] && !uploadGlyph(slot))
            return false;
    if (!instruction(kClearDisplay))
        return false;
    sleeper_.sleepFor(kClearWait);
    if (!instruction(kEntryModeIncrement) || !instruction(kDisplayOn))
        return false;
    std::fill(glass_.begin(), glass_.end(), ' ');
    cursor_ = 0; // clear leaves the address counter at 0
    ready_ = true;
    ++stats_.initialisations;
    return true;
}

bool Hd44780Lcd::uploadGlyph(int slot) {
    if (!instruction(static_cast<std::uint8_t>(kSetCgramAddress | (slot << 3))))
        return false;
    cursor_.reset(); // the address counter now points into CGRAM
    for (std::uint8_t row : *glyphs_[static_cast<std::size_t>(slot)])
        if (!character(row))
            return false;
    return true;
}

bool Hd44780Lcd::send(std::uint8_t value) {
    if (!bus_) {
        errno = EBADF;
        return false;
    }
    if (i2c::sendByte(sys_, bus_.get(), value) < 0)
        return false;
    lastPort_ = value;
    ++stats_.bytes;
    return true;
}

bool Hd44780Lcd::nibble(std::uint8_t value, bool rs) {
    const std::uint8_t idle = port(value, rs, false);
    const std::uint8_t control =
        Pcf8574Pins::bit(config_.pins.rs) | Pcf8574Pins::bit(config_.pins.rw);
    if ((!lastPort_ || ((*lastPort_ ^ idle) & control)) && !send(idle))
        return false;
    return send(port(value, rs, true)) && send(idle);
}

bool Hd44780Lcd::instruction(std::uint8_t byte) {
    return nibble(byte >> 4, false) && nibble(byte & 0x0F, false);
}

bool Hd44780Lcd::character(std::uint8_t byte) {
    return nibble(byte >> 4, true) && nibble(byte & 0x0F, true);
}

std::uint8_t Hd44780Lcd::port(std::uint8_t nibble, bool rs, bool en) const {
    const Pcf8574Pins& p = config_.pins;
    std::uint8_t value = 0;
    for (int i = 0; i < 4; ++i)
        if (nibble & (1 << i))
            value |= Pcf8574Pins::bit(p.data[static_cast<std::size_t>(i)]);
    if (rs)
        value |= Pcf8574Pins::bit(p.rs);
    if (en)
        value |= Pcf8574Pins::bit(p.en);
    if (backlight_ != p.backlightActiveLow)
        value |= Pcf8574Pins::bit(p.backlight);
    return value; // RW stays low: the driver never reads
}

std::uint8_t Hd44780Lcd::address(int row, int column) const {
    // Rows 0 and 1 start at 0x00 and 0x40; rows 2 and 3 of a 4-row display continue them.
    if (config_.rows == 1)
        return static_cast<std::uint8_t>(column);
    return static_cast<std::uint8_t>((row % 2) * 0x40 + (row / 2) * config_.columns + column);
}

std::uint8_t Hd44780Lcd::following(std::uint8_t at) const {
    if (config_.rows == 1)
        return static_cast<std::uint8_t>(at == 0x4F ? 0x00 : at + 1);
    return static_cast<std::uint8_t>(at == 0x27 ? 0x40 : at == 0x67 ? 0x00 : at + 1);
}

tl::unexpected<DeviceError> Hd44780Lcd::fail(const std::string& doing, int error) {
    ready_ = false;
    lastPort_.reset();
    cursor_.reset();
    bus_.reset();
    ++stats_.failures;
    std::string message = name() + ": " + doing + ": " + core::errnoText(error);
    if (const std::string hint = hintFor(error, config_.address); !hint.empty())
        message += " (" + hint + ")";
    // The first failure of a run is a warning; repeats while it stays broken are debug.
    if (failStreak_++ == 0)
        log::get(log::Category::Lcd)->warn("{}; retrying at the next update", message);
    else
        log::get(log::Category::Lcd)->debug("{} (failure {} in a row)", message, failStreak_);
    return tl::unexpected(deviceError(error, message));
}

void Hd44780Lcd::recovered() {
    if (failStreak_ > 0)
        log::get(log::Category::Lcd)
            ->info("{}: working again after {} failed attempts", name(), failStreak_);
    failStreak_ = 0;
}

} // namespace rangefinder::drivers
