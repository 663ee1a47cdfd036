// SPDX-License-Identifier: Apache-2.0
// The fused detector against the OpenCV reference on every recorded frame, and its controls.
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/vision/target.h"
#include "drivers/camera/image_file.h"
#include "tests/unit/support/detection_diff.h"
#include "tests/unit/support/reference_detector.h"
#include "tests/unit/support/synth.h"

namespace rangefinder::datatest {
namespace {

std::filesystem::path dataDir(const std::string& name = {}) {
    return std::filesystem::path(RANGEFINDER_TEST_DATA_DIR) / name;
}

using core::PixelFormat;
using vision::VisionSettings;

struct Frame {
    std::string name; // dataset/file
    cv::Mat bgr;
};

// Every image of every dataset in tests/data, read once.
const std::vector<Frame>& everyFrame() {
    static const std::vector<Frame> frames = [] {
        std::vector<Frame> out;
        for (const auto& entry : std::filesystem::recursive_directory_iterator(dataDir())) {
            const std::string ext = entry.path().extension().string();
            if (ext != ".jpg" && ext != ".png")
                continue;
            auto bgr = drivers::loadImage(entry.path());
            EXPECT_TRUE(bgr) << bgr.error();
            if (bgr)
                out.push_back({std::filesystem::relative(entry.path(), dataDir()).string(), *bgr});
        }
        std::sort(out.begin(), out.end(),
                  [](const Frame& a, const Frame& b) { return a.name < b.name; });
        return out;
    }();
    return frames;
}

// The first frame where the two detectors differ, named with its format and what differs;
// empty when they agree on all. `frames` counts the frames compared.
std::string firstDifference(vision::TargetDetector& fused, const VisionSettings& settings,
                            int& frames) {
    test::ReferenceDetector reference(settings);
    frames = 0;
    for (const Frame& f : everyFrame()) {
        for (const PixelFormat format : {PixelFormat::Bgr, PixelFormat::Yuyv}) {
            if (format == PixelFormat::Yuyv && f.bgr.cols % 2 != 0)
                continue;
            const cv::Mat frame = format == PixelFormat::Bgr ? f.bgr : test::toYuyv(f.bgr);
            const std::string diff =
                test::differences(fused.detect(frame, format), reference.detect(frame, format));
            ++frames;
            if (!diff.empty())
                return f.name + (format == PixelFormat::Bgr ? " (BGR): " : " (YUYV): ") + diff;
        }
    }
    return {};
}

VisionSettings boardSettings() { // tests/data/board's README: one erosion, any shape
    VisionSettings s;
    s.erodeIterations = 1;
    s.targetShape = vision::TargetShape::Any;
    return s;
}

TEST(TheFusedDetector, GivesTheReferenceResultOnEveryRecordedFrame) {
    ASSERT_GT(everyFrame().size(), 800u);
    for (const VisionSettings& settings : {VisionSettings{}, boardSettings()}) {
        vision::TargetDetector fused(settings);
        int frames = 0;
        EXPECT_EQ(firstDifference(fused, settings, frames), "");
        EXPECT_EQ(frames, 2 * int(everyFrame().size()));
    }
}

// The controls: the comparison above fails, naming the frame, when the fused detector is
// wrong in one table entry or one erosion step.

// The colour most of the target's pixels have in the first exp2 frame, as YUYV.
vision::ColourKey commonestRedColour() {
    const cv::Mat yuyv =
        test::toYuyv(drivers::loadImage(dataDir("exp2") / "25.0cm_01_left.jpg").value());
    const auto table = vision::RedTable::shared(PixelFormat::Yuyv, {});
    std::map<vision::ColourKey, int> count;
    for (int y = 0; y < yuyv.rows; ++y)
        for (int x = 0; x < yuyv.cols; ++x) {
            const std::uint8_t* pair = yuyv.ptr<std::uint8_t>(y) + 4 * (x / 2);
            const auto key = vision::colourKey(pair[1], pair[3], pair[2 * (x % 2)]);
            if (table->isRed(key))
                ++count[key];
        }
    return std::max_element(count.begin(), count.end(),
                            [](const auto& a, const auto& b) { return a.second < b.second; })
        ->first;
}

TEST(ThePropertyTest, FailsNamingTheFrameWhenOneTableEntryIsWrong) {
    auto wrong = std::make_shared<vision::RedTable>(PixelFormat::Yuyv, vision::RedThreshold{});
    wrong->set(commonestRedColour(), false);
    vision::TargetDetector fused;
    fused.useTable(wrong);
    int frames = 0;
    const std::string diff = firstDifference(fused, {}, frames);
    EXPECT_NE(diff.find("(YUYV): "), std::string::npos) << diff;
    EXPECT_NE(diff.find("area"), std::string::npos) << diff;
    std::cout << "one table entry wrong: " << diff << "\n";
}

TEST(ThePropertyTest, FailsNamingTheFrameWhenOneErosionStepIsMissing) {
    VisionSettings oneLess;
    oneLess.erodeIterations = VisionSettings{}.erodeIterations - 1;
    vision::TargetDetector fused(oneLess);
    int frames = 0;
    const std::string diff = firstDifference(fused, {}, frames);
    EXPECT_NE(diff.find(".jpg (BGR): "), std::string::npos) << diff;
    std::cout << "one erosion step missing: " << diff << "\n";
}

} // namespace
} // namespace rangefinder::datatest
