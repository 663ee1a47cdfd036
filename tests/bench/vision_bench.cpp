// SPDX-License-Identifier: Apache-2.0
// The fused detector beside the OpenCV reference and the seed's method, one thread, same frames.
//
//   vision_bench [--benchmark_repetitions=5 ...]   times all three, prints the medians' ratios
//                                                   and exits 1 below kRatioGates
//   vision_bench --once=METHOD,FORMAT,SIZE          one pass over the frames, for callgrind
//                                                   (tests/bench/vision_instructions.sh)
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "app/vision/target.h"
#include "drivers/camera/dataset.h"
#include "drivers/camera/image_file.h"
#include "tests/bench/bench_reporter.h"
#include "tests/unit/support/reference_detector.h"
#include "tests/unit/support/synth.h"

namespace rangefinder::bench {
namespace {

using core::PixelFormat;

// fused_v100: the fused detector with the thesis' brightness floor V >= 100, the default
// before issue 16 (now V >= 40), to show what the lower floor costs in one run.
const char* const kMethods[] = {"reference", "seed", "fused", "fused_v100"};
const char* const kFormats[] = {"bgr", "yuyv"};
const cv::Size kSizes[] = {{640, 480}, {1280, 720}};

std::string sizeName(cv::Size s) {
    return std::to_string(s.width) + "x" + std::to_string(s.height);
}

// The 132 frames of tests/data/exp2 (both cameras, 25-50 cm), scaled to `size`, as BGR or
// packed YUYV.
const std::vector<cv::Mat>& frames(PixelFormat format, cv::Size size) {
    static std::map<std::pair<int, std::string>, std::vector<cv::Mat>> cache;
    auto& out = cache[{int(format), sizeName(size)}];
    if (!out.empty())
        return out;
    const auto dataset = drivers::readManifest(RANGEFINDER_TEST_DATA_DIR "/exp2");
    if (!dataset)
        throw std::runtime_error(dataset.error());
    for (const auto& row : dataset->rows)
        for (const auto& path : {dataset->leftPath(row), dataset->rightPath(row)}) {
            cv::Mat bgr = drivers::loadImage(path).value();
            if (bgr.size() != size)
                cv::resize(bgr, bgr, size, 0, 0, cv::INTER_LINEAR);
            out.push_back(format == PixelFormat::Bgr ? bgr : test::toYuyv(bgr));
        }
    return out;
}

// The thesis' method (its section 3.4): HSV, two inRange bands ORed, three 3x3 erosions, the
// moments of the mask. No components, no roundness, no edge.
class SeedMethod {
public:
    cv::Moments detect(const cv::Mat& frame, PixelFormat format) {
        const cv::Mat* bgr = &frame;
        if (format == PixelFormat::Yuyv) {
            cv::cvtColor(frame, bgr_, cv::COLOR_YUV2BGR_YUYV);
            bgr = &bgr_;
        }
        cv::cvtColor(*bgr, hsv_, cv::COLOR_BGR2HSV);
        cv::inRange(hsv_, cv::Scalar(0, 131, 100), cv::Scalar(10, 255, 235), low_);
        cv::inRange(hsv_, cv::Scalar(160, 131, 100), cv::Scalar(179, 255, 235), high_);
        cv::bitwise_or(low_, high_, mask_);
        cv::erode(mask_, eroded_, cv::Mat(), {-1, -1}, 3);
        return cv::moments(eroded_, true);
    }

private:
    cv::Mat bgr_, hsv_, low_, high_, mask_, eroded_;
};

// Detects every frame once with one method: what a benchmark iteration and callgrind count.
class Runner {
public:
    explicit Runner(const std::string& method) : method_(method) {}
    double detect(const cv::Mat& frame, PixelFormat format) {
        if (method_ == "reference")
            return reference_.detect(frame, format).candidates;
        if (method_ == "seed")
            return seed_.detect(frame, format).m00;
        if (method_ == "fused_v100")
            return fusedV100_.detect(frame, format).candidates;
        return fused_.detect(frame, format).candidates;
    }

