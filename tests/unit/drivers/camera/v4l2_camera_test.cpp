// SPDX-License-Identifier: Apache-2.0
// V4l2Camera against a scripted V4L2 device: negotiation, streaming, faults and recovery.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <time.h>

#include "base/log/log.h"
#include "drivers/camera/v4l2_camera.h"
#include "fake_v4l2.h"

namespace rangefinder::drivers {
namespace {

using core::PixelFormat;

using testing::FakeDevice;
using testing::FakeV4l2;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

class AV4l2Camera : public ::testing::Test {
protected:
    FakeV4l2 sys;
    FakeDevice& dev = sys.add("/dev/video0");

    V4l2Settings settings() {
        V4l2Settings s;
        s.device = "/dev/video0";
        s.retryInterval = 0ms;
        return s;
    }
    // Index of the first call named `name` in the device's ioctl log (-1 if none).
    long callIndex(const std::string& name) const {
        auto it = std::find(dev.calls.begin(), dev.calls.end(), name);
        return it == dev.calls.end() ? -1 : it - dev.calls.begin();
    }
};

TEST_F(AV4l2Camera, TouchesNothingUntilOpened) {
    {
        V4l2Camera camera(settings(), sys);
        EXPECT_FALSE(camera.streaming());
        EXPECT_EQ(camera.name(), "/dev/video0");
    }
    EXPECT_EQ(dev.opens, 0);
    EXPECT_TRUE(dev.calls.empty());
}

TEST_F(AV4l2Camera, StreamsYuyv640x480At30FpsWithFourMappedBuffersByDefault) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    EXPECT_TRUE(camera.streaming());
    EXPECT_EQ(dev.format.pixelformat, V4L2_PIX_FMT_YUYV);
    EXPECT_EQ(dev.format.width, 640U);
    EXPECT_EQ(dev.format.height, 480U);
    EXPECT_DOUBLE_EQ(dev.fps(), 30);
    EXPECT_EQ(dev.buffers.size(), 4U);
    EXPECT_EQ(dev.mappedBuffers(), 4);
    EXPECT_EQ(dev.queue.size(), 4U);
    EXPECT_TRUE(dev.streaming);
    auto info = camera.stream();
    ASSERT_TRUE(info);
    EXPECT_EQ(info->node, "/dev/video0");
    EXPECT_EQ(info->driver, "uvcvideo");
    EXPECT_EQ(info->card, "Fake Camera");
    EXPECT_EQ(info->bus, "usb-0000:00:14.0-1.2");
    EXPECT_EQ(info->format, CaptureFormat::Yuyv);
    EXPECT_EQ(info->bytesPerLine, 1280U);
    EXPECT_DOUBLE_EQ(info->fps, 30);
    EXPECT_EQ(info->buffers, 4U);
}

TEST_F(AV4l2Camera, DeliversFramesWithTheDriversSequenceAndMonotonicTimestamp) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushYuyv(7, 5'000'123, 0x40);
    auto frame = camera.next(100ms);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_EQ(frame->format, PixelFormat::Yuyv);
    EXPECT_EQ(frame->image.type(), CV_8UC2);
    EXPECT_EQ(frame->image.cols, 640);
    EXPECT_EQ(frame->image.rows, 480);
    EXPECT_EQ(frame->image.at<cv::Vec2b>(240, 320)[0], 0x40);
    EXPECT_EQ(frame->sequence, 7U);
    EXPECT_EQ(frame->time, 5'000'123us);
    EXPECT_EQ(camera.stats().frames, 1U);
    EXPECT_EQ(dev.queue.size(), 4U) << "the buffer went back to the driver";
}

TEST_F(AV4l2Camera, CopiesTheFrameOutOfTheDriversBuffer) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushYuyv(0, 1000, 0x40);
    auto frame = camera.next(100ms);
    ASSERT_TRUE(frame);
    for (auto& b : dev.buffers)
        std::fill(b.memory.begin(), b.memory.end(), 0xEE);
    camera.close();
    EXPECT_EQ(frame->image.at<cv::Vec2b>(0, 0)[0], 0x40);
}

