// SPDX-License-Identifier: Apache-2.0
// Benchmarks of the ranging pipeline: one 640x480 frame through vision (BGR and YUYV), one
// stereo pair to a distance, a ten-pair reading, and the cubic solve alone.
#include <vector>

#include <benchmark/benchmark.h>

#include "app/ranging/area_cubic_model.h"
#include "app/ranging/reading.h"
#include "app/vision/target.h"
#include "tests/unit/support/synth.h"

namespace rangefinder {
namespace {

cv::Mat scene() {
    cv::Mat frame = test::paper();
    test::drawDisc(frame, {320, 240}, 69, test::kRuby);
    test::drawDisc(frame, {80, 60}, 12, test::kRuby); // a small distractor
    return frame;
}

void BM_DetectBgrFrame(benchmark::State& state) {
    const cv::Mat frame = scene();
    vision::TargetDetector detector;
    for (auto _ : state)
        benchmark::DoNotOptimize(detector.detect(frame));
}
BENCHMARK(BM_DetectBgrFrame)->Unit(benchmark::kMillisecond);

void BM_DetectYuyvFrame(benchmark::State& state) {
    const cv::Mat frame = test::toYuyv(scene());
    vision::TargetDetector detector;
    for (auto _ : state)
        benchmark::DoNotOptimize(detector.detect(frame, core::PixelFormat::Yuyv));
}
BENCHMARK(BM_DetectYuyvFrame)->Unit(benchmark::kMillisecond);

// What a press costs when the ring already holds the detections: combine ten pairs.
void BM_CombineTenPairs(benchmark::State& state) {
    const cv::Mat frame = scene();
    vision::TargetDetector detector;
    const vision::Detection d = detector.detect(frame);
    const ranging::AreaCubicModel model;
    std::vector<ranging::PairReading> pairs(10, ranging::measurePair(d, d, model));
    for (auto _ : state)
        benchmark::DoNotOptimize(ranging::combine(pairs, model));
}
BENCHMARK(BM_CombineTenPairs)->Unit(benchmark::kMicrosecond);

// The worst case of a press: ten pairs captured after it, both frames detected.
void BM_TenPairsFromFrames(benchmark::State& state) {
    const cv::Mat frame = test::toYuyv(scene());
    vision::TargetDetector left, right;
    const ranging::AreaCubicModel model;
    for (auto _ : state) {
        std::vector<ranging::PairReading> pairs;
        for (int i = 0; i < 10; ++i)
            pairs.push_back(ranging::measurePair(left.detect(frame, core::PixelFormat::Yuyv),
                                                 right.detect(frame, core::PixelFormat::Yuyv),
                                                 model));
        benchmark::DoNotOptimize(ranging::combine(pairs, model));
    }
}
BENCHMARK(BM_TenPairsFromFrames)->Unit(benchmark::kMillisecond);

void BM_SolveThesisCubic(benchmark::State& state) {
    const ranging::AreaCubicModel model;
    double area = 5000;
    for (auto _ : state) {
        benchmark::DoNotOptimize(model.distanceForArea(area));
        area = area > 30000 ? 5000 : area + 17.3;
    }
}
BENCHMARK(BM_SolveThesisCubic)->Unit(benchmark::kMicrosecond);

} // namespace
} // namespace rangefinder

BENCHMARK_MAIN();
