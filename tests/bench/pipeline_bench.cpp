// SPDX-License-Identifier: Apache-2.0
// Benchmarks of the ranging pipeline: one 640x480 frame through vision (BGR and YUYV), one
// stereo pair to a distance, a ten-pair reading, a tilted disc's pair through every method, and
// the cubic solve alone; a failed sanity check or a ratio below its gate exits 1.
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include "app/ranging/area_cubic_model.h"
#include "app/ranging/fused_model.h"
#include "app/ranging/reading.h"
#include "app/vision/target.h"
#include "tests/bench/bench_reporter.h"
#include "tests/unit/support/synth.h"
#include "tests/unit/support/tilted_disc.h"

namespace rangefinder {
namespace {

cv::Mat scene() {
    cv::Mat frame = test::paper();
    test::drawDisc(frame, {320, 240}, 69, test::kRuby);
    test::drawDisc(frame, {80, 60}, 12, test::kRuby); // a small distractor
    return frame;
}

// The first detection builds the red table (80-90 ms, vision_bench's red_table/*): outside the
// timing, or a short run (ctest's --benchmark_min_time=0.05) times the table, not the frame.
void BM_DetectBgrFrame(benchmark::State& state) {
    const cv::Mat frame = scene();
    vision::TargetDetector detector;
    detector.detect(frame);
    for (auto _ : state)
        benchmark::DoNotOptimize(detector.detect(frame));
}
BENCHMARK(BM_DetectBgrFrame)->Unit(benchmark::kMillisecond);

// The yardstick the gates divide by: OpenCV's BGR to HSV of the same frame, the first step of
// the OpenCV path, a cost the product's code does not change. In one run the machine's speed
// and load cancel out of the ratios.
void BM_YardstickBgrToHsv(benchmark::State& state) {
    const cv::Mat frame = scene();
    cv::Mat hsv;
    for (auto _ : state) {
        cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
        benchmark::DoNotOptimize(hsv.data);
    }
}
BENCHMARK(BM_YardstickBgrToHsv)->Unit(benchmark::kMillisecond);

void BM_DetectYuyvFrame(benchmark::State& state) {
    const cv::Mat frame = test::toYuyv(scene());
    vision::TargetDetector detector;
    detector.detect(frame, core::PixelFormat::Yuyv);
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
    left.detect(frame, core::PixelFormat::Yuyv); // the shared red table, outside the timing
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

// One pair of a disc turned 30 and 20 degrees at 30 cm through the fused model of a profile
// with intrinsics: both cameras' tilt-corrected pinhole fits and stereo (disc_pose.h), ~720 edge
// points a camera as at 25-30 cm.
void BM_FuseTiltedPair(benchmark::State& state) {
    const auto model = ranging::makeCalibratedModel(test::idealAreas(), test::idealRig());
    if (!model)
        return state.SkipWithError(model.error().c_str());
    const cv::Vec3d centre(40, 0, 300), normal = test::normalOf(30, 20);
    const vision::Blob left = test::blobOf(centre, normal, 0, 720);
    const vision::Blob right = test::blobOf(centre, normal, 80, 720);
    const ranging::Estimate e = (*model)->estimate(left, right);
    if (!e.distanceCm || e.methods.size() != 3 || !e.tiltDeg)
        return state.SkipWithError("the tilted pair has no fused distance of three methods");
    for (auto _ : state)
        benchmark::DoNotOptimize((*model)->estimate(left, right));
}
BENCHMARK(BM_FuseTiltedPair)->Unit(benchmark::kMicrosecond);

void BM_SolveThesisCubic(benchmark::State& state) {
    const ranging::AreaCubicModel model;
    double area = 5000;
    for (auto _ : state) {
        benchmark::DoNotOptimize(model.distanceForArea(area));
        area = area > 30000 ? 5000 : area + 17.3;
    }
}
BENCHMARK(BM_SolveThesisCubic)->Unit(benchmark::kMicrosecond);

// The README's figures as ratios to the yardstick in the same run: the yardstick's median over
// each benchmark's must be at least this (ctest fails below). Five runs of ctest's command
// (`pipeline_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// --benchmark_min_time=0.05`, 13:10 UTC, load average 13) gave 1.47-1.59 (BGR detect, 0.23 ms),
// 1.67-1.78 (YUYV, 0.20 ms) and 1.77-1.83 (the tilted pair, 0.20 ms); each gate is 0.75 of the
// least, as in vision_bench, so a step 1.33x slower fails.
constexpr std::pair<const char*, double> kOverYardstick[] = {
    {"BM_DetectBgrFrame", 1.10},  // README 0.42 ms (vision_bench's frames)
    {"BM_DetectYuyvFrame", 1.25}, // README 0.37 ms
    {"BM_FuseTiltedPair", 1.33},  // README 0.36 ms
};

} // namespace
} // namespace rangefinder

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 2;
    rangefinder::bench::BenchReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    for (const auto& [name, atLeast] : rangefinder::kOverYardstick)
        reporter.ratioGate("BM_YardstickBgrToHsv", name, atLeast);
    benchmark::Shutdown();
    return reporter.failures() == 0 ? 0 : 1;
}