TEST_F(AV4l2Camera, SkipsTheRowPaddingOfTheDriver) {
    dev.extraBytesPerLine = 64;
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(camera.stream()->bytesPerLine, 640U * 2 + 64);
    dev.pushYuyv(0, 1000, 0x33);
    auto frame = camera.next(100ms);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_TRUE(frame->image.isContinuous());
    EXPECT_EQ(frame->image.at<cv::Vec2b>(479, 639)[0], 0x33);
    EXPECT_EQ(frame->image.at<cv::Vec2b>(100, 0)[0], 0x33);
}

TEST_F(AV4l2Camera, AsksForTheConfiguredRateAndReportsTheOneTheDriverSet) {
    auto s = settings();
    s.fps = 15;
    {
        V4l2Camera camera(s, sys);
        ASSERT_TRUE(camera.open());
        EXPECT_DOUBLE_EQ(dev.fps(), 15);
        EXPECT_DOUBLE_EQ(camera.stream()->fps, 15);
    }
    s.fps = 60; // more than the device can
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    EXPECT_DOUBLE_EQ(camera.stream()->fps, 30);
}

TEST_F(AV4l2Camera, StreamsWithoutRateControlWhenTheDriverHasNone) {
    dev.rateControl = false;
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    EXPECT_DOUBLE_EQ(camera.stream()->fps, 0);
}

TEST_F(AV4l2Camera, RequestsMoreBuffersWhenConfiguredButNeverFewerThanFour) {
    auto s = settings();
    s.buffers = 2;
    {
        V4l2Camera camera(s, sys);
        ASSERT_TRUE(camera.open());
        EXPECT_EQ(dev.buffers.size(), 4U);
    }
    s.buffers = 6;
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(dev.buffers.size(), 6U);
    EXPECT_EQ(dev.mappedBuffers(), 6);
}

TEST_F(AV4l2Camera, SelectsTheConfiguredInputBeforeTheFormat) {
    dev.inputs = 4;
    auto s = settings();
    s.input = 3;
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(dev.input, 3U);
    EXPECT_LT(callIndex("S_INPUT"), callIndex("S_FMT"));
}

TEST_F(AV4l2Camera, DecodesMjpegToBgrWhenAsked) {
    auto s = settings();
    s.format = CaptureFormat::Mjpeg;
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(dev.format.pixelformat, V4L2_PIX_FMT_MJPEG);
    dev.pushBytes(testing::jpegBytes(640, 480), 1, 2000);
    auto frame = camera.next(100ms);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_EQ(frame->format, PixelFormat::Bgr);
    EXPECT_EQ(frame->image.type(), CV_8UC3);
    const cv::Vec3b centre = frame->image.at<cv::Vec3b>(240, 320);
    EXPECT_GT(centre[2], 200); // the red disc
    EXPECT_LT(centre[1], 60);
    const cv::Vec3b corner = frame->image.at<cv::Vec3b>(5, 5);
    EXPECT_NEAR(corner[1], 128, 8); // the grey background
}

TEST_F(AV4l2Camera, TakesMjpegWhenTheDriverOffersNoYuyv) {
    dev.formats = {V4L2_PIX_FMT_MJPEG};
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(camera.stream()->format, CaptureFormat::Mjpeg);
}

TEST_F(AV4l2Camera, RefusesAFormatItCannotDecodeAndSaysWhatTheDeviceOffers) {
    dev.formats = {V4L2_PIX_FMT_GREY, V4L2_PIX_FMT_RGB24};
    V4l2Camera camera(settings(), sys);
    auto r = camera.open();
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Failed);
    EXPECT_THAT(r.error().message, HasSubstr("/dev/video0"));
    EXPECT_THAT(r.error().message, HasSubstr("refused YUYV"));
    EXPECT_THAT(r.error().message, HasSubstr("GREY, RGB3"));
    EXPECT_EQ(sys.openFds(), 0);
}

TEST_F(AV4l2Camera, RefusesASizeOtherThanTheCalibratedOne) {
    dev.forcedSize = std::pair{320U, 240U};
    V4l2Camera camera(settings(), sys);
    auto r = camera.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("asked for 640x480, the driver set 320x240"));
    EXPECT_EQ(sys.openFds(), 0);
}

