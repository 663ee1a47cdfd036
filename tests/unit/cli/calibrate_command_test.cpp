// SPDX-License-Identifier: Apache-2.0
// Tests of `rangefinder calibrate` and `calibrate-stereo` on synthetic frames: the profile they
// write, `measure --profile` with it, and the sets they refuse with the reason.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <sys/stat.h>

#include "app/config/profile.h"
#include "tests/unit/cli/run_cli.h"
#include "tests/unit/support/synth.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::cli {
namespace {

using ::testing::HasSubstr;

// A pinhole camera's disc: radius F / d pixels (F = 2300 px*cm), centred in the frame.
void writeDiscPair(const test::TempDir& dir, const std::string& stem, double distanceCm) {
    cv::Mat frame = test::paper();
    test::drawDisc(frame, {320, 240}, 2300 / distanceCm, test::kRuby);
    cv::imwrite((dir / (stem + "_l.png")).string(), frame);
    cv::imwrite((dir / (stem + "_r.png")).string(), frame);
}

// Pairs at `distances`, each with a manifest row.
std::string discDataset(const test::TempDir& dir, std::initializer_list<double> distances) {
    std::string manifest = "left,right,actual_cm\n";
    for (const double d : distances) {
        const std::string stem = "d" + std::to_string(int(d * 10));
        writeDiscPair(dir, stem, d);
        manifest += stem + "_l.png," + stem + "_r.png," + std::to_string(d) + "\n";
    }
    dir.write("manifest.csv", manifest);
    return dir.path().string();
}

TEST(Calibrate, WritesAProfileWhoseModelMeasuresThePairsItWasFittedOn) {
    const test::TempDir data, out;
    const std::string dataset = discDataset(data, {26, 30, 34, 38, 42, 46});
    const auto profile = (out / "p.toml").string();
    const Outcome r =
        rangefinder({"calibrate", "--dataset", dataset, "--out", profile, "--no-plot"});
    ASSERT_EQ(r.code, kMeasured) << r.err;
    EXPECT_THAT(r.out, HasSubstr("pinhole_left"));
    EXPECT_THAT(r.out, HasSubstr("cubic_centre"));
    EXPECT_THAT(r.out, HasSubstr("span 26.00-46.00 cm"));
    const auto read = config::readProfile(profile);
    ASSERT_TRUE(read) << read.error();
    ASSERT_TRUE(read->area);
    EXPECT_FALSE(read->stereo);

    const Outcome m = rangefinder({"measure", "--left", (data / "d340_l.png").string(), "--right",
                                   (data / "d340_r.png").string(), "--profile", profile, "--json"});
    ASSERT_EQ(m.code, kMeasured) << m.err;
    const auto j = nlohmann::json::parse(m.out);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_NEAR(j["distance_cm"].get<double>(), 34, 0.2);
    EXPECT_EQ(j["method"], "pinhole_left+pinhole_right");
    EXPECT_GT(j["uncertainty_cm"].get<double>(), 0);
    EXPECT_EQ(j["methods"].size(), 2u);
}

TEST(Calibrate, FlagsAReadingOutsideTheCalibratedSpan) {
    const test::TempDir data, out;
    const std::string dataset = discDataset(data, {30, 34, 38, 42});
    const auto profile = (out / "p.toml").string();
    ASSERT_EQ(rangefinder({"calibrate", "--dataset", dataset, "--out", profile, "--no-plot"}).code,
              kMeasured);
    writeDiscPair(data, "far", 60);
    const Outcome m = rangefinder({"measure", "--left", (data / "far_l.png").string(), "--right",
                                   (data / "far_r.png").string(), "--profile", profile, "--json"});
    EXPECT_EQ(m.code, kNotOk) << m.err;
    const auto j = nlohmann::json::parse(m.out);
    EXPECT_EQ(j["status"], "out_of_range");
    EXPECT_NEAR(j["distance_cm"].get<double>(), 60, 1.5);
    EXPECT_EQ(j["methods"][0]["in_span"], false);
}

TEST(Calibrate, RefusesFewerThanFourDistances) {
    const test::TempDir data, out;
    const std::string dataset = discDataset(data, {30, 34, 38});
    const Outcome r = rangefinder(
        {"calibrate", "--dataset", dataset, "--out", (out / "p.toml").string(), "--no-plot"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("four or more distances"));
    EXPECT_FALSE(std::filesystem::exists(out / "p.toml"));
}

TEST(Calibrate, NamesTheLineOfAPairWithoutADistance) {
    const test::TempDir data, out;
    discDataset(data, {30, 34, 38, 42});
    data.write("manifest.csv", "left,right,actual_cm\nd300_l.png,d300_r.png,30\n"
                               "d340_l.png,d340_r.png,\n");
    const Outcome r = rangefinder({"calibrate", "--dataset", data.path().string(), "--out",
                                   (out / "p.toml").string(), "--no-plot"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("manifest.csv:3: no actual_cm"));
}

std::string contentsOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Issue 14, defect 1: a failed plot deleted the path it was given (as root, /dev/null).
TEST(Calibrate, LeavesAnExistingFileAloneWhenThePlotFails) {
    const test::TempDir data, out;
    const std::string dataset = discDataset(data, {26, 30, 34, 38});
    const auto plot = out.write("mine.png", "a picture the user had");
    const Outcome r =
        rangefinder({"calibrate", "--dataset", dataset, "--out", (out / "p.toml").string(),
                     "--plot", plot.string(), "--gnuplot", "false"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("the plot is not"));
    EXPECT_EQ(contentsOf(plot), "a picture the user had");
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(out.path()), {}), 2)
        << "no temporary file is left beside it";
}

TEST(Calibrate, RefusesAPlotTargetThatIsNotARegularFile) {
    const test::TempDir data, out;
    const std::string dataset = discDataset(data, {26, 30, 34, 38});
    const auto fifo = out / "plot.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const Outcome r = rangefinder({"calibrate", "--dataset", dataset, "--out",
                                   (out / "p.toml").string(), "--plot", fifo.string()});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("plot.fifo: it is a FIFO, not a regular file"));
    EXPECT_TRUE(std::filesystem::is_fifo(fifo));
}

