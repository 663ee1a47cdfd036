// SPDX-License-Identifier: Apache-2.0
// The accuracy report: the thesis' table from `measure --table` and the plot from `report`.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/data/data_support.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::datatest {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string f; in >> f;)
        out.push_back(f);
    return out;
}

TEST(TheAccuracyTable, HasTheThesisColumnsAndOneRowPerDistance) {
    const cli::Outcome r = runCli({"measure", "--dataset", dataDir("exp2").string(), "--table"});
    ASSERT_NE(r.code, 2) << r.err;
    const std::vector<std::string> table = cli::splitLines(r.out);
    ASSERT_EQ(table.size(), 1u + 11u + 1u); // header, 25..50 cm, the error line
    for (const char* column : {"Actual(cm)", "Left area", "Right area", "Mean area", "Distance(cm)",
                               "Error(%)", "s/sqrt(n)"})
        EXPECT_NE(table[0].find(column), std::string::npos) << column;
    for (int i = 0; i < 11; ++i) {
        const std::vector<std::string> f = fields(table[1 + i]);
        ASSERT_EQ(f.size(), 9u) << table[1 + i];
        EXPECT_DOUBLE_EQ(std::stod(f[0]), 25.0 + 2.5 * i);
        EXPECT_EQ(f[7], "6/6");
    }
    EXPECT_EQ(table.back().rfind("max |error| ", 0), 0u) << table.back();
}

TEST(TheAccuracyTable, AveragesTheRepeatsBeforeAskingTheModel) {
    // Table 4.3 -> 4.4: the mean of the repeats' areas, then the distance of that mean.
    const cli::Outcome json = runCli({"measure", "--dataset", dataDir("exp2").string(), "--json"});
    double left = 0, right = 0;
    int n = 0;
    for (const std::string& line : cli::splitLines(json.out)) {
        const auto j = nlohmann::json::parse(line);
        if (j.contains("actual_cm") && j["actual_cm"] == 35.0) {
            left += j["left"]["area"].get<double>();
            right += j["right"]["area"].get<double>();
            ++n;
        }
    }
    ASSERT_EQ(n, 6);
    const ranging::AreaCubicModel model;
    const double meanArea = (left + right) / (2 * n);
    const double distance = *model.distanceForArea(meanArea);
    const cli::Outcome r = runCli({"measure", "--dataset", dataDir("exp2").string(), "--table"});
    const std::vector<std::string> f = fields(cli::splitLines(r.out)[5]); // 25 27.5 30 32.5 [35]
    ASSERT_EQ(f[0], "35.0");
    EXPECT_NEAR(std::stod(f[1]), left / n, 0.05);
    EXPECT_NEAR(std::stod(f[2]), right / n, 0.05);
    EXPECT_NEAR(std::stod(f[3]), meanArea, 0.05);
    EXPECT_NEAR(std::stod(f[4]), distance, 0.005);
    EXPECT_NEAR(std::stod(f[5]), (distance - 35) / 35 * 100, 0.005);
}

TEST(TheAccuracyTable, KeepsEachRowWithoutAnActualDistanceApart) {
    // Five negatives have no actual_cm; two unknown distances are not one distance.
    const cli::Outcome r =
        runCli({"measure", "--dataset", dataDir("negatives").string(), "--table"});
    int unknown = 0;
    for (const std::string& line : cli::splitLines(r.out))
        unknown += !line.empty() && fields(line)[0] == "-";
    EXPECT_EQ(unknown, 5);
}

TEST(TheAccuracyTable, WritesADistanceWithTheDecimalsItNeeds) {
    const cli::Outcome r = runCli({"measure", "--dataset", dataDir("calib").string(), "--table"});
    EXPECT_EQ(fields(cli::splitLines(r.out)[1])[0], "26.25");
    const cli::Outcome t = runCli({"measure", "--dataset", dataDir("exp4").string(), "--table"});
    EXPECT_EQ(fields(cli::splitLines(t.out)[1])[0], "26.8");
}

class TheAccuracyReport : public ::testing::Test {
protected:
    test::TempDir dir_;
};

// Pixels near an RGB colour (the plot's red: the model curve, the error line).
int pixelsNear(const cv::Mat& bgr, cv::Vec3b rgb) {
    cv::Mat mask;
    const cv::Scalar c(rgb[2], rgb[1], rgb[0]);
    cv::inRange(bgr, c - cv::Scalar::all(30), c + cv::Scalar::all(30), mask);
    return cv::countNonZero(mask);
}

