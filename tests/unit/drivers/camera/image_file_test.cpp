// SPDX-License-Identifier: Apache-2.0
// Image files: strict, bounded loading of PNG and JPEG (issue 14 defects 3, 4, 8), PNG writing.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <sys/stat.h>

#include "drivers/camera/image_file.h"
#include "tests/unit/support/image_bytes.h"
#include "tests/unit/support/synth.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::drivers {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

cv::Mat discFrame(cv::Size size = {640, 480}) {
    cv::Mat frame = test::paper(size);
    test::drawDisc(frame, {size.width / 2.0, size.height / 2.0}, size.height / 7.0, test::kRuby);
    return frame;
}

std::filesystem::path put(const test::TempDir& dir, const std::string& name,
                          const test::Bytes& bytes) {
    return dir.write(name, test::asString(bytes));
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(AnImage, LoadsAsBgrFromPngAndJpegWithOpenCvsPixels) {
    test::TempDir dir;
    const cv::Mat frame = discFrame({64, 48});
    for (const auto& bytes : {test::pngOf(frame), test::jpegOf(frame)}) {
        const auto path = put(dir, "f", bytes);
        auto image = loadImage(path);
        ASSERT_TRUE(image) << image.error();
        EXPECT_EQ(image->type(), CV_8UC3);
        EXPECT_TRUE(identical(*image, cv::imdecode(bytes, cv::IMREAD_COLOR)));
    }
}

TEST(AGreyscalePng, LoadsAsThreeChannels) {
    test::TempDir dir;
    const auto path = put(dir, "g.png", test::pngOf(cv::Mat(10, 10, CV_8U, cv::Scalar(128))));
    auto image = loadImage(path);
    ASSERT_TRUE(image) << image.error();
    EXPECT_EQ(image->type(), CV_8UC3);
    EXPECT_EQ(image->at<cv::Vec3b>(5, 5), cv::Vec3b(128, 128, 128));
}

TEST(AJpegPaddedAfterItsEnd, StillLoads) {
    test::TempDir dir;
    auto jpeg = test::jpegOf(test::paper({32, 32}));
    jpeg.resize(jpeg.size() + 64, 0); // V4L2 buffers carry padding after EOI
    EXPECT_TRUE(loadImage(put(dir, "padded.jpg", jpeg)));
}

TEST(AnUnreadableImage, IsRefusedNamingThePath) {
    test::TempDir dir;
    const auto folder = dir / "folder.png";
    std::filesystem::create_directory(folder);
    auto image = loadImage(folder);
    ASSERT_FALSE(image);
    EXPECT_EQ(image.error(), folder.string() + ": not a regular file");
    EXPECT_THAT(loadImage(dir / "nope.png").error(), HasSubstr("No such file"));
}

TEST(AFifoOrADevice, IsRefusedWithoutReadingFromIt) {
    test::TempDir dir;
    const auto fifo = dir / "frame.png";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_EQ(loadImage(fifo).error(), fifo.string() + ": not a regular file");
    EXPECT_EQ(loadImage("/dev/zero").error(), "/dev/zero: not a regular file");
}

// Issue 14, defect 3: cv::imdecode ignored libjpeg's "Corrupt JPEG data" warnings and filled
// the rest of the frame with junk, which was then measured `ok` at a wrong distance.
TEST(ADamagedJpeg, IsRefusedAsCorruptWhereOpenCvReturnedAnImage) {
    test::TempDir dir;
    const auto damaged = test::withDataCutOut(test::jpegOf(discFrame()));
    ASSERT_FALSE(cv::imdecode(damaged, cv::IMREAD_COLOR).empty()); // what the old loader took
    const auto path = put(dir, "damaged.jpg", damaged);
    auto image = loadImage(path);
    ASSERT_FALSE(image);
    EXPECT_EQ(image.error(), path.string() + ": corrupt JPEG data: premature end of data segment");
}

// Issue 14, defect 4: the size is read from the header and refused before any pixel memory is
// taken (a 56 KB JPEG claiming 30000x30000 used to take 18 GB).
TEST(AnImageWhoseHeaderIsBeyondTheLimit, IsRefusedFromTheHeader) {
    test::TempDir dir;
    const cv::Mat small = discFrame({64, 48});
    const auto jpeg = put(dir, "huge.jpg", test::withJpegSize(test::jpegOf(small), 30000, 30000));
    const auto png = put(dir, "huge.png", test::withPngSize(test::pngOf(small), 30000, 30000));
    for (const auto& path : {jpeg, png})
        EXPECT_EQ(loadImage(path).error(),
                  path.string() + ": the header says 30000x30000, larger than an image may be "
                                  "(at most 8192 pixels a side and 16777216 in all)");
}

TEST(TheSizeLimit, IsEightThousandOneHundredNinetyTwoASideAndSixteenMegapixels) {
    test::TempDir dir;
    const auto jpeg = test::jpegOf(discFrame({64, 48}));
    auto header = [&](int w, int h) {
        return readImageFile(put(dir, "f.jpg", test::withJpegSize(jpeg, w, h)));
    };
    EXPECT_EQ(header(4096, 4096)->size, cv::Size(4096, 4096));
    EXPECT_EQ(header(8192, 2048)->size, cv::Size(8192, 2048));
    EXPECT_THAT(header(8193, 16).error(), HasSubstr("8193x16, larger than"));
    EXPECT_THAT(header(4096, 4097).error(), HasSubstr("4096x4097, larger than"));
    EXPECT_THAT(header(16, 8193).error(), HasSubstr("16x8193, larger than"));
}

TEST(AFileLargerThanAnImageFileMayBe, IsRefusedBeforeItIsRead) {
    test::TempDir dir;
    const auto path = put(dir, "big.png", test::pngOf(discFrame({64, 48})));
    std::filesystem::resize_file(path, kMaxImageFileBytes + 1); // sparse: costs no disk
    EXPECT_EQ(loadImage(path).error(),
              path.string() + ": 134217729 bytes, more than an image file may have (128 MiB)");
}

// Issue 14, defect 8: bytes appended after IEND were refused as "truncated".
TEST(APngWithBytesAfterIend, IsRefusedSayingSo) {
    test::TempDir dir;
    auto png = test::pngOf(discFrame({64, 48}));
    png.insert(png.end(), {'e', 'x', 't', 'r', 'a'});
    const auto path = put(dir, "appended.png", png);
    auto image = loadImage(path);
    ASSERT_FALSE(image);
    EXPECT_THAT(image.error(), StartsWith(path.string() + ": 5 bytes after the IEND chunk"));
    EXPECT_THAT(image.error(), Not(HasSubstr("truncated")));
}

TEST(ATruncatedPng, SaysWhichChunkIsCut) {
    test::TempDir dir;
    auto png = test::pngOf(discFrame({64, 48}));
    png.resize(png.size() / 2);
    EXPECT_THAT(loadImage(put(dir, "cut.png", png)).error(),
                HasSubstr(": truncated PNG (chunk IDAT at byte 33 runs past the end of the file)"));
    png.resize(33);
    EXPECT_THAT(loadImage(put(dir, "cut.png", png)).error(),
                HasSubstr(": truncated PNG (no IEND chunk at the end)"));
}

TEST(APngWithABadCrc, IsRefused) {
    test::TempDir dir;
    auto png = test::pngOf(discFrame({64, 48}));
    png[50] ^= 0x01; // inside IDAT's data
    EXPECT_THAT(loadImage(put(dir, "crc.png", png)).error(), HasSubstr("cannot decode image: "));
}

// The header sizes are compared first: neither image is decoded when they differ (here the
// right one is damaged too, which decoding would have found first).
TEST(AStereoPair, OfTwoSizesIsRefusedBeforeEitherIsDecoded) {
    test::TempDir dir;
    const auto left = put(dir, "l.jpg", test::jpegOf(discFrame()));
    const auto right =
        put(dir, "r.jpg", test::withDataCutOut(test::jpegOf(discFrame({320, 240})), 100));
    EXPECT_EQ(loadImagePair(left, right).error(),
              left.string() + " is 640x480 but " + right.string() +
                  " is 320x240: a stereo pair must have one size");
    auto pair = loadImagePair(left, left);
    ASSERT_TRUE(pair) << pair.error();
    EXPECT_EQ(pair->second.size(), cv::Size(640, 480));
}

TEST(AWrittenPng, IsLosslessAndReadableByOpenCv) {
    test::TempDir dir;
    cv::Mat noisy(48, 64, CV_8UC3);
    cv::randu(noisy, 0, 256);
    const cv::Mat grey(10, 12, CV_8U, cv::Scalar(77));
    for (const cv::Mat& image : {noisy, discFrame(), grey}) {
        const auto path = dir / "w.png";
        ASSERT_TRUE(writePng(path, image));
        EXPECT_TRUE(identical(cv::imread(path.string(), cv::IMREAD_UNCHANGED), image));
        auto back = loadImage(path);
        ASSERT_TRUE(back) << back.error();
        EXPECT_EQ(back->type(), CV_8UC3);
    }
}

TEST(AnImageThatIsNotEightBitBgrOrGrey, IsNotWrittenAsPng) {
    test::TempDir dir;
    EXPECT_THAT(writePng(dir / "x.png", cv::Mat(4, 4, CV_16UC3)).error(),
                HasSubstr("x.png: cannot write a 4x4 image of OpenCV type 18 as PNG"));
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
}

} // namespace
} // namespace rangefinder::drivers