TEST_F(AV4l2Camera, RejectsAMetadataNode) {
    dev.caps = V4L2_CAP_META_CAPTURE | V4L2_CAP_STREAMING;
    V4l2Camera camera(settings(), sys);
    auto r = camera.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("not a video capture node (it is a metadata node)"));
    EXPECT_EQ(sys.openFds(), 0);
}

TEST_F(AV4l2Camera, RejectsANodeThatCannotStream) {
    dev.caps = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_READWRITE;
    V4l2Camera camera(settings(), sys);
    auto r = camera.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("cannot stream"));
}

TEST_F(AV4l2Camera, ReportsAnAbsentNodeAsLost) {
    V4l2Settings s = settings();
    s.device = "/dev/video9";
    V4l2Camera camera(s, sys);
    auto r = camera.open();
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Lost);
    EXPECT_EQ(r.error().message, "/dev/video9: open: No such file or directory");
}

TEST_F(AV4l2Camera, FallsBackToMjpegWhenTheBusHasNoBandwidthForYuyv) {
    dev.streamonError = [](std::uint32_t fourcc, double) {
        return fourcc == V4L2_PIX_FMT_YUYV ? ENOSPC : 0;
    };
    V4l2Camera camera(settings(), sys);
    auto r = camera.open();
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(camera.stream()->format, CaptureFormat::Mjpeg);
    EXPECT_DOUBLE_EQ(camera.stream()->fps, 30);
    using Try = std::pair<std::uint32_t, double>;
    EXPECT_THAT(dev.streamonTries,
                ::testing::ElementsAre(Try{V4L2_PIX_FMT_YUYV, 30}, Try{V4L2_PIX_FMT_MJPEG, 30}));
    EXPECT_EQ(dev.mappedBuffers(), 4) << "the first attempt's buffers were released";
}

TEST_F(AV4l2Camera, FallsBackToALowerRateWhenTheDeviceHasNoMjpeg) {
    dev.formats = {V4L2_PIX_FMT_YUYV}; // as vivid
    dev.streamonError = [](std::uint32_t, double fps) { return fps > 15 ? ENOSPC : 0; };
    V4l2Camera camera(settings(), sys);
    auto r = camera.open();
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(camera.stream()->format, CaptureFormat::Yuyv);
    EXPECT_DOUBLE_EQ(camera.stream()->fps, 15);
    EXPECT_EQ(dev.streamons, 2);
}

TEST_F(AV4l2Camera, TriesOnlyTheConfiguredFormatWhenFallbacksAreOff) {
    dev.streamonError = [](std::uint32_t, double) { return ENOSPC; };
    auto s = settings();
    s.fallbackToMjpeg = false;
    s.fallbackFps.clear();
    V4l2Camera camera(s, sys);
    auto r = camera.open();
    ASSERT_FALSE(r);
    EXPECT_EQ(dev.streamons, 1);
}

TEST_F(AV4l2Camera, ExplainsEnospcWhenNoFallbackFitsAndReleasesEverything) {
    dev.streamonError = [](std::uint32_t, double) { return ENOSPC; };
    V4l2Camera camera(settings(), sys);
    auto r = camera.open();
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Failed);
    EXPECT_THAT(r.error().message,
                HasSubstr("/dev/video0: VIDIOC_STREAMON: No space left on device"));
    EXPECT_THAT(r.error().message, HasSubstr("not enough USB bandwidth for YUYV 640x480 at 30 fps, "
                                             "MJPEG 640x480 at 30 fps, YUYV 640x480 at 15 fps, "
                                             "MJPEG 640x480 at 15 fps"));
    EXPECT_EQ(dev.streamons, 4);
    EXPECT_EQ(sys.openFds(), 0);
    EXPECT_EQ(dev.mappedBuffers(), 0);
    EXPECT_TRUE(dev.buffers.empty()) << "REQBUFS 0 freed the buffers";
}

TEST_F(AV4l2Camera, DoesNotFallBackOnOtherStreamonErrors) {
    dev.streamonError = [](std::uint32_t, double) { return EIO; };
    V4l2Camera camera(settings(), sys);
    auto r = camera.open();
    ASSERT_FALSE(r);
    EXPECT_EQ(dev.streamons, 1);
    EXPECT_THAT(r.error().message, HasSubstr("VIDIOC_STREAMON: Input/output error"));
}

