// SPDX-License-Identifier: Apache-2.0
// The product's loader (libspng, TurboJPEG) gives cv::imdecode's pixels for every frame here.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "drivers/camera/image_file.h"
#include "tests/data/data_support.h"

namespace rangefinder::datatest {
namespace {

TEST(EveryRecordedFrame, LoadsBitForBitAsCvImdecodeDecodesIt) {
    int png = 0, jpeg = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dataDir())) {
        const auto ext = entry.path().extension();
        if (ext != ".png" && ext != ".jpg" && ext != ".jpeg")
            continue;
        SCOPED_TRACE(entry.path().string());
        std::ifstream in(entry.path(), std::ios::binary);
        const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
        const cv::Mat expected = cv::imdecode(bytes, cv::IMREAD_COLOR);
        ASSERT_FALSE(expected.empty());
        auto loaded = drivers::loadImage(entry.path());
        ASSERT_TRUE(loaded) << loaded.error();
        ASSERT_EQ(loaded->type(), expected.type());
        ASSERT_EQ(loaded->size(), expected.size());
        EXPECT_EQ(cv::norm(*loaded, expected, cv::NORM_INF), 0);
        ++(ext == ".png" ? png : jpeg);
    }
    // tests/data holds 4 PNGs (the plots and pictures) and 878 JPEG frames today.
    EXPECT_GE(png, 4);
    EXPECT_GE(jpeg, 878);
    std::cout << "compared " << png << " PNG and " << jpeg << " JPEG files\n";
}

} // namespace
} // namespace rangefinder::datatest
