// SPDX-License-Identifier: Apache-2.0
// Pcf8574Pins: which PCF8574 port bit drives which HD44780 pin on an I2C LCD backpack.
#pragma once

#include <array>
#include <cstdint>

namespace rangefinder::drivers {

// The common backpacks (the blue "LCM1602 IIC" boards at 0x27/0x3F) wire P0=RS P1=RW
// P2=EN P3=backlight (high = on) P4-P7=D4-D7; others differ, so every bit is a setting.
struct Pcf8574Pins {
    int rs = 0;
    int rw = 1;
    int en = 2;
    int backlight = 3;
    std::array<int, 4> data{4, 5, 6, 7}; // D4, D5, D6, D7
    bool backlightActiveLow = false;

    static constexpr std::uint8_t bit(int pin) { return static_cast<std::uint8_t>(1u << pin); }

    // Each pin 0-7 and no pin used twice.
    constexpr bool valid() const {
        unsigned used = 0;
        for (int pin : {rs, rw, en, backlight, data[0], data[1], data[2], data[3]}) {
            if (pin < 0 || pin > 7 || (used & (1u << pin)))
                return false;
            used |= 1u << pin;
        }
        return true;
    }
};

} // namespace rangefinder::drivers