TEST_F(AV4l2Camera, RecoversFromAOneShotReqbufsError) {
    dev.reqbufsError = EINVAL; // vivid's inject_vidioc_reqbufs_error
    V4l2Camera camera(settings(), sys);
    ASSERT_FALSE(camera.open());
    EXPECT_EQ(sys.openFds(), 0);
    dev.pushYuyv(0, 1000);
    auto frame = camera.next(100ms);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_EQ(camera.stats().reopens, 1U);
}

TEST_F(AV4l2Camera, TimesOutWhenNoFrameArrivesAndKeepsStreaming) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    auto r = camera.next(50ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Timeout);
    EXPECT_TRUE(camera.streaming());
    ASSERT_FALSE(sys.pollTimeouts.empty());
    EXPECT_GE(sys.pollTimeouts.front(), 49);
    EXPECT_LE(sys.pollTimeouts.front(), 50);
}

TEST_F(AV4l2Camera, WaitsAgainAfterEagainFromDqbuf) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushDqbufError(EAGAIN);
    dev.pushYuyv(3, 1000);
    auto frame = camera.next(100ms);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_EQ(frame->sequence, 3U);
    EXPECT_TRUE(camera.streaming());
}

TEST_F(AV4l2Camera, CountsDroppedFramesFromSequenceGaps) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    for (std::uint32_t seq : {0U, 1U, 4U, 5U, 9U})
        dev.pushYuyv(seq, 1000 + seq);
    for (int i = 0; i < 5; ++i)
        ASSERT_TRUE(camera.next(100ms));
    EXPECT_EQ(camera.stats().frames, 5U);
    EXPECT_EQ(camera.stats().dropped, 5U); // 2, 3, 6, 7, 8
}

TEST_F(AV4l2Camera, StampsFramesAtDequeueWhenTheDriverClockIsNotMonotonic) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushYuyv(0, 42);
    dev.events.back().monotonic = false;
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    const auto before = std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
    auto frame = camera.next(100ms);
    ASSERT_TRUE(frame);
    EXPECT_GE(frame->time, before);
    EXPECT_LT(frame->time, before + 1s);
    EXPECT_FALSE(camera.stream()->monotonicTimestamps);
}

class ACorruptFrame : public AV4l2Camera {
protected:
    void expectDroppedThenNextDelivered(V4l2Camera& camera) {
        // The fake device has both frames queued at once; the time is the two JPEG decodes,
        // some 10 ms here and over 100 ms under qemu-user on a busy machine.
        auto frame = camera.next(5s);
        ASSERT_TRUE(frame) << frame.error().message;
        EXPECT_EQ(frame->sequence, 2U) << "the good frame after the bad one";
        EXPECT_EQ(camera.stats().corrupt, 1U);
        EXPECT_EQ(camera.stats().frames, 1U);
        EXPECT_TRUE(camera.streaming());
        EXPECT_EQ(dev.queue.size(), 4U) << "the bad buffer was requeued too";
    }
    V4l2Settings mjpeg() {
        auto s = settings();
        s.format = CaptureFormat::Mjpeg;
        return s;
    }
};

TEST_F(ACorruptFrame, ThatIsCutShortIsDroppedAndCounted) {
    V4l2Camera camera(mjpeg(), sys);
    ASSERT_TRUE(camera.open());
    auto jpeg = testing::jpegBytes(640, 480);
    jpeg.resize(jpeg.size() / 2);
    dev.pushBytes(jpeg, 1, 1000);
    dev.pushBytes(testing::jpegBytes(640, 480), 2, 2000);
    expectDroppedThenNextDelivered(camera);
}

TEST_F(ACorruptFrame, WithGarbledEntropyDataIsDroppedAndCounted) {
    V4l2Camera camera(mjpeg(), sys);
    ASSERT_TRUE(camera.open());
    auto jpeg = testing::jpegBytes(640, 480);
    for (std::size_t i = jpeg.size() / 3; i < jpeg.size() - 2; i += 7)
        jpeg[i] = 0xFF; // marker bytes in the middle of the scan
    dev.pushBytes(jpeg, 1, 1000);
    dev.pushBytes(testing::jpegBytes(640, 480), 2, 2000);
    expectDroppedThenNextDelivered(camera);
}

