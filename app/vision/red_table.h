// SPDX-License-Identifier: Apache-2.0
// Which colours are red: one bit for each of the 2^24 colours of a pixel format, from redMask.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "app/vision/red_mask.h"
#include "app/vision/settings.h"

namespace rangefinder::vision {

// One pixel's colour as 24 bits, three channels c0 << 16 | c1 << 8 | c2. BGR: b, g, r. YUYV:
// the U and V of the pixel's pair and its own Y (u, v, y), which is all OpenCV's YUYV->BGR
// conversion of that pixel depends on.
using ColourKey = std::uint32_t;
constexpr ColourKey colourKey(std::uint8_t c0, std::uint8_t c1, std::uint8_t c2) {
    return ColourKey(c0) << 16 | ColourKey(c1) << 8 | c2;
}

// toHsv + redMask answered for every colour of a format (2 MiB), so that classifying a frame
// is one lookup per pixel that agrees with the OpenCV path bit for bit: the table is made by
// running that path over all the colours. Immutable once made, except by set().
class RedTable {
public:
    // Takes about a fifth of a second of one core (tests/bench/vision_bench).
    RedTable(core::PixelFormat format, const RedThreshold& red);

    // The table for `format` and `red`, made on the first call and shared by every caller
    // while one of them holds it (the two cameras' detectors).
    static std::shared_ptr<const RedTable> shared(core::PixelFormat format,
                                                  const RedThreshold& red);

    core::PixelFormat format() const { return format_; }
    const RedThreshold& threshold() const { return red_; }
    bool isRed(ColourKey key) const { return (bits_[key >> 6] >> (key & 63)) & 1; }
    // Changes one entry; for the tests that show a wrong entry is caught.
    void set(ColourKey key, bool red);

    // Classifies the `width` pixels of one row of a frame of this format: bit x % 64 of
    // out[x / 64] is set when pixel x is red, bits past `width` are cleared.
    void classifyRow(const std::uint8_t* row, int width, std::uint64_t* out) const;

private:
    void fill();
    void widen(ColourKey key); // the channel ranges include `key`
    void widenToRow(ColourKey rowKey, const std::uint64_t* words);
    void classifyBgr(const std::uint8_t* row, int width, std::uint64_t* out) const;
    void classifyYuyv(const std::uint8_t* row, int width, std::uint64_t* out) const;

    core::PixelFormat format_;
    RedThreshold red_;
    std::vector<std::uint64_t> bits_; // bit `key` of the 2^24
    // The range of each channel (c0, c1, c2) over the red colours: a pixel outside it is not
    // red, which lets a block of pixels with none inside skip the lookups. lo > hi: no red.
    std::array<std::uint8_t, 3> lo_{255, 255, 255}, hi_{0, 0, 0};
};

} // namespace rangefinder::vision
