// SPDX-License-Identifier: Apache-2.0
// The fused detector against the OpenCV reference on random frames and random settings.
#include <cstdint>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "app/vision/target.h"
#include "tests/unit/support/detection_diff.h"
#include "tests/unit/support/reference_detector.h"
#include "tests/unit/support/synth.h"

namespace rangefinder::vision {
namespace {

using core::PixelFormat;

// RANGEFINDER_PROPERTY_FRAMES frames in all (default 10000; 400 in the sanitizer build, whose
// Debug code is many times slower), in kShards tests that ctest runs side by side; every
// kGroup frames share one set of colour thresholds (a table costs a fifth of a second).
// RANGEFINDER_PROPERTY_FRAME=N checks frame N alone (what a failure names).
constexpr int kShards = 4;
constexpr int kGroup = 125;
#ifdef __SANITIZE_ADDRESS__
constexpr int kDefaultFrames = 400;
#else
constexpr int kDefaultFrames = 10000;
#endif

int envInt(const char* name, int fallback) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : fallback;
}

using Rng = std::mt19937;

int uniform(Rng& rng, int lo, int hi) { // [lo, hi]
    return std::uniform_int_distribution<int>(lo, hi)(rng);
}
bool chance(Rng& rng, double p) {
    return std::bernoulli_distribution(p)(rng);
}

// Anywhere in what the schema allows (app/config/schema.cpp), most often near the defaults.
RedThreshold randomThreshold(Rng& rng) {
    RedThreshold r;
    if (chance(rng, 0.25))
        return r;
    const bool wild = chance(rng, 0.2);
    auto band = [&](int& lo, int& hi, int from, int to, int loMax, int hiMax) {
        lo = wild ? uniform(rng, from, to) : uniform(rng, from, loMax);
        hi = wild ? uniform(rng, lo, to) : uniform(rng, std::min(lo + 2, hiMax), hiMax);
        hi = std::max(lo, std::min(hi, to));
    };
    band(r.hueLowMin, r.hueLowMax, 0, 179, 5, 20);
    r.hueHighMin = wild ? uniform(rng, 0, 179) : uniform(rng, 140, 175);
    r.hueHighMax = uniform(rng, r.hueHighMin, 179);
    band(r.satMin, r.satMax, 0, 255, 200, 255);
    band(r.valMin, r.valMax, 0, 255, 160, 255);
    return r;
}

VisionSettings randomSettings(Rng& rng, const RedThreshold& red) {
    VisionSettings s;
    s.red = red;
    if (chance(rng, 0.2))
        return s;
    s.erodeIterations = chance(rng, 0.1) ? uniform(rng, 0, 20) : uniform(rng, 0, 4);
    s.erodeKernelSize = chance(rng, 0.3) ? 2 * uniform(rng, 0, 7) + 1 : 3;
    s.minAreaPx = chance(rng, 0.05) ? std::exp(std::uniform_real_distribution<>(0, 18.4)(rng))
                                    : uniform(rng, 1, 400);
    s.minRoundness = std::uniform_real_distribution<>(0, 1)(rng);
    s.borderMarginPx = chance(rng, 0.2) ? uniform(rng, 0, 100) : 0;
    s.targetShape = chance(rng, 0.2) ? TargetShape::Any : TargetShape::Disc;
    s.subpixelEdge = chance(rng, 0.7);
    return s;
}

cv::Size randomSize(Rng& rng) {
    const int kind = uniform(rng, 0, 9);
    if (kind < 6)
        return {640, 480};
    if (kind == 6)
        return {1280, 720};
    if (kind == 7)
        return {uniform(rng, 1, 8), uniform(rng, 1, 8)};
    return {uniform(rng, 1, 700), uniform(rng, 1, 500)};
}

// A colour near red, often right at the thresholds so the classification is tested at its
// edges, sometimes any colour at all.
cv::Scalar randomRed(Rng& rng) {
    if (chance(rng, 0.1))
        return cv::Scalar(uniform(rng, 0, 255), uniform(rng, 0, 255), uniform(rng, 0, 255));
    const int h = chance(rng, 0.5) ? uniform(rng, 0, 14) : uniform(rng, 150, 179);
    cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(h, uniform(rng, 90, 255), uniform(rng, 70, 255))), bgr;
    cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
    const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
    return {double(c[0]), double(c[1]), double(c[2])};
}