TEST_F(TheAccuracyReport, DrawsBothPanelsToAPng) {
    const fs::path plot = dir_.path() / "exp2.png";
    const cli::Outcome r =
        runCli({"report", "--dataset", dataDir("exp2").string(), "--plot", plot.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("66 pairs at 11 distances"), std::string::npos) << r.out;
    const cv::Mat image = cv::imread(plot.string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(image.empty());
    EXPECT_EQ(image.cols, 900);
    EXPECT_EQ(image.rows, 1000);
    const cv::Vec3b red(192, 57, 43);
    EXPECT_GT(pixelsNear(image.rowRange(0, 500), red), 500);    // the model curve
    EXPECT_GT(pixelsNear(image.rowRange(500, 1000), red), 500); // the error line
}

TEST_F(TheAccuracyReport, SaysSoWhenGnuplotIsMissing) {
    const fs::path plot = dir_.path() / "p.png";
    const cli::Outcome r = runCli({"report", "--dataset", dataDir("sample").string(), "--plot",
                                   plot.string(), "--gnuplot", "/nonexistent/gnuplot"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("cannot run /nonexistent/gnuplot"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("gnuplot-nox"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(fs::exists(plot));
}

TEST_F(TheAccuracyReport, PassesOnGnuplotsFailure) {
    const cli::Outcome r = runCli({"report", "--dataset", dataDir("sample").string(), "--plot",
                                   (dir_.path() / "p.png").string(), "--gnuplot", "false"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("false failed (exit 1)"), std::string::npos) << r.err;
}

TEST_F(TheAccuracyReport, SaysSoWhenItCannotWriteThePlot) {
    const cli::Outcome r = runCli({"report", "--dataset", dataDir("sample").string(), "--plot",
                                   (dir_.path() / "no" / "such" / "dir.png").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("No such file or directory"), std::string::npos) << r.err;
}

TEST_F(TheAccuracyReport, RefusesADatasetWithoutActualDistances) {
    fs::copy_file(dataDir("sample") / "left.png", dir_.path() / "l.png");
    fs::copy_file(dataDir("sample") / "right.png", dir_.path() / "r.png");
    std::ofstream(dir_.path() / "manifest.csv") << "left,right,actual_cm\nl.png,r.png,\n";
    const cli::Outcome r = runCli(
        {"report", "--dataset", dir_.path().string(), "--plot", (dir_.path() / "p.png").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("nothing to plot"), std::string::npos) << r.err;
}

TEST_F(TheAccuracyReport, NamesTheManifestLineOfABadPair) {
    std::ofstream(dir_.path() / "manifest.csv") << "left,right,actual_cm\nmissing.png,r.png,30\n";
    const cli::Outcome r = runCli(
        {"report", "--dataset", dir_.path().string(), "--plot", (dir_.path() / "p.png").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("manifest.csv:2: "), std::string::npos) << r.err;
}

TEST_F(TheAccuracyReport, RefusesBadSettingsWithTheConfigExitCode) {
    const fs::path config = dir_.write("bad.toml", "vision = [unclosed\n");
    const cli::Outcome r = runCli({"report", "--dataset", dataDir("sample").string(), "--plot",
                                   (dir_.path() / "p.png").string(), "--config", config.string()});
    EXPECT_EQ(r.code, 78);
    EXPECT_NE(r.err.find("bad.toml"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_.path() / "p.png"));
}

// Issue 14, defect 1: report truncated the plot first and removed it on any failure.
TEST_F(TheAccuracyReport, LeavesAnExistingFileAloneWhenItFails) {
    const fs::path plot = dir_.write("mine.png", "a picture the user had");
    const fs::path config = dir_.write("bad.toml", "vision = [unclosed\n");
    EXPECT_EQ(runCli({"report", "--dataset", dataDir("sample").string(), "--plot", plot.string(),
                      "--config", config.string()})
                  .code,
              78);
    EXPECT_EQ(runCli({"report", "--dataset", dataDir("sample").string(), "--plot", plot.string(),
                      "--gnuplot", "false"})
                  .code,
              2);
    std::ifstream in(plot);
    std::string kept;
    std::getline(in, kept);
    EXPECT_EQ(kept, "a picture the user had");
}

TEST_F(TheAccuracyReport, RefusesAPlotTargetThatIsNotARegularFile) {
    const cli::Outcome r =
        runCli({"report", "--dataset", dataDir("sample").string(), "--plot", dir_.path().string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("it is a directory"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_directory(dir_.path()));
}

} // namespace
} // namespace rangefinder::datatest