TEST_F(ACorruptFrame, ThatIsEmptyIsDroppedAndCounted) {
    V4l2Camera camera(mjpeg(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushBytes({}, 1, 1000);
    dev.pushBytes(testing::jpegBytes(640, 480), 2, 2000);
    expectDroppedThenNextDelivered(camera);
}

TEST_F(ACorruptFrame, OfAnotherSizeIsDroppedAndCounted) {
    V4l2Camera camera(mjpeg(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushBytes(testing::jpegBytes(320, 240), 1, 1000);
    dev.pushBytes(testing::jpegBytes(640, 480), 2, 2000);
    expectDroppedThenNextDelivered(camera);
}

TEST_F(ACorruptFrame, ThatIsAShortYuyvBufferIsDroppedAndCounted) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushYuyv(1, 1000);
    dev.events.back().bytesUsed = 1000;
    dev.pushYuyv(2, 2000);
    expectDroppedThenNextDelivered(camera);
}

TEST_F(ACorruptFrame, ThatTheDriverFlagsAsErrorIsDroppedAndCounted) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushYuyv(1, 1000);
    dev.events.back().flags = V4L2_BUF_FLAG_ERROR;
    dev.pushYuyv(2, 2000);
    expectDroppedThenNextDelivered(camera);
}

TEST_F(ACorruptFrame, AloneEndsInATimeoutNotAnError) {
    V4l2Camera camera(mjpeg(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushBytes({0xFF, 0xD8, 0xFF, 0xE0, 1, 2, 3}, 1, 1000);
    auto r = camera.next(20ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Timeout);
    EXPECT_EQ(camera.stats().corrupt, 1U);
    EXPECT_TRUE(camera.streaming());
}

class AnUnpluggedCamera : public AV4l2Camera {};

TEST_F(AnUnpluggedCamera, IsLostOnEnodevFromDqbufAndClosesEverything) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushDqbufError(ENODEV);
    auto r = camera.next(100ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Lost);
    EXPECT_EQ(r.error().message, "/dev/video0: VIDIOC_DQBUF: No such device");
    EXPECT_FALSE(camera.streaming());
    EXPECT_EQ(sys.openFds(), 0);
    EXPECT_EQ(dev.mappedBuffers(), 0);
}

TEST_F(AnUnpluggedCamera, IsLostOnPollerrAndStreamsAgainOnTheNextCall) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushPoll(POLLERR); // vivid's inject_fatal_streaming_error
    auto r = camera.next(100ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Lost);
    EXPECT_THAT(r.error().message, HasSubstr("POLLERR"));
    EXPECT_EQ(sys.openFds(), 0);
    dev.pushYuyv(0, 1000);
    auto frame = camera.next(100ms);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_EQ(camera.stats().reopens, 1U);
    EXPECT_EQ(dev.opens, 2);
}

TEST_F(AnUnpluggedCamera, IsLostWhenQbufFails) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.qbufError = ENODEV;
    dev.pushYuyv(0, 1000);
    auto r = camera.next(100ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Lost);
    EXPECT_THAT(r.error().message, HasSubstr("VIDIOC_QBUF: No such device"));
    EXPECT_EQ(sys.openFds(), 0);
    EXPECT_EQ(dev.mappedBuffers(), 0);
}

TEST_F(AnUnpluggedCamera, RecoversWhenTheDeviceComesBack) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.pushYuyv(0, 1000);
    dev.pushYuyv(1, 34000);
    ASSERT_TRUE(camera.next(100ms));
    dev.unplug();
    auto lost = camera.next(100ms);
    ASSERT_FALSE(lost);
    EXPECT_EQ(lost.error().kind, FrameErrorKind::Lost);
    EXPECT_EQ(sys.openFds(), 0);
    EXPECT_EQ(dev.mappedBuffers(), 0);

    for (int i = 0; i < 3; ++i) { // still gone: each call tries once and says Lost
        auto r = camera.next(10ms);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().kind, FrameErrorKind::Lost);
        EXPECT_EQ(r.error().message, "/dev/video0: open: No such file or directory");
    }

    dev.replug();
    dev.pushYuyv(0, 9'000'000);
    auto frame = camera.next(100ms);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_TRUE(camera.streaming());
    EXPECT_EQ(frame->sequence, 0U);
    EXPECT_EQ(camera.stats().reopens, 1U);
    EXPECT_EQ(camera.stats().frames, 2U);
    EXPECT_EQ(camera.stats().dropped, 0U) << "the sequence restarts with the stream";
    EXPECT_EQ(dev.mappedBuffers(), 4);
}