void drawBackground(cv::Mat& frame, Rng& rng) {
    switch (uniform(rng, 0, 4)) {
    case 0:
        frame.setTo(test::kPaper);
        break;
    case 1:
        frame.setTo(cv::Scalar(uniform(rng, 0, 255), uniform(rng, 0, 255), uniform(rng, 0, 255)));
        break;
    case 2: // a gradient across the frame
        for (int x = 0; x < frame.cols; ++x)
            frame.col(x).setTo(
                cv::Scalar(200 - 150 * x / frame.cols, 220, 60 + 180 * x / frame.cols));
        break;
    case 3: // noise everywhere: many tiny components
        cv::randu(frame, cv::Scalar::all(0), cv::Scalar::all(256));
        break;
    default:
        frame.setTo(
            cv::Scalar(uniform(rng, 150, 255), uniform(rng, 150, 255), uniform(rng, 150, 255)));
    }
}

// One red shape: disc, ellipse, rectangle or polygon, anti-aliased or not.
void drawShape(cv::Mat& frame, Rng& rng, cv::Point2d centre, double radius, const cv::Scalar& c) {
    const int line = chance(rng, 0.6) ? cv::LINE_AA : cv::LINE_8;
    switch (uniform(rng, 0, 3)) {
    case 0:
        test::drawDisc(frame, centre, radius, c);
        break;
    case 1:
        cv::ellipse(frame, cv::Point(centre), cv::Size(int(radius), int(radius * 0.6) + 1),
                    uniform(rng, 0, 179), 0, 360, c, cv::FILLED, line);
        break;
    case 2:
        cv::rectangle(frame,
                      cv::Rect(int(centre.x - radius), int(centre.y - radius / 2),
                               int(2 * radius) + 1, int(radius) + 1),
                      c, cv::FILLED, line);
        break;
    default: {
        std::vector<cv::Point> points;
        for (int i = 0, n = uniform(rng, 3, 8); i < n; ++i) {
            const double a = 2 * CV_PI * i / n, r = radius * (0.5 + 0.5 * chance(rng, 0.5));
            points.emplace_back(int(centre.x + r * std::cos(a)), int(centre.y + r * std::sin(a)));
        }
        cv::fillPoly(frame, std::vector<std::vector<cv::Point>>{points}, c, line);
    }
    }
}

// Several blobs: some touching, some twins (the same shape twice: equal areas), some on the
// border; then noise and red specks.
cv::Mat randomScene(Rng& rng, cv::Size size) {
    cv::Mat frame(size, CV_8UC3);
    drawBackground(frame, rng);
    const double scale = std::max(4.0, std::min(size.width, size.height) / 4.0);
    for (int i = 0, n = uniform(rng, 0, 6); i < n; ++i) {
        const double r = std::uniform_real_distribution<>(1, scale)(rng);
        cv::Point2d c(std::uniform_real_distribution<>(-r / 2, size.width + r / 2)(rng),
                      std::uniform_real_distribution<>(-r / 2, size.height + r / 2)(rng));
        const cv::Scalar colour = randomRed(rng);
        const int seed = uniform(rng, 0, 1 << 30);
        Rng shape(seed);
        drawShape(frame, shape, c, r, colour);
        if (chance(rng, 0.3)) { // a twin beside it, or a blob touching it
            const double gap =
                chance(rng, 0.5) ? 2 * r + uniform(rng, 4, 40) : 2 * r + uniform(rng, -2, 1);
            Rng again(seed);
            drawShape(frame, again, c + cv::Point2d(gap, 0), r, colour);
        }
    }
    if (chance(rng, 0.4)) {
        cv::Mat noise(size, CV_16SC3);
        cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(uniform(rng, 1, 20)));
        frame.convertTo(frame, CV_16SC3);
        frame += noise;
        frame.convertTo(frame, CV_8UC3);
    }
    if (chance(rng, 0.3))
        for (int i = 0, n = uniform(rng, 1, size.area() / 50 + 1); i < n; ++i)
            frame.at<cv::Vec3b>(uniform(rng, 0, size.height - 1), uniform(rng, 0, size.width - 1)) =
                cv::Vec3b(34, 26, 134);
    return frame;
}

