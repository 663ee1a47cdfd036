// SPDX-License-Identifier: Apache-2.0
// Bit rows: their erosion (a line of 3 pixels, radius times, along rows; an AND across rows).
#include "app/vision/bit_mask.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>

namespace rangefinder::vision {
namespace {

constexpr std::uint64_t kAll = ~std::uint64_t(0);

// The bits of the last word of a row that lie past `width`.
std::uint64_t tailBits(int width) {
    return width % 64 == 0 ? 0 : kAll << (width % 64);
}

// What a square erodes or dilates with, and what lies outside the image for it.
struct Erosion {
    static constexpr std::uint64_t kOutside = kAll;
    static std::uint64_t join(std::uint64_t a, std::uint64_t b) { return a & b; }
};
struct Dilation {
    static constexpr std::uint64_t kOutside = 0;
    static std::uint64_t join(std::uint64_t a, std::uint64_t b) { return a | b; }
};

// One row eroded (dilated) by a (2 radius + 1)-pixel line: each step joins every bit with both
// of its neighbours.
template <class Op>
void lineRow(const std::uint64_t* in, std::uint64_t* out, int words, int width, int radius) {
    const std::uint64_t tail = tailBits(width);
    std::copy(in, in + words, out);
    out[words - 1] = (out[words - 1] & ~tail) | (tail & Op::kOutside);
    for (int step = 0; step < radius; ++step) {
        std::uint64_t previous = Op::kOutside;
        for (int i = 0; i < words; ++i) {
            const std::uint64_t word = out[i];
            const std::uint64_t next = i + 1 < words ? out[i + 1] : Op::kOutside;
            const std::uint64_t left = word << 1 | previous >> 63; // bit x: pixel x - 1
            const std::uint64_t right = word >> 1 | next << 63;    // bit x: pixel x + 1
            out[i] = Op::join(word, Op::join(left, right));
            previous = word;
        }
    }
    out[words - 1] &= ~tail;
}

// Along the rows, then across them (a row of the result joins 2 radius + 1 rows).
template <class Op> void square(const BitMask& src, int radius, BitMask& dst, BitMask& scratch) {
    const int words = src.words(), height = src.height();
    dst.resize(src.width(), height);
    if (radius <= 0) {
        std::copy(src.row(0), src.row(0) + std::size_t(words) * std::size_t(height), dst.row(0));
        return;
    }
    scratch.resize(src.width(), height);
    for (int y = 0; y < height; ++y) {
        if (src.rowEmpty(y)) // stays empty either way
            std::fill(scratch.row(y), scratch.row(y) + words, 0);
        else
            lineRow<Op>(src.row(y), scratch.row(y), words, src.width(), radius);
    }
    for (int y = 0; y < height; ++y) {
        std::uint64_t* out = dst.row(y);
        std::copy(scratch.row(y), scratch.row(y) + words, out);
        if (Op::kOutside != 0 && scratch.rowEmpty(y))
            continue; // an erosion of an empty row
        for (int k = std::max(0, y - radius); k <= std::min(height - 1, y + radius); ++k) {
            const std::uint64_t* in = scratch.row(k);
            for (int i = 0; i < words; ++i)
                out[i] = Op::join(out[i], in[i]);
        }
    }
}

} // namespace

void BitMask::resize(int width, int height) {
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("BitMask: empty size");
    width_ = width;
    height_ = height;
    words_ = (width + 63) / 64;
    bits_.resize(std::size_t(words_) * std::size_t(height));
}

bool BitMask::rowEmpty(int y) const {
    const std::uint64_t* r = row(y);
    return std::all_of(r, r + words_, [](std::uint64_t w) { return w == 0; });
}

cv::Mat BitMask::toMat() const {
    cv::Mat mask(height_, width_, CV_8U);
    for (int y = 0; y < height_; ++y) {
        auto* m = mask.ptr<std::uint8_t>(y);
        for (int x = 0; x < width_; ++x)
            m[x] = (row(y)[x / 64] >> (x % 64)) & 1 ? 255 : 0;
    }
    return mask;
}

BitMask BitMask::fromMat(const cv::Mat& mask) {
    if (mask.type() != CV_8U)
        throw std::invalid_argument("BitMask: the mask must be CV_8U");
    BitMask bits;
    bits.resize(mask.cols, mask.rows);
    for (int y = 0; y < mask.rows; ++y)
        packRow(mask.ptr<std::uint8_t>(y), mask.cols, bits.row(y));
    return bits;
}

void packRow(const std::uint8_t* bytes, int width, std::uint64_t* out) {
    int x = 0;
    for (; x + 64 <= width; x += 64)
        out[x / 64] = packBytes(bytes + x);
    if (x == width)
        return;
    std::uint8_t tail[64] = {};
    std::copy(bytes + x, bytes + width, tail);
    out[x / 64] = packBytes(tail);
}

int erosionRadius(int iterations, int kernelSize) {
    return std::max(iterations, 0) * (kernelSize / 2);
}

void erode(const BitMask& src, int radius, BitMask& dst, BitMask& scratch) {
    square<Erosion>(src, radius, dst, scratch);
}

void dilate(const BitMask& src, int radius, BitMask& dst, BitMask& scratch) {
    square<Dilation>(src, radius, dst, scratch);
}

std::uint64_t packBytes(const std::uint8_t* bytes) {
    static_assert(std::endian::native == std::endian::little);
    std::uint64_t word = 0;
    for (int i = 0; i < 8; ++i) {
        std::uint64_t eight;
        std::memcpy(&eight, bytes + 8 * i, 8);
        // Each byte's bits ORed into its lowest bit, then the eight lowest bits multiplied
        // into the top byte of the product, byte j to bit j.
        eight |= eight >> 4;
        eight |= eight >> 2;
        eight |= eight >> 1;
        word |= ((eight & 0x0101010101010101u) * 0x0102040810204080u) >> 56 << (8 * i);
    }
    return word;
}

} // namespace rangefinder::vision
