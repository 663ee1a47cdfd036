// SPDX-License-Identifier: Apache-2.0
// libspng decoding gives cv::imdecode's pixels for every PNG colour type, depth and layout.
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <spng.h>

#include "drivers/camera/png_codec.h"

namespace rangefinder::drivers {
namespace {

struct Layout {
    int colourType, bitDepth;
    bool transparency;
    int interlace;
};

int channels(int colourType) {
    switch (colourType) {
    case SPNG_COLOR_TYPE_TRUECOLOR:
        return 3;
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA:
        return 2;
    case SPNG_COLOR_TYPE_TRUECOLOR_ALPHA:
        return 4;
    default:
        return 1; // grey, palette index
    }
}

void addPalette(spng_ctx* ctx, const Layout& l, cv::RNG& rng) {
    if (l.colourType != SPNG_COLOR_TYPE_INDEXED)
        return;
    spng_plte plte{};
    plte.n_entries = 1u << l.bitDepth;
    for (unsigned i = 0; i < plte.n_entries; ++i)
        plte.entries[i] = {static_cast<uint8_t>(rng.uniform(0, 256)),
                           static_cast<uint8_t>(rng.uniform(0, 256)),
                           static_cast<uint8_t>(rng.uniform(0, 256)), 255};
    spng_set_plte(ctx, &plte);
}

void addTransparency(spng_ctx* ctx, const Layout& l) {
    if (!l.transparency)
        return;
    spng_trns trns{};
    trns.gray = 1;
    trns.red = 1;
    trns.green = 2;
    trns.blue = 3;
    trns.n_type3_entries = 2;
    trns.type3_alpha[1] = 128;
    spng_set_trns(ctx, &trns);
}

// A 13x11 PNG of random samples in the given layout, written by libspng itself (OpenCV
// cannot write palettes, grey with alpha or tRNS).
std::vector<std::uint8_t> randomPng(const Layout& l, cv::RNG& rng) {
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(SPNG_CTX_ENCODER),
                                                            &spng_ctx_free);
    spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
    spng_ihdr ihdr{13, 11, static_cast<uint8_t>(l.bitDepth), static_cast<uint8_t>(l.colourType),
                   0,  0,  static_cast<uint8_t>(l.interlace)};
    spng_set_ihdr(ctx.get(), &ihdr);
    addPalette(ctx.get(), l, rng);
    addTransparency(ctx.get(), l);
    const std::size_t rowBytes = (13u * channels(l.colourType) * l.bitDepth + 7) / 8;
    std::vector<std::uint8_t> samples(rowBytes * 11);
    for (auto& b : samples)
        b = static_cast<std::uint8_t>(rng.uniform(0, 256));
    EXPECT_EQ(spng_encode_image(ctx.get(), samples.data(), samples.size(), SPNG_FMT_PNG,
                                SPNG_ENCODE_FINALIZE),
              0);
    std::size_t length = 0;
    int error = 0;
    std::unique_ptr<void, decltype(&std::free)> buffer(
        spng_get_png_buffer(ctx.get(), &length, &error), &std::free);
    const auto* data = static_cast<const std::uint8_t*>(buffer.get());
    return {data, data + length};
}

std::vector<Layout> everyLayout() {
    const std::vector<std::pair<int, std::vector<int>>> depths{
        {SPNG_COLOR_TYPE_GRAYSCALE, {1, 2, 4, 8, 16}},
        {SPNG_COLOR_TYPE_TRUECOLOR, {8, 16}},
        {SPNG_COLOR_TYPE_INDEXED, {1, 2, 4, 8}},
        {SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, {8, 16}},
        {SPNG_COLOR_TYPE_TRUECOLOR_ALPHA, {8, 16}}};
    std::vector<Layout> all;
    for (const auto& [type, bits] : depths)
        for (const int depth : bits)
            for (const int interlace : {0, 1}) {
                all.push_back({type, depth, false, interlace});
                if (channels(type) != 2 && channels(type) != 4) // tRNS only without alpha
                    all.push_back({type, depth, true, interlace});
            }
    return all;
}

std::string describe(const Layout& l) {
    return "colour type " + std::to_string(l.colourType) + ", " + std::to_string(l.bitDepth) +
           " bit" + (l.transparency ? ", tRNS" : "") + (l.interlace ? ", Adam7" : "");
}

// One test over all 52 layouts (a process per layout would cost more than the decoding).
TEST(EveryPngLayout, DecodesToThePixelsOfCvImdecode) {
    cv::RNG rng(7);
    const auto layouts = everyLayout();
    ASSERT_EQ(layouts.size(), 52u);
    for (const Layout& layout : layouts)
        for (int i = 0; i < 3; ++i) {
            SCOPED_TRACE(describe(layout));
            const auto png = randomPng(layout, rng);
            const cv::Mat expected = cv::imdecode(png, cv::IMREAD_COLOR);
            ASSERT_FALSE(expected.empty());
            auto decoded = decodePng(png);
            ASSERT_TRUE(decoded) << decoded.error();
            ASSERT_EQ(decoded->type(), CV_8UC3);
            ASSERT_EQ(decoded->size(), expected.size());
            EXPECT_EQ(cv::norm(*decoded, expected, cv::NORM_INF), 0);
        }
}

TEST(APngEncoding, RoundTripsBgrAndGreyExactly) {
    cv::Mat bgr(37, 53, CV_8UC3);
    cv::randu(bgr, 0, 256);
    const cv::Mat roi = bgr(cv::Rect(3, 2, 20, 30)); // not continuous
    for (const cv::Mat& image : {bgr, roi}) {
        auto png = encodePng(image);
        ASSERT_TRUE(png) << png.error();
        EXPECT_EQ(cv::norm(cv::imdecode(*png, cv::IMREAD_UNCHANGED), image, cv::NORM_INF), 0);
        EXPECT_EQ(cv::norm(*decodePng(*png), image, cv::NORM_INF), 0);
        EXPECT_FALSE(pngLayoutError(*png));
    }
    cv::Mat grey(9, 7, CV_8U);
    cv::randu(grey, 0, 256);
    auto png = encodePng(grey);
    ASSERT_TRUE(png) << png.error();
    EXPECT_EQ(cv::norm(cv::imdecode(*png, cv::IMREAD_UNCHANGED), grey, cv::NORM_INF), 0);
}

TEST(APngEncoding, RefusesWhatIsNotEightBitBgrOrGrey) {
    EXPECT_THAT(encodePng(cv::Mat(2, 2, CV_8UC4)).error(), ::testing::HasSubstr("8-bit BGR"));
    EXPECT_THAT(encodePng(cv::Mat()).error(), ::testing::HasSubstr("0x0"));
}

} // namespace
} // namespace rangefinder::drivers