// YUYV as a camera sends it: the scene packed, sometimes with noise on the bytes themselves.
cv::Mat randomYuyv(Rng& rng, const cv::Mat& bgr) {
    cv::Mat even = bgr;
    if (bgr.cols % 2 != 0)
        cv::copyMakeBorder(bgr, even, 0, 0, 0, 1, cv::BORDER_REPLICATE);
    cv::Mat yuyv = test::toYuyv(even);
    if (chance(rng, 0.3)) {
        cv::Mat noise(yuyv.size(), CV_8UC2);
        cv::randu(noise, cv::Scalar::all(0), cv::Scalar::all(uniform(rng, 1, 12)));
        cv::add(yuyv, noise, yuyv);
    }
    return yuyv;
}

std::string describe(const VisionSettings& s) {
    const RedThreshold& r = s.red;
    std::ostringstream out;
    out << "hue " << r.hueLowMin << ".." << r.hueLowMax << " + " << r.hueHighMin << ".."
        << r.hueHighMax << ", sat " << r.satMin << ".." << r.satMax << ", val " << r.valMin << ".."
        << r.valMax << ", erode " << s.erodeIterations << "x" << s.erodeKernelSize << ", min area "
        << s.minAreaPx << ", min roundness " << s.minRoundness << ", margin " << s.borderMarginPx
        << (s.targetShape == TargetShape::Any ? ", any shape" : "")
        << (s.subpixelEdge ? ", edge" : "");
    return out.str();
}

// Frame n of the property test: its own generator, so it can be made again alone.
struct Case {
    cv::Mat frame;
    PixelFormat format;
    VisionSettings settings;
};
Case makeCase(int n) {
    Rng group(0x15u * 100003u + unsigned(n / kGroup));
    const RedThreshold red = randomThreshold(group);
    Rng rng(unsigned(n) * 2654435761u + 15u);
    // cv::randu and cv::randn draw from OpenCV's own generator: seeded per frame too, so that
    // frame n alone (RANGEFINDER_PROPERTY_FRAME) is the frame n of a whole run.
    cv::theRNG() = cv::RNG(std::uint64_t(n) * 0x9E3779B97F4A7C15u + 15u);
    Case c{{}, chance(rng, 0.5) ? PixelFormat::Yuyv : PixelFormat::Bgr, randomSettings(rng, red)};
    const cv::Mat bgr = randomScene(rng, randomSize(rng));
    c.frame = c.format == PixelFormat::Bgr ? bgr : randomYuyv(rng, bgr);
    return c;
}

// Checks frames first..last-1; a difference fails the test naming the frame.
void checkFrames(int first, int last) {
    TargetDetector fused;
    for (int n = first; n < last; ++n) {
        const Case c = makeCase(n);
        fused.setSettings(c.settings);
        test::ReferenceDetector reference(c.settings);
        const std::string diff =
            test::differences(fused.detect(c.frame, c.format), reference.detect(c.frame, c.format));
        ASSERT_EQ(diff, "") << "random frame " << n << " (RANGEFINDER_PROPERTY_FRAME=" << n
                            << "): " << c.frame.cols << "x" << c.frame.rows
                            << (c.format == PixelFormat::Bgr ? " BGR, " : " YUYV, ")
                            << describe(c.settings);
    }
}

class RandomFrames : public ::testing::TestWithParam<int> {};

TEST_P(RandomFrames, GiveTheReferenceResult) {
    if (const int only = envInt("RANGEFINDER_PROPERTY_FRAME", -1); only >= 0) {
        if (GetParam() == 0)
            checkFrames(only, only + 1);
        return;
    }
    const int total = envInt("RANGEFINDER_PROPERTY_FRAMES", kDefaultFrames);
    const int per = (total + kShards - 1) / kShards;
    checkFrames(GetParam() * per, std::min(total, (GetParam() + 1) * per));
}
INSTANTIATE_TEST_SUITE_P(Shard, RandomFrames, ::testing::Range(0, kShards));

} // namespace
} // namespace rangefinder::vision