// Issue 14, defect 5: a FIFO as --out blocked reading it as a profile to update.
TEST(Calibrate, RefusesAProfileTargetThatIsNotARegularFile) {
    const test::TempDir data, out;
    const std::string dataset = discDataset(data, {26, 30, 34, 38});
    const auto fifo = out / "p.toml";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const Outcome r =
        rangefinder({"calibrate", "--dataset", dataset, "--out", fifo.string(), "--no-plot"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("p.toml: it is a FIFO, not a regular file"));
    EXPECT_TRUE(std::filesystem::is_fifo(fifo));
}

TEST(CalibrateStereo, RefusesFramesWithoutAChessboard) {
    const test::TempDir data, out;
    discDataset(data, {30, 34, 38, 42});
    const Outcome r = rangefinder({"calibrate-stereo", "--dataset", data.path().string(), "--board",
                                   "9x6", "--square-mm", "25", "--out", (out / "p.toml").string()});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.out, HasSubstr("found in both frames of 0 of 4 pairs"));
    EXPECT_THAT(r.err, HasSubstr("calibrating needs 8 or more"));
}

// Issue 14 (smaller): nan passed the option check; 1e-300 gave OpenCV's assertion text.
TEST(CalibrateStereo, RefusesASquareSizeThatIsNoSize) {
    const test::TempDir data, out;
    discDataset(data, {30, 34, 38, 42});
    for (const char* mm : {"nan", "1e-300", "inf", "0"}) {
        const Outcome r =
            rangefinder({"calibrate-stereo", "--dataset", data.path().string(), "--board", "9x6",
                         "--square-mm", mm, "--out", (out / "p.toml").string()});
        EXPECT_EQ(r.code, kBadInput) << mm;
        EXPECT_THAT(r.err, HasSubstr("not a square side of 1 to 1000 mm")) << mm << r.err;
    }
}

TEST(CalibrateStereo, RefusesABoardSizeItCannotRead) {
    const test::TempDir data, out;
    discDataset(data, {30, 34, 38, 42});
    const Outcome r =
        rangefinder({"calibrate-stereo", "--dataset", data.path().string(), "--board", "9by6",
                     "--square-mm", "25", "--out", (out / "p.toml").string()});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("9by6"));
}

TEST(MeasureWithAProfile, NamesAMissingProfile) {
    const test::TempDir data;
    writeDiscPair(data, "a", 30);
    const Outcome r =
        rangefinder({"measure", "--left", (data / "a_l.png").string(), "--right",
                     (data / "a_r.png").string(), "--profile", (data / "none.toml").string()});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("none.toml"));
}

} // namespace
} // namespace rangefinder::cli
