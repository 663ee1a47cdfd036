// SPDX-License-Identifier: Apache-2.0
// Tests of the red table: every colour as redMask says, rows classified as the lookups say.
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "app/vision/red_table.h"

namespace rangefinder::vision {
namespace {

using core::PixelFormat;

// All 2^24 colours of `format` in a 4096 x 4096 frame, in a shuffled order unlike the
// table's own layout: pixel i has colour key order[i].
cv::Mat everyColour(PixelFormat format, std::vector<ColourKey>& order) {
    order.resize(std::size_t(1) << 24);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), std::mt19937(15));
    if (format == PixelFormat::Yuyv) // a pair shares its U and V: keys come in (Y, Y ^ 1) twos
        for (std::size_t i = 0; i < order.size(); i += 2)
            order[i + 1] = order[i] ^ 1;
    cv::Mat frame(4096, 4096, format == PixelFormat::Bgr ? CV_8UC3 : CV_8UC2);
    for (int y = 0; y < 4096; ++y) {
        std::uint8_t* p = frame.ptr<std::uint8_t>(y);
        for (int x = 0; x < 4096; ++x) {
            const ColourKey k = order[std::size_t(y) * 4096 + std::size_t(x)];
            if (format == PixelFormat::Bgr) {
                p[3 * x] = std::uint8_t(k >> 16);
                p[3 * x + 1] = std::uint8_t(k >> 8);
                p[3 * x + 2] = std::uint8_t(k);
            } else {
                p[2 * x] = std::uint8_t(k);
                p[2 * x + 1] = std::uint8_t(x % 2 == 0 ? k >> 16 : k >> 8);
            }
        }
    }
    return frame;
}

void expectEveryColourAsRedMask(PixelFormat format, const RedThreshold& red) {
    std::vector<ColourKey> order;
    const cv::Mat frame = everyColour(format, order);
    cv::Mat hsv, bgr, mask, scratch;
    toHsv(frame, format, hsv, bgr);
    redMask(hsv, red, mask, scratch);
    const RedTable table(format, red);
    std::vector<std::uint64_t> bits(64);
    long wrong = 0, reds = 0;
    for (int y = 0; y < 4096; ++y) {
        table.classifyRow(frame.ptr<std::uint8_t>(y), 4096, bits.data());
        const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
        for (int x = 0; x < 4096; ++x) {
            const bool expected = m[x] != 0;
            reds += expected;
            wrong += table.isRed(order[std::size_t(y) * 4096 + std::size_t(x)]) != expected;
            wrong += bool((bits[x / 64] >> (x % 64)) & 1) != expected;
        }
    }
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(reds, 0);
}

TEST(TheRedTable, AgreesWithRedMaskOnEveryBgrColour) {
    expectEveryColourAsRedMask(PixelFormat::Bgr, {});
}

TEST(TheRedTable, AgreesWithRedMaskOnEveryYuyvColour) {
    expectEveryColourAsRedMask(PixelFormat::Yuyv, {});
}

TEST(TheRedTable, AgreesWithRedMaskOnOtherThresholds) {
    RedThreshold wide;
    wide.hueLowMax = 25;
    wide.hueHighMin = 120;
    wide.satMin = 40;
    wide.valMin = 20;
    wide.valMax = 255;
    expectEveryColourAsRedMask(PixelFormat::Yuyv, wide);
}

TEST(TheRedTable, ClassifiesRowsOfAnyWidthAsItsLookupsSay) {
    const RedTable bgrTable(PixelFormat::Bgr, {}), yuyvTable(PixelFormat::Yuyv, {});
    std::mt19937 rng(15);
    std::vector<std::uint64_t> bits(40);
    for (int i = 0; i < 300; ++i) {
        const bool yuyv = i % 2 == 1;
        const int width = (int(rng() % 1300) + 1) & (yuyv ? ~1 : ~0);
        if (width == 0)
            continue;
        cv::Mat row(1, width, yuyv ? CV_8UC2 : CV_8UC3);
        // Mostly ruby and paper, so both the skipped blocks and the looked-up ones occur.
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < row.channels(); ++c)
                row.ptr<std::uint8_t>()[row.channels() * x + c] =
                    std::uint8_t(rng() % 4 == 0 ? rng() : (rng() % 2 ? 128 + c * 40 : 30 + c));
        const RedTable& table = yuyv ? yuyvTable : bgrTable;
        bits.assign(bits.size(), ~std::uint64_t(0));
        table.classifyRow(row.ptr<std::uint8_t>(), width, bits.data());
        const std::uint8_t* p = row.ptr<std::uint8_t>();
        for (int x = 0; x < (width + 63) / 64 * 64; ++x) {
            bool expected = false;
            if (x < width)
                expected =
                    yuyv ? table.isRed(colourKey(p[4 * (x / 2) + 1], p[4 * (x / 2) + 3], p[2 * x]))
                         : table.isRed(colourKey(p[3 * x], p[3 * x + 1], p[3 * x + 2]));
            ASSERT_EQ(bool((bits[x / 64] >> (x % 64)) & 1), expected) << width << " at " << x;
        }
    }
}

TEST(TheRedTable, IsSharedBetweenDetectorsOfTheSameThresholds) {
    const auto a = RedTable::shared(PixelFormat::Yuyv, {});
    const auto b = RedTable::shared(PixelFormat::Yuyv, {});
    RedThreshold other;
    other.satMin = 100;
    EXPECT_EQ(a, b);
    EXPECT_NE(a, RedTable::shared(PixelFormat::Yuyv, other));
    EXPECT_NE(a, RedTable::shared(PixelFormat::Bgr, {}));
}

TEST(TheRedTable, ClassifiesAnEntryChangedBySetEvenOutsideTheRedColoursRanges) {
    RedTable table(PixelFormat::Bgr, {});
    const cv::Mat white(1, 32, CV_8UC3, cv::Scalar(255, 255, 255));
    std::uint64_t bits = 0;
    table.classifyRow(white.ptr<std::uint8_t>(), 32, &bits);
    EXPECT_EQ(bits, 0u);
    table.set(colourKey(255, 255, 255), true);
    table.classifyRow(white.ptr<std::uint8_t>(), 32, &bits);
    EXPECT_EQ(bits, 0xFFFFFFFFu);
}

TEST(TheRedTable, OfThresholdsNothingPassesClassifiesNothingRed) {
    RedThreshold none;
    none.hueLowMin = none.hueLowMax = 0;
    none.hueHighMin = none.hueHighMax = 0;
    none.satMin = none.satMax = 255;
    none.valMin = none.valMax = 0; // black has no saturation
    const RedTable table(PixelFormat::Bgr, none);
    const cv::Mat black(1, 20, CV_8UC3, cv::Scalar(0, 0, 0));
    std::uint64_t bits = 1;
    table.classifyRow(black.ptr<std::uint8_t>(), 20, &bits);
    EXPECT_EQ(bits, 0u);
}

} // namespace
} // namespace rangefinder::vision