// What the Camera category logs while it lives.
class CameraLog {
public:
    CameraLog() { log::get(log::Category::Camera)->sinks().push_back(sink_); }
    ~CameraLog() {
        auto& sinks = log::get(log::Category::Camera)->sinks();
        sinks.erase(std::remove(sinks.begin(), sinks.end(), sink_), sinks.end());
    }
    std::vector<std::string> containing(const std::string& text) const {
        std::vector<std::string> found;
        for (const auto& m : sink_->last_raw())
            if (std::string line(m.payload.data(), m.payload.size());
                line.find(text) != std::string::npos)
                found.push_back(line);
        return found;
    }

private:
    std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink_ =
        std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(64);
};

TEST_F(AnUnpluggedCamera, LogsEachNewReasonItsReopenFailsForOnce) {
    CameraLog log;
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    dev.unplug();
    ASSERT_FALSE(camera.next(10ms)); // the loss
    for (int i = 0; i < 3; ++i)      // gone: open() fails the same way each time
        ASSERT_FALSE(camera.next(10ms));
    dev.replug();
    int streamons = 0; // vivid's inject_vidioc_streamon_error: the next STREAMON fails once
    dev.streamonError = [&](std::uint32_t, double) { return streamons++ == 0 ? EINVAL : 0; };
    ASSERT_FALSE(camera.next(10ms));
    dev.pushYuyv(0, 9'000'000);
    ASSERT_TRUE(camera.next(100ms));

    const auto failed = log.containing("reopening failed");
    ASSERT_EQ(failed.size(), 2U);
    EXPECT_THAT(failed[0], HasSubstr("/dev/video0: open: No such file or directory"));
    EXPECT_THAT(failed[1], HasSubstr("/dev/video0: VIDIOC_STREAMON: Invalid argument"));
}

TEST_F(AnUnpluggedCamera, RetriesAtMostOncePerRetryInterval) {
    auto s = settings();
    s.retryInterval = std::chrono::hours(1);
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    dev.unplug();
    ASSERT_FALSE(camera.next(0ms));
    dev.replug();
    for (int i = 0; i < 3; ++i) {
        auto r = camera.next(0ms);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().kind, FrameErrorKind::Lost);
    }
    EXPECT_EQ(dev.opens, 1);
}

TEST_F(AnUnpluggedCamera, IsFoundAgainByItsStableNameUnderANewNodeNumber) {
    namespace fs = std::filesystem;
    const fs::path root = testing::testFolder();
    fs::create_directories(root / "v4l" / "by-id");
    std::ofstream(root / "video0").put('\0');
    std::ofstream(root / "video2").put('\0');
    const fs::path link = root / "v4l" / "by-id" / "usb-Fake_Camera-video-index0";
    fs::create_symlink("../../video0", link);
    FakeDevice& first = sys.add((root / "video0").string());
    FakeDevice& second = sys.add((root / "video2").string());
    second.present = false;

    auto s = settings();
    s.device = link.string();
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(camera.stream()->node, (root / "video0").string());
    first.unplug();
    ASSERT_FALSE(camera.next(10ms));

    // Replugged, udev points the link at the new node.
    fs::remove(link);
    fs::create_symlink("../../video2", link);
    second.present = true;
    second.pushYuyv(0, 1000);
    auto frame = camera.next(100ms);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_EQ(camera.stream()->node, (root / "video2").string());
    fs::remove_all(root);
}

TEST_F(AV4l2Camera, SaysItIsNotOpenWhenAskedForAFrameFirst) {
    V4l2Camera camera(settings(), sys);
    auto r = camera.next(10ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Failed);
    EXPECT_THAT(r.error().message, HasSubstr("not open"));
    EXPECT_EQ(dev.opens, 0);
}