    static vision::VisionSettings thesisFloor() {
        vision::VisionSettings s;
        s.red.valMin = 100;
        return s;
    }

private:
    std::string method_;
    test::ReferenceDetector reference_;
    SeedMethod seed_;
    vision::TargetDetector fused_;
    vision::TargetDetector fusedV100_{thesisFloor()};
};

void detectFrames(benchmark::State& state, const std::string& method, PixelFormat format,
                  cv::Size size) {
    const auto& all = frames(format, size);
    Runner runner(method);
    runner.detect(all.front(), format); // the red table, outside the timing
    std::size_t i = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(runner.detect(all[i++ % all.size()], format));
    state.SetLabel(std::to_string(all.size()) + " frames");
}

// Each frame once, in a function of its own so callgrind can count it alone
// (--toggle-collect=*measuredPass*); the warm-up pass before it makes the table.
[[gnu::noinline]] double measuredPass(Runner& runner, const std::vector<cv::Mat>& all,
                                      PixelFormat format) {
    double sum = 0;
    for (const cv::Mat& f : all)
        sum += runner.detect(f, format);
    return sum;
}

int once(const std::string& spec) {
    const auto comma = spec.find(','), comma2 = spec.rfind(',');
    const std::string method = spec.substr(0, comma),
                      format = spec.substr(comma + 1, comma2 - comma - 1);
    const PixelFormat f = format == "yuyv" ? PixelFormat::Yuyv : PixelFormat::Bgr;
    int w = 0, h = 0;
    if (std::sscanf(spec.c_str() + comma2 + 1, "%dx%d", &w, &h) != 2) {
        std::fprintf(stderr, "--once=METHOD,FORMAT,WxH: bad '%s'\n", spec.c_str());
        return 2;
    }
    const auto& all = frames(f, {w, h});
    Runner runner(method);
    runner.detect(all.front(), f);
    std::printf("%s %s %dx%d: %zu frames, checksum %g\n", method.c_str(), format.c_str(), w, h,
                all.size(), measuredPass(runner, all, f));
    return 0;
}

// The least the fused detector must be faster than the OpenCV path and than the seed's method:
// the medians' ratios of one run, so the machine's speed and load, which slow all three alike,
// cancel; ctest fails below them. Five runs of ctest's command (`vision_bench
// --benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_min_time=0.05`,
// 13:10 UTC, load average 13) gave the least ratios 14.4 / 5.43 (YUYV 640x480), 17.0 / 6.26
// (YUYV 1280x720), 13.3 / 4.53 (BGR 640x480), 15.1 / 5.14 (BGR 1280x720), each within 6 % over
// the runs; each gate is 0.75 of that, so a fused detector 1.33x slower fails. ctest runs the
// benchmarks at normal priority; at nice 19 under that load one run's BGR ratios fell to
// 0.62-0.7 of those, and such a run can fail.
struct RatioGate {
    const char* group;
    double overReference, overSeed;
};
constexpr RatioGate kRatioGates[] = {{"yuyv_640x480/", 10.8, 4.0},
                                     {"yuyv_1280x720/", 12.7, 4.7},
                                     {"bgr_640x480/", 10.0, 3.4},
                                     {"bgr_1280x720/", 11.3, 3.8}};

// Prints, after the run, how many times faster the fused detector is than each of the others,
// and holds those ratios to kRatioGates.
class RatioReporter : public BenchReporter {
public:
    void printRatios() const {
        std::printf(
            "\nmedian CPU time per frame, one thread (ms); the fused detector is N x faster\n");
        for (const char* format : kFormats)
            for (const cv::Size size : kSizes) {
                const std::string group = std::string(format) + "_" + sizeName(size) + "/";
                auto at = [&](const char* m) { return 1e3 * medianSeconds(group + m); };
                if (at("fused") <= 0)
                    continue;
                std::printf("%-15s reference %.3f  seed %.3f  fused %.4f  ->  %.1fx the reference, "
                            "%.1fx the seed; with V >= 100 %.4f (fused / that %.2f)\n",
                            group.c_str(), at("reference"), at("seed"), at("fused"),
                            at("reference") / at("fused"), at("seed") / at("fused"),
                            at("fused_v100"), at("fused") / at("fused_v100"));
            }
    }

    void gateRatios() {
        for (const RatioGate& g : kRatioGates) {
            const std::string group = g.group;
            ratioGate(group + "reference", group + "fused", g.overReference);
            ratioGate(group + "seed", group + "fused", g.overSeed);
        }
    }
};

} // namespace
} // namespace rangefinder::bench

int main(int argc, char** argv) {
    using namespace rangefinder;
    using namespace rangefinder::bench;
    cv::setNumThreads(1); // one thread for all three: the daemon's capture thread
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--once=", 7) == 0)
            return once(argv[i] + 7);
    for (const char* format : kFormats)
        for (const cv::Size size : kSizes)
            for (const char* method : kMethods) {
                const std::string m = method;
                const PixelFormat f =
                    std::string(format) == "yuyv" ? PixelFormat::Yuyv : PixelFormat::Bgr;
                benchmark::RegisterBenchmark(
                    (std::string(format) + "_" + sizeName(size) + "/" + method).c_str(),
                    [m, f, size](benchmark::State& s) { detectFrames(s, m, f, size); })
                    ->Unit(benchmark::kMillisecond);
            }
    for (const PixelFormat f : {PixelFormat::Bgr, PixelFormat::Yuyv})
        benchmark::RegisterBenchmark(f == PixelFormat::Bgr ? "red_table/bgr" : "red_table/yuyv",
                                     [f](benchmark::State& s) {
                                         for (auto _ : s)
                                             benchmark::DoNotOptimize(
                                                 vision::RedTable(f, {}).isRed(0));
                                     })
            ->Unit(benchmark::kMillisecond)
            ->Iterations(2);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 2;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.printRatios();
    reporter.gateRatios();
    benchmark::Shutdown();
    return reporter.failures() == 0 ? 0 : 1;
}
