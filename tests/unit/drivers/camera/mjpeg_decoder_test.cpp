// SPDX-License-Identifier: Apache-2.0
// MjpegDecoder: good frames decode, every kind of bad frame is refused with a reason.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/camera/mjpeg_decoder.h"
#include "fake_v4l2.h"

namespace rangefinder::drivers {
namespace {

using ::testing::HasSubstr;

TEST(AnMjpegDecoder, DecodesAFrameToBgrOfTheStreamSize) {
    MjpegDecoder decoder;
    const auto jpeg = testing::jpegBytes(640, 480);
    auto image = decoder.decode(jpeg, 640, 480);
    ASSERT_TRUE(image) << image.error();
    EXPECT_EQ(image->type(), CV_8UC3);
    EXPECT_EQ(image->size(), cv::Size(640, 480));
    EXPECT_GT(image->at<cv::Vec3b>(240, 320)[2], 200);
    auto again = decoder.decode(jpeg, 640, 480); // the handle is reused
    ASSERT_TRUE(again);
}

TEST(AnMjpegDecoder, RefusesAFrameCutShort) {
    MjpegDecoder decoder;
    auto jpeg = testing::jpegBytes(640, 480);
    jpeg.resize(jpeg.size() * 2 / 3);
    auto image = decoder.decode(jpeg, 640, 480);
    ASSERT_FALSE(image);
    EXPECT_THAT(image.error(), HasSubstr("corrupt JPEG data"));
}

TEST(AnMjpegDecoder, RefusesBytesThatAreNotAJpeg) {
    MjpegDecoder decoder;
    const std::vector<std::uint8_t> zeros(4096, 0);
    EXPECT_THAT(decoder.decode(zeros, 640, 480).error(), HasSubstr("not a JPEG"));
    EXPECT_THAT(decoder.decode({}, 640, 480).error(), HasSubstr("not a JPEG (0 bytes"));
}

TEST(AnMjpegDecoder, RefusesABrokenHeader) {
    MjpegDecoder decoder;
    const std::vector<std::uint8_t> header{0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10, 'J', 'F'};
    EXPECT_THAT(decoder.decode(header, 640, 480).error(), HasSubstr("bad JPEG header"));
}

TEST(AnMjpegDecoder, RefusesAFrameOfAnotherSize) {
    MjpegDecoder decoder;
    EXPECT_EQ(decoder.decode(testing::jpegBytes(320, 240), 640, 480).error(),
              "JPEG is 320x240, the stream is 640x480");
}

} // namespace
} // namespace rangefinder::drivers