TEST_F(AV4l2Camera, ReleasesEveryBufferMappingAndFdOnClose) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    camera.close();
    EXPECT_FALSE(camera.streaming());
    EXPECT_EQ(sys.openFds(), 0);
    EXPECT_EQ(dev.mappedBuffers(), 0);
    EXPECT_TRUE(dev.buffers.empty());
    EXPECT_LT(callIndex("STREAMOFF"), static_cast<long>(dev.calls.size()) - 1);
    EXPECT_GE(callIndex("STREAMOFF"), 0);
}

TEST_F(AV4l2Camera, ReleasesEverythingWhenDestroyedWhileStreaming) {
    {
        V4l2Camera camera(settings(), sys);
        ASSERT_TRUE(camera.open());
    }
    EXPECT_EQ(sys.openFds(), 0);
    EXPECT_EQ(dev.mappedBuffers(), 0);
    EXPECT_TRUE(dev.buffers.empty());
}

class CameraControls : public AV4l2Camera {
protected:
    void SetUp() override { dev.controls = testing::uvcControls(); }
};

TEST_F(CameraControls, FixExposureAndWhiteBalanceWhenAsked) {
    auto s = settings();
    s.exposure = 156;
    s.whiteBalance = 4000;
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(dev.control(V4L2_CID_EXPOSURE_AUTO)->value, V4L2_EXPOSURE_MANUAL);
    EXPECT_EQ(dev.control(V4L2_CID_EXPOSURE_ABSOLUTE)->value, 156);
    EXPECT_EQ(dev.control(V4L2_CID_AUTO_WHITE_BALANCE)->value, 0);
    EXPECT_EQ(dev.control(V4L2_CID_WHITE_BALANCE_TEMPERATURE)->value, 4000);
    const auto info = camera.stream();
    ASSERT_TRUE(info);
    const auto& results = info->controls;
    ASSERT_EQ(results.size(), 4U);
    EXPECT_EQ(results[0].name, "auto_exposure");
    EXPECT_EQ(results[1].name, "exposure_time_absolute");
    EXPECT_EQ(results[1].value, 156);
    EXPECT_GT(callIndex("S_EXT_CTRLS"), callIndex("STREAMON"))
        << "set once streaming, as some UVC cameras reset them at STREAMON";
}

TEST_F(CameraControls, AreLeftAloneWhenNotAsked) {
    V4l2Camera camera(settings(), sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(dev.control(V4L2_CID_EXPOSURE_AUTO)->value, 3);
    EXPECT_EQ(callIndex("QUERY_EXT_CTRL"), -1);
}

TEST_F(CameraControls, AreSetByNameWithMenuEntriesAndOldKernelNames) {
    auto s = settings();
    s.controls = {{"exposure_auto", 0, "manual_mode"}, {"Brightness", 0, "200"}};
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(dev.control(V4L2_CID_EXPOSURE_AUTO)->value, 1);
    EXPECT_EQ(dev.control(V4L2_CID_BRIGHTNESS)->value, 200);
}

TEST_F(CameraControls, UseQueryctrlAndSCtrlWhereExtendedControlsAreMissing) {
    dev.extControls = false;
    auto s = settings();
    s.exposure = 300;
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(dev.control(V4L2_CID_EXPOSURE_ABSOLUTE)->value, 300);
    EXPECT_GE(callIndex("QUERYCTRL"), 0);
    EXPECT_GE(callIndex("S_CTRL"), 0);
}

TEST_F(CameraControls, ClampAValueToTheControlsRange) {
    auto s = settings();
    s.exposure = 99999;
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    EXPECT_EQ(dev.control(V4L2_CID_EXPOSURE_ABSOLUTE)->value, 2047);
}

TEST_F(CameraControls, ThatTheDeviceLacksAreReportedAndStreamingGoesOn) {
    dev.controls.clear(); // vivid has no exposure or white balance controls
    auto s = settings();
    s.exposure = 100;
    V4l2Camera camera(s, sys);
    ASSERT_TRUE(camera.open());
    EXPECT_TRUE(camera.streaming());
    const auto info = camera.stream();
    ASSERT_TRUE(info);
    const auto& results = info->controls;
    ASSERT_EQ(results.size(), 2U);
    EXPECT_FALSE(results[0].value);
    EXPECT_EQ(results[0].error, "/dev/video0: no control 'auto_exposure'");
}

} // namespace
} // namespace rangefinder::drivers
