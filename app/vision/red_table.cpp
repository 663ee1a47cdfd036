// SPDX-License-Identifier: Apache-2.0
// The red table: made by running toHsv + redMask over every colour, read 16 or 32 pixels a step.
#include "app/vision/red_table.h"

#include <algorithm>
#include <bit>
#include <mutex>

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>

#include "app/vision/bit_mask.h"

namespace rangefinder::vision {
namespace {

constexpr std::size_t kWords = (std::size_t(1) << 24) / 64;

// A 256 x 256 image of the colours (c0, c1, c2) for every c1 (row) and c2 (column); c0 is
// written by setChunk.
cv::Mat colourChunk(core::PixelFormat format) {
    cv::Mat chunk(256, 256, format == core::PixelFormat::Bgr ? CV_8UC3 : CV_8UC2);
    for (int c1 = 0; c1 < 256; ++c1) {
        auto* p = chunk.ptr<std::uint8_t>(c1);
        for (int c2 = 0; c2 < 256; ++c2) {
            if (format == core::PixelFormat::Bgr) {
                p[3 * c2 + 1] = std::uint8_t(c1);
                p[3 * c2 + 2] = std::uint8_t(c2);
            } else { // Y0 U Y1 V: both pixels of a pair have this U (c0) and V (c1)
                p[2 * c2] = std::uint8_t(c2);
                if (c2 % 2 == 1)
                    p[2 * c2 + 1] = std::uint8_t(c1);
            }
        }
    }
    return chunk;
}

void setChunk(cv::Mat& chunk, core::PixelFormat format, int c0) {
    const bool bgr = format == core::PixelFormat::Bgr;
    const int first = bgr ? 0 : 1, step = bgr ? 3 : 4, count = bgr ? 256 : 128; // B, or U
    for (int c1 = 0; c1 < 256; ++c1) {
        std::uint8_t* p = chunk.ptr<std::uint8_t>(c1) + first;
        for (int i = 0; i < count; ++i)
            p[i * step] = std::uint8_t(c0);
    }
}

ColourKey yuyvKey(const std::uint8_t* row, int x) {
    const std::uint8_t* pair = row + 4 * (x / 2);
    return colourKey(pair[1], pair[3], row[2 * x]);
}

} // namespace

RedTable::RedTable(core::PixelFormat format, const RedThreshold& red)
    : format_(format), red_(red), bits_(kWords) {
    fill();
}

void RedTable::fill() {
    cv::Mat chunk = colourChunk(format_), hsv, bgr, mask, scratch;
    for (int c0 = 0; c0 < 256; ++c0) {
        setChunk(chunk, format_, c0);
        toHsv(chunk, format_, hsv, bgr);
        redMask(hsv, red_, mask, scratch);
        for (int c1 = 0; c1 < 256; ++c1) {
            const ColourKey rowKey = colourKey(std::uint8_t(c0), std::uint8_t(c1), 0);
            std::uint64_t* words = &bits_[rowKey / 64];
            for (int w = 0; w < 4; ++w)
                words[w] = packBytes(mask.ptr<std::uint8_t>(c1) + 64 * w);
            widenToRow(rowKey, words);
        }
    }
}

// The ranges include the first and the last red colour of these 256 (c2 = 0..255).
void RedTable::widenToRow(ColourKey rowKey, const std::uint64_t* words) {
    for (int w = 0; w < 4; ++w)
        if (words[w] != 0) {
            widen(rowKey | ColourKey(64 * w + std::countr_zero(words[w])));
            break;
        }
    for (int w = 3; w >= 0; --w)
        if (words[w] != 0) {
            widen(rowKey | ColourKey(64 * w + 63 - std::countl_zero(words[w])));
            break;
        }
}

void RedTable::widen(ColourKey key) {
    for (int c = 0; c < 3; ++c) {
        const auto v = std::uint8_t(key >> (16 - 8 * c));
        lo_[c] = std::min(lo_[c], v);
        hi_[c] = std::max(hi_[c], v);
    }
}

void RedTable::set(ColourKey key, bool red) {
    const std::uint64_t bit = std::uint64_t(1) << (key & 63);
    bits_[key >> 6] = red ? bits_[key >> 6] | bit : bits_[key >> 6] & ~bit;
    if (red)
        widen(key); // a cleared entry leaves the ranges wide enough
}

std::shared_ptr<const RedTable> RedTable::shared(core::PixelFormat format,
                                                 const RedThreshold& red) {
    static std::mutex mutex;
    static std::vector<std::weak_ptr<const RedTable>> tables;
    std::lock_guard lock(mutex);
    std::erase_if(tables, [](const auto& t) { return t.expired(); });
    for (const auto& weak : tables)
        if (auto table = weak.lock(); table->format() == format && table->threshold() == red)
            return table;
    auto table = std::make_shared<const RedTable>(format, red);
    tables.push_back(table);
    return table;
}

void RedTable::classifyRow(const std::uint8_t* row, int width, std::uint64_t* out) const {
    std::fill(out, out + (width + 63) / 64, 0);
    if (lo_[0] > hi_[0])
        return; // nothing is red
    if (format_ == core::PixelFormat::Bgr)
        classifyBgr(row, width, out);
    else
        classifyYuyv(row, width, out);
}

#if CV_SIMD128
// Bit j of the result: byte j of the 16 x n bytes at p lies in [lo_j, hi_j] of the patterns.
template <int N>
std::uint64_t bytesInside(const std::uint8_t* p, const cv::v_uint8x16 (&lo)[N],
                          const cv::v_uint8x16 (&hi)[N]) {
    std::uint64_t mask = 0;
#pragma GCC unroll 4
    for (int i = 0; i < N; ++i) {
        const cv::v_uint8x16 q = cv::v_load(p + 16 * i);
        // Saturating: both differences are 0 only inside the range.
        const cv::v_uint8x16 outside = (q - hi[i]) | (lo[i] - q);
        mask |= std::uint64_t(unsigned(cv::v_signmask(outside == cv::v_setzero_u8()))) << (16 * i);
    }
    return mask;
}
#endif

void RedTable::classifyBgr(const std::uint8_t* row, int width, std::uint64_t* out) const {
    int x = 0;
#if CV_SIMD128
    // 16 pixels (48 bytes) a step; the ranges repeat every 3 bytes (B, G, R).
    cv::v_uint8x16 lo[3], hi[3];
    for (int i = 0; i < 3; ++i) {
        std::uint8_t l[16], h[16];
        for (int j = 0; j < 16; ++j) {
            l[j] = lo_[(16 * i + j) % 3];
            h[j] = hi_[(16 * i + j) % 3];
        }
        lo[i] = cv::v_load(l);
        hi[i] = cv::v_load(h);
    }
    constexpr std::uint64_t kPixels = 0x249249249249ull; // bit 3 i: pixel i's B
    for (; x + 16 <= width; x += 16) {
        const std::uint64_t m = bytesInside(row + 3 * x, lo, hi);
        std::uint64_t candidates = m & (m >> 1) & (m >> 2) & kPixels; // B, G and R inside
        if (candidates == 0)
            continue;
        std::uint64_t bits = 0;
        for (; candidates != 0; candidates &= candidates - 1) {
            const int i = std::countr_zero(candidates) / 3;
            const std::uint8_t* p = row + 3 * (x + i);
            bits |= std::uint64_t(isRed(colourKey(p[0], p[1], p[2]))) << i;
        }
        out[x / 64] |= bits << (x % 64);
    }
#endif
    for (; x < width; ++x) {
        const std::uint8_t* p = row + 3 * x;
        out[x / 64] |= std::uint64_t(isRed(colourKey(p[0], p[1], p[2]))) << (x % 64);
    }
}

void RedTable::classifyYuyv(const std::uint8_t* row, int width, std::uint64_t* out) const {
    int x = 0;
#if CV_SIMD128
    // 32 pixels (64 bytes: Y0 U Y1 V per pair) a step.
    const auto lane = [](int y0, int u, int y1, int v) {
        return cv::v_reinterpret_as_u8(
            cv::v_setall_u32(unsigned(y0 | u << 8 | y1 << 16 | v << 24)));
    };
    const cv::v_uint8x16 lo1 = lane(lo_[2], lo_[0], lo_[2], lo_[1]),
                         hi1 = lane(hi_[2], hi_[0], hi_[2], hi_[1]),
                         chromaLo = lane(0, lo_[0], 0, lo_[1]),
                         chromaHi = lane(255, hi_[0], 255, hi_[1]);
    const cv::v_uint8x16 lo[4] = {lo1, lo1, lo1, lo1}, hi[4] = {hi1, hi1, hi1, hi1};
    const cv::v_uint32x4 none = cv::v_setzero_u32();
    constexpr std::uint64_t kPairs = 0x1111111111111111ull; // bit 4 k: pair k's Y0
    for (; x + 32 <= width; x += 32) {
        // First the common case cheaply: no pair with both U and V inside their ranges.
        const std::uint8_t* p = row + 2 * x;
        auto chromaInside = [&](int i) {
            const cv::v_uint8x16 q = cv::v_load(p + 16 * i);
            return cv::v_reinterpret_as_u32((q - chromaHi) | (chromaLo - q)) == none;
        };
        if (!cv::v_check_any((chromaInside(0) | chromaInside(1)) |
                             (chromaInside(2) | chromaInside(3))))
            continue;
        const std::uint64_t m = bytesInside(p, lo, hi);
        const std::uint64_t chroma = (m >> 1) & (m >> 3) & kPairs; // U and V inside
        const std::uint64_t even = m & chroma, odd = (m >> 2) & chroma;
        std::uint64_t bits = 0;
        for (std::uint64_t pairs = even | odd; pairs != 0; pairs &= pairs - 1) {
            const int k = std::countr_zero(pairs) / 4; // pixels 2 k and 2 k + 1
            const std::uint8_t* pair = p + 4 * k;
            const ColourKey uv = colourKey(pair[1], pair[3], 0);
            bits |= std::uint64_t(isRed(uv | pair[0])) << (2 * k) |
                    std::uint64_t(isRed(uv | pair[2])) << (2 * k + 1);
        }
        out[x / 64] |= bits << (x % 64);
    }
#endif
    for (; x < width; ++x)
        out[x / 64] |= std::uint64_t(isRed(yuyvKey(row, x))) << (x % 64);
}

} // namespace rangefinder::vision
