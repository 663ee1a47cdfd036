// SPDX-License-Identifier: Apache-2.0
// Glyphs: the custom 5x8 CGRAM characters rangefinder shows (+-, camera, battery levels).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace rangefinder::drivers {

// Rows top to bottom, bit 4 the left pixel; `fallback` is the single-width UTF-8 character
// a terminal prints for it and the one text uses to ask for it (see toCells).
struct Glyph {
    std::array<std::uint8_t, 8> rows;
    std::string_view fallback;
};

inline constexpr Glyph kPlusMinus{{
                                      0b00100, //   #
                                      0b00100, //   #
                                      0b11111, // #####
                                      0b00100, //   #
                                      0b00100, //   #
                                      0b00000, //
                                      0b11111, // #####
                                      0b00000, //
                                  },
                                  "±"};

inline constexpr Glyph kCamera{{
                                   0b00000, //
                                   0b01100, //  ##
                                   0b11111, // #####
                                   0b10001, // #   #
                                   0b10101, // # # #
                                   0b10001, // #   #
                                   0b11111, // #####
                                   0b00000, //
                               },
                               "▣"};

inline constexpr Glyph kBatteryFull{{
                                        0b01110, //  ###
                                        0b11111, // #####
                                        0b11111, // #####
                                        0b11111, // #####
                                        0b11111, // #####
                                        0b11111, // #####
                                        0b11111, // #####
                                        0b11111, // #####
                                    },
                                    "▮"};

inline constexpr Glyph kBatteryHalf{{
                                        0b01110, //  ###
                                        0b11111, // #####
                                        0b10001, // #   #
                                        0b10001, // #   #
                                        0b11111, // #####
                                        0b11111, // #####
                                        0b11111, // #####
                                        0b11111, // #####
                                    },
                                    "◧"};

inline constexpr Glyph kBatteryEmpty{{
                                         0b01110, //  ###
                                         0b11111, // #####
                                         0b10001, // #   #
                                         0b10001, // #   #
                                         0b10001, // #   #
                                         0b10001, // #   #
                                         0b10001, // #   #
                                         0b11111, // #####
                                     },
                                     "▯"};

// The set the appliance defines at start, in slot order 0-4 (slot = index).
inline constexpr std::array<Glyph, 5> kStandardGlyphs{kPlusMinus, kCamera, kBatteryFull,
                                                      kBatteryHalf, kBatteryEmpty};

} // namespace rangefinder::drivers
