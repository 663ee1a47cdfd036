// SPDX-License-Identifier: Apache-2.0
// What a frame costs in the capture path (the driver's copy or decode, the YUYV conversion) and
// in dataset files (loading and writing, ours against OpenCV's imgcodecs).
#include <fstream>
#include <iterator>

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "base/log/log.h"
#include "drivers/camera/frame_convert.h"
#include "drivers/camera/image_file.h"
#include "drivers/camera/mjpeg_decoder.h"
#include "drivers/camera/png_codec.h"
#include "drivers/camera/v4l2_camera.h"
#include "fake_v4l2.h"

namespace rangefinder::drivers {
namespace {

using core::PixelFormat;

using namespace std::chrono_literals;

// A 640x480 JPEG with the detail of a real scene (smoothed noise, a red disc): a flat test
// card compresses to a few kB and decodes unrealistically fast.
std::vector<std::uint8_t> sceneJpeg(int quality) {
    cv::Mat noise(480, 640, CV_8UC3);
    cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(255));
    cv::GaussianBlur(noise, noise, cv::Size(5, 5), 1.5);
    cv::circle(noise, {320, 240}, 80, cv::Scalar(0, 0, 255), cv::FILLED);
    std::vector<std::uint8_t> jpeg;
    cv::imencode(".jpg", noise, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality});
    return jpeg;
}

// V4l2Camera::next() on a scripted device whose buffers already hold the frame: poll, DQBUF,
// copy (YUYV) or decode (MJPEG) into a new Frame, QBUF. The fake kernel does no copying, so
// this is the driver's own cost per frame.
void capture(benchmark::State& state, CaptureFormat format, int quality) {
    log::configure(log::Sink::Stderr, "warn");
    testing::FakeV4l2 sys;
    testing::FakeDevice& dev = sys.add("/dev/video0");
    V4l2Settings s;
    s.format = format;
    V4l2Camera camera(s, sys);
    if (!camera.open()) {
        state.SkipWithError("open failed");
        return;
    }
    const auto bytes =
        format == CaptureFormat::Mjpeg ? sceneJpeg(quality) : testing::yuyvBytes(640, 480, 0x80);
    for (auto& b : dev.buffers)
        std::copy(bytes.begin(), bytes.end(), b.memory.begin());
    std::uint32_t sequence = 0;
    for (auto _ : state) {
        testing::FakeEvent e;
        e.bytesUsed = static_cast<std::uint32_t>(bytes.size());
        e.sequence = sequence++;
        dev.events.push_back(e);
        auto frame = camera.next(0ms);
        if (!frame) {
            state.SkipWithError(frame.error().message.c_str());
            return;
        }
        benchmark::DoNotOptimize(frame->image.data);
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["bytes_in"] = static_cast<double>(bytes.size());
}

void BM_V4l2CameraYuyvFrame(benchmark::State& state) {
    capture(state, CaptureFormat::Yuyv, 0);
}
void BM_V4l2CameraMjpegFrame(benchmark::State& state) {
    capture(state, CaptureFormat::Mjpeg, static_cast<int>(state.range(0)));
}

void BM_MjpegDecode640x480(benchmark::State& state) {
    const auto jpeg = sceneJpeg(static_cast<int>(state.range(0)));
    MjpegDecoder decoder;
    for (auto _ : state) {
        auto image = decoder.decode(jpeg, 640, 480);
        benchmark::DoNotOptimize(image);
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["bytes_in"] = static_cast<double>(jpeg.size());
}

void BM_YuyvToBgr640x480(benchmark::State& state) {
    Frame frame;
    frame.format = PixelFormat::Yuyv;
    frame.image = cv::Mat(480, 640, CV_8UC2, cv::Scalar(81, 90));
    for (auto _ : state) {
        cv::Mat bgr = toBgr(frame);
        benchmark::DoNotOptimize(bgr.data);
    }
    state.SetItemsProcessed(state.iterations());
}

// A recorded frame of tests/data: 0 the sample's left PNG, 1 an exp2 JPEG (both 640x480).
std::filesystem::path recordedFrame(std::int64_t which) {
    const std::filesystem::path data(RANGEFINDER_TEST_DATA_DIR);
    return which == 0 ? data / "sample" / "left.png" : data / "exp2" / "35.0cm_01_left.jpg";
}

// loadImage: read, check the layout and header, decode (libspng or TurboJPEG).
void BM_LoadImageFile(benchmark::State& state) {
    const auto path = recordedFrame(state.range(0));
    for (auto _ : state) {
        auto image = loadImage(path);
        if (!image) {
            state.SkipWithError(image.error().c_str());
            return;
        }
        benchmark::DoNotOptimize(image->data);
    }
    state.SetItemsProcessed(state.iterations());
}

// What the loader did before: read the file, cv::imdecode.
void BM_CvImdecodeFile(benchmark::State& state) {
    const auto path = recordedFrame(state.range(0));
    for (auto _ : state) {
        std::ifstream in(path, std::ios::binary);
        const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
        cv::Mat image = cv::imdecode(bytes, cv::IMREAD_COLOR);
        benchmark::DoNotOptimize(image.data);
    }
    state.SetItemsProcessed(state.iterations());
}

// A recorded pair's frame written by `record`: encodePng against cv::imencode's default.
void BM_EncodePng640x480(benchmark::State& state) {
    const cv::Mat frame = cv::imread(recordedFrame(0).string(), cv::IMREAD_COLOR);
    for (auto _ : state) {
        auto png = encodePng(frame);
        benchmark::DoNotOptimize(png->data());
        state.counters["bytes_out"] = static_cast<double>(png->size());
    }
    state.SetItemsProcessed(state.iterations());
}

void BM_CvImencodePng640x480(benchmark::State& state) {
    const cv::Mat frame = cv::imread(recordedFrame(0).string(), cv::IMREAD_COLOR);
    for (auto _ : state) {
        std::vector<std::uint8_t> png;
        cv::imencode(".png", frame, png);
        benchmark::DoNotOptimize(png.data());
        state.counters["bytes_out"] = static_cast<double>(png.size());
    }
    state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_V4l2CameraYuyvFrame)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_V4l2CameraMjpegFrame)->Arg(80)->Arg(95)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MjpegDecode640x480)->Arg(80)->Arg(95)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_YuyvToBgr640x480)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LoadImageFile)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CvImdecodeFile)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EncodePng640x480)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CvImencodePng640x480)->Unit(benchmark::kMicrosecond);

} // namespace
} // namespace rangefinder::drivers
