// SPDX-License-Identifier: Apache-2.0
// A binary image as rows of 64-bit words, and its erosion and dilation by a square on them.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace rangefinder::vision {

// Bit x % 64 of word x / 64 of row y is pixel (x, y); the bits past the width are 0.
class BitMask {
public:
    // Resizes to width x height (contents unspecified), reusing the buffer when it is big enough.
    void resize(int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }
    int words() const { return words_; } // per row
    std::uint64_t* row(int y) { return bits_.data() + std::size_t(y) * std::size_t(words_); }
    const std::uint64_t* row(int y) const {
        return bits_.data() + std::size_t(y) * std::size_t(words_);
    }
    bool rowEmpty(int y) const;

    cv::Mat toMat() const;                       // CV_8U, 255 on the set pixels
    static BitMask fromMat(const cv::Mat& mask); // a CV_8U mask: nonzero pixels set

private:
    int width_ = 0, height_ = 0, words_ = 0;
    std::vector<std::uint64_t> bits_;
};

// Calls run(from, to) for each run of set pixels [from, to) of a row, left to right.
template <class Run> void forEachRun(const std::uint64_t* row, int words, int width, Run&& run) {
    std::uint64_t carry = 0; // pixel x - 1; the outside is not set
    int start = -1;
    for (int i = 0; i < words; ++i) {
        // A set bit wherever a pixel differs from the one before it: a run starts or ends.
        std::uint64_t edges = row[i] ^ (row[i] << 1 | carry);
        carry = row[i] >> 63;
        for (; edges != 0; edges &= edges - 1) {
            const int x = 64 * i + std::countr_zero(edges);
            if (start < 0) {
                start = x;
            } else {
                run(start, x);
                start = -1;
            }
        }
    }
    if (start >= 0)
        run(start, width);
}

// How far the erosion of the settings reaches: `iterations` erosions by a kernelSize x
// kernelSize square are one erosion by a square of this radius (what cv::erode does too).
int erosionRadius(int iterations, int kernelSize);

// Erodes `src` by a (2 radius + 1)-pixel square into `dst`; pixels outside the image count as
// set, as cv::erode's default border, so a blob cut by the border keeps touching it.
// `scratch` holds the rows eroded horizontally.
void erode(const BitMask& src, int radius, BitMask& dst, BitMask& scratch);

// Dilates `src` by a (2 radius + 1)-pixel square: dst has the pixels within chessboard
// distance `radius` of a set pixel of src. Pixels outside the image count as clear.
void dilate(const BitMask& src, int radius, BitMask& dst, BitMask& scratch);

// 64 bytes to 64 bits: bit i is set when bytes[i] is not 0.
std::uint64_t packBytes(const std::uint8_t* bytes);
// A row of `width` bytes to (width + 63) / 64 words, as packBytes (bits past width clear).
void packRow(const std::uint8_t* bytes, int width, std::uint64_t* out);

} // namespace rangefinder::vision
