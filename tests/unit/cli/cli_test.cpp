// SPDX-License-Identifier: Apache-2.0
// Tests of `rangefinder solve` and `rangefinder measure`: the JSON contract, exit codes and
// every kind of bad input, run in-process through cli::run.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/cli/cli.h"
#include "app/version/version.h"
#include "tests/unit/cli/run_cli.h"
#include "tests/unit/support/image_bytes.h"
#include "tests/unit/support/synth.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using Json = nlohmann::ordered_json;

// A frame with a ruby disc of drawn radius `r` at (x, y), written as PNG.
std::filesystem::path discFrame(const test::TempDir& dir, const std::string& name, double x,
                                double y, double r) {
    cv::Mat frame = test::paper();
    test::drawDisc(frame, {x, y}, r, test::kRuby);
    const auto path = dir / name;
    cv::imwrite(path.string(), frame);
    return path;
}

std::string readBytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---- solve -----------------------------------------------------------------------------

TEST(Solve, PrintsTheContractsJsonForAnAreaInRange) {
    const Outcome r = rangefinder({"solve", "--area", "13466.3", "--json"});
    EXPECT_EQ(r.code, kMeasured);
    const Json j = Json::parse(r.out);
    EXPECT_EQ(j.dump().substr(0, 8), R"({"area":)"); // field order: area, distance_cm, status
    EXPECT_EQ(j["area"], 13466.3);
    EXPECT_NEAR(j["distance_cm"].get<double>(), 32.58, 0.01);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(r.err, "");
}

TEST(Solve, ReportsOutOfRangeWithTheRootAndExitsOne) {
    const Outcome r = rangefinder({"solve", "--area", "29167.1", "--json"});
    EXPECT_EQ(r.code, kNotOk);
    const Json j = Json::parse(r.out);
    EXPECT_NEAR(j["distance_cm"].get<double>(), 21.91, 0.01);
    EXPECT_EQ(j["status"], "out_of_range");
}

TEST(Solve, PrintsAPlainLineWithoutJson) {
    const Outcome r = rangefinder({"solve", "--area", "13466.3"});
    EXPECT_EQ(r.code, kMeasured);
    EXPECT_EQ(r.out, "32.58 cm  ok\n");
}

// Issue 14 (smaller): an area beyond the cubic printed a negative distance.
TEST(Solve, PrintsNoDistanceForAnAreaWithoutAPositiveRoot) {
    const Outcome r = rangefinder({"solve", "--area", "1e308", "--json"});
    EXPECT_EQ(r.code, kNotOk);
    EXPECT_THAT(r.out, HasSubstr("\"distance_cm\":null,\"status\":\"out_of_range\""));
}

TEST(Solve, RefusesANegativeZeroOrNonFiniteArea) {
    for (const char* bad : {"-5", "0", "nan", "inf", "-inf", "abc", "12x", ""}) {
        const Outcome r = rangefinder({"solve", "--area", bad, "--json"});
        EXPECT_EQ(r.code, kBadInput) << bad;
        EXPECT_EQ(r.out, "") << bad;
        EXPECT_THAT(r.err, HasSubstr("--area")) << bad;
    }
}

TEST(Solve, WithoutAnAreaIsAUsageError) {
    const Outcome r = rangefinder({"solve"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("--area"));
}

// ---- measure, one pair -----------------------------------------------------------------

TEST(MeasureAPair, ReturnsBothAreasCentroidsAndADistance) {
    test::TempDir dir;
    const auto l = discFrame(dir, "l.png", 330, 240, 69);
    const auto r = discFrame(dir, "r.png", 310, 240, 69);
    const Outcome run = rangefinder({"measure", "--left", l, "--right", r, "--json"});
    ASSERT_EQ(run.code, kMeasured) << run.out << run.err;
    const Json j = Json::parse(run.out);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["left"]["status"], "ok");
    EXPECT_NEAR(j["left"]["cx"].get<double>(), 330, 0.1);
    EXPECT_NEAR(j["right"]["cx"].get<double>(), 310, 0.1);
    EXPECT_NEAR(j["left"]["cy"].get<double>(), 240, 0.1);
    EXPECT_GT(j["left"]["area"].get<double>(), 13000);
    EXPECT_EQ(j["left"]["area"], j["right"]["area"]);
    EXPECT_DOUBLE_EQ(j["area_mean"].get<double>(), j["left"]["area"].get<double>());
    const double d = j["distance_cm"].get<double>();
    EXPECT_GT(d, 25);
    EXPECT_LT(d, 50);
    EXPECT_FALSE(j.contains("actual_cm"));
}

TEST(MeasureAPair, WithTheDiscTouchingTheBorderIsCutOff) {
    test::TempDir dir;
    const auto l = discFrame(dir, "l.png", 600, 240, 69);
    const auto r = discFrame(dir, "r.png", 550, 240, 69);
    const Outcome run = rangefinder({"measure", "--left", l, "--right", r, "--json"});
    EXPECT_EQ(run.code, kNotOk);
    const Json j = Json::parse(run.out);
    EXPECT_EQ(j["status"], "target_cut_off");
    EXPECT_EQ(j["left"]["status"], "target_cut_off");
    EXPECT_EQ(j["right"]["status"], "ok");
    EXPECT_TRUE(j["distance_cm"].is_null());
}

TEST(MeasureAPair, WithNoRedIsNoTarget) {
    test::TempDir dir;
    const auto p = dir / "blank.png";
    cv::imwrite(p.string(), test::paper());
    const Outcome run = rangefinder({"measure", "--left", p, "--right", p, "--json"});
    EXPECT_EQ(run.code, kNotOk);
    const Json j = Json::parse(run.out);
    EXPECT_EQ(j["status"], "no_target");
    EXPECT_EQ(j["left"]["area"], 0);
    EXPECT_TRUE(j["left"]["cx"].is_null());
}

TEST(MeasureAPair, ReadsJpegFramesToo) {
    test::TempDir dir;
    cv::Mat frame = test::paper();
    test::drawDisc(frame, {320, 240}, 69, test::kRuby);
    const auto p = dir / "f.jpg";
    cv::imwrite(p.string(), frame, {cv::IMWRITE_JPEG_QUALITY, 90});
    const Outcome run = rangefinder({"measure", "--left", p, "--right", p, "--json"});
    EXPECT_EQ(run.code, kMeasured) << run.err;
}

// ---- bad input -------------------------------------------------------------------------

struct BadPair {
    Outcome run;
    std::filesystem::path culprit;
};

// Measures a good left frame against a right "frame" written by `make`.
template <typename Make> BadPair measureAgainst(const test::TempDir& dir, Make make) {
    const auto good = discFrame(dir, "good.png", 320, 240, 69);
    const auto bad = make(dir);
    return {rangefinder({"measure", "--left", good, "--right", bad, "--json"}), bad};
}

void expectBadInput(const BadPair& b, const std::string& why) {
    EXPECT_EQ(b.run.code, kBadInput) << why;
    EXPECT_EQ(b.run.out, "") << why;
    EXPECT_THAT(b.run.err, HasSubstr(b.culprit.string())) << why;
    EXPECT_THAT(b.run.err, HasSubstr(why));
    EXPECT_EQ(std::count(b.run.err.begin(), b.run.err.end(), '\n'), 1) << b.run.err;
}

TEST(MeasureBadInput, AMissingFileIsNamed) {
    test::TempDir dir;
    expectBadInput(measureAgainst(dir, [](auto& d) { return d / "nope.png"; }), "No such file");
}

TEST(MeasureBadInput, AnEmptyFileIsNamed) {
    test::TempDir dir;
    expectBadInput(measureAgainst(dir, [](auto& d) { return d.write("empty.png", ""); }),
                   "empty file");
}

TEST(MeasureBadInput, AFileThatIsNoImageIsNamed) {
    test::TempDir dir;
    expectBadInput(
        measureAgainst(dir, [](auto& d) { return d.write("notes.png", "left,right\n"); }),
        "not a PNG or JPEG");
}

TEST(MeasureBadInput, ATruncatedPngIsNamed) {
    test::TempDir dir;
    expectBadInput(measureAgainst(dir,
                                  [](auto& d) {
                                      const auto full = discFrame(d, "full.png", 320, 240, 69);
                                      const std::string bytes = readBytes(full);
                                      return d.write("cut.png", bytes.substr(0, bytes.size() / 2));
                                  }),
                   "truncated PNG");
}

TEST(MeasureBadInput, ATruncatedJpegIsNamed) {
    test::TempDir dir;
    expectBadInput(measureAgainst(dir,
                                  [](auto& d) {
                                      cv::Mat frame = test::paper();
                                      std::vector<uchar> jpeg;
                                      cv::imencode(".jpg", frame, jpeg);
                                      return d.write("cut.jpg",
                                                     std::string(jpeg.begin(),
                                                                 jpeg.begin() + jpeg.size() / 2));
                                  }),
                   "truncated JPEG");
}

TEST(MeasureBadInput, ACorruptPngBodyIsNamed) {
    test::TempDir dir;
    expectBadInput(measureAgainst(dir,
                                  [](auto& d) {
                                      const auto full = discFrame(d, "full.png", 320, 240, 69);
                                      std::string bytes = readBytes(full);
                                      // Keep the signature and IEND, garble the chunks between.
                                      for (std::size_t i = 40; i + 20 < bytes.size(); i += 7)
                                          bytes[i] = char(bytes[i] ^ 0x5A);
                                      return d.write("garbled.png", bytes);
                                  }),
                   "cannot decode");
}

// Issue 14, defect 3: a JPEG with data missing from its middle decoded "fine" through
// cv::imdecode and was measured `ok` at a wrong distance (exit 0).
TEST(MeasureBadInput, ADamagedJpegIsNamed) {
    test::TempDir dir;
    expectBadInput(measureAgainst(dir,
                                  [](auto& d) {
                                      cv::Mat frame = test::paper();
                                      test::drawDisc(frame, {320, 240}, 69, test::kRuby);
                                      return d.write("damaged.jpg",
                                                     test::asString(test::withDataCutOut(
                                                         test::jpegOf(frame))));
                                  }),
                   "corrupt JPEG data: premature end of data segment");
}

// Issue 14, defect 4: a 30000x30000 header took minutes and gigabytes before "sizes differ".
TEST(MeasureBadInput, AHeaderBeyondTheSizeLimitIsNamed) {
    test::TempDir dir;
    expectBadInput(measureAgainst(dir,
                                  [](auto& d) {
                                      return d.write(
                                          "huge.jpg",
                                          test::asString(test::withJpegSize(
                                              test::jpegOf(test::paper({64, 48})), 30000, 30000)));
                                  }),
                   "the header says 30000x30000, larger than an image may be");
}

// Issue 14, defect 8: bytes after IEND were called "truncated".
TEST(MeasureBadInput, APngWithBytesAfterItsEndIsNamedForWhatItIs) {
    test::TempDir dir;
    const BadPair b = measureAgainst(dir, [](auto& d) {
        const std::string bytes = readBytes(discFrame(d, "full.png", 320, 240, 69));
        return d.write("appended.png", bytes + "trailing junk");
    });
    expectBadInput(b, "13 bytes after the IEND chunk");
    EXPECT_THAT(b.run.err, ::testing::Not(HasSubstr("truncated")));
}

TEST(MeasureBadInput, FramesOfDifferentSizesAreNamed) {
    test::TempDir dir;
    const BadPair b = measureAgainst(dir, [](auto& d) {
        const auto p = d / "small.png";
        cv::imwrite(p.string(), test::paper({320, 240}));
        return p;
    });
    expectBadInput(b, "320x240");
    EXPECT_THAT(b.run.err, HasSubstr("640x480"));
}

TEST(MeasureBadInput, LeftWithoutRightIsAUsageError) {
    const Outcome r = rangefinder({"measure", "--left", "a.png"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("--right"));
}

TEST(MeasureBadInput, NothingToMeasureIsAUsageError) {
    const Outcome r = rangefinder({"measure"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_EQ(r.out, "");
}

TEST(MeasureBadInput, ATableWithoutADatasetIsAUsageError) {
    const Outcome r = rangefinder({"measure", "--left", "a", "--right", "b", "--table"});
    EXPECT_EQ(r.code, kBadInput);
}

// ---- measure, dataset ------------------------------------------------------------------

struct DatasetFixture : ::testing::Test {
    test::TempDir dir;
    void SetUp() override {
        discFrame(dir, "l1.png", 330, 240, 69);
        discFrame(dir, "r1.png", 310, 240, 69);
        discFrame(dir, "l2.png", 330, 240, 60);
        discFrame(dir, "r2.png", 310, 240, 60);
        discFrame(dir, "cut.png", 625, 240, 60);
    }
};

TEST_F(DatasetFixture, PrintsOneJsonLinePerPairAndASummary) {
    dir.write("manifest.csv", "left,right,actual_cm\n"
                              "l1.png,r1.png,32.5\n"
                              "l2.png,r2.png,35\n"
                              "cut.png,r2.png,35\n");
    const Outcome r = rangefinder({"measure", "--dataset", dir.path(), "--json"});
    EXPECT_EQ(r.code, kNotOk) << r.err; // one pair is cut off
    const auto lines = jsonLines(r.out);
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0]["status"], "ok");
    EXPECT_EQ(lines[0]["actual_cm"], 32.5);
    EXPECT_TRUE(lines[0]["error_pct"].is_number());
    EXPECT_EQ(lines[2]["status"], "target_cut_off");
    EXPECT_TRUE(lines[2]["error_pct"].is_null());
    const Json& s = lines[3]["summary"];
    EXPECT_EQ(s["count"], 3);
    EXPECT_EQ(s["ok"], 2);
    const double e0 = std::abs(lines[0]["error_pct"].get<double>());
    const double e1 = std::abs(lines[1]["error_pct"].get<double>());
    EXPECT_NEAR(s["max_error_pct"].get<double>(), std::max(e0, e1), 1e-3);
    EXPECT_NEAR(s["mean_error_pct"].get<double>(), (e0 + e1) / 2, 1e-3);
}

TEST_F(DatasetFixture, WithoutActualDistancesHasNoErrors) {
    dir.write("manifest.csv", "left,right\nl1.png,r1.png\n");
    const Outcome r = rangefinder({"measure", "--dataset", dir.path(), "--json"});
    EXPECT_EQ(r.code, kMeasured) << r.err;
    const auto lines = jsonLines(r.out);
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_FALSE(lines[0].contains("actual_cm"));
    EXPECT_TRUE(lines[1]["summary"]["max_error_pct"].is_null());
}

TEST_F(DatasetFixture, PrintsTheThesisTableGroupedByActualDistance) {
    dir.write("manifest.csv", "left,right,actual_cm\n"
                              "l1.png,r1.png,32.5\n"
                              "l1.png,r1.png,32.5\n"
                              "l2.png,r2.png,35\n");
    const Outcome r = rangefinder({"measure", "--dataset", dir.path(), "--table"});
    EXPECT_EQ(r.code, kMeasured) << r.err;
    std::istringstream in(r.out);
    std::string header, row1, row2, error, extra;
    std::getline(in, header);
    std::getline(in, row1);
    std::getline(in, row2);
    std::getline(in, error);
    EXPECT_FALSE(std::getline(in, extra));
    EXPECT_THAT(error, HasSubstr("max |error| "));
    for (const char* column : {"Actual(cm)", "Left area", "Right area", "Mean area", "Distance(cm)",
                               "Error(%)", "s/sqrt(n)"})
        EXPECT_THAT(header, HasSubstr(column));
    EXPECT_THAT(row1, HasSubstr("32.5"));
    EXPECT_THAT(row1, HasSubstr("2/2"));
    EXPECT_THAT(row2, HasSubstr("35.0"));
}

TEST_F(DatasetFixture, AManifestWithoutARightColumnIsNamedWithItsLine) {
    dir.write("manifest.csv", "left,actual_cm\nl1.png,32.5\n");
    const Outcome r = rangefinder({"measure", "--dataset", dir.path(), "--json"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(r.err, HasSubstr("manifest.csv:1:"));
    EXPECT_THAT(r.err, HasSubstr("'right'"));
}

TEST_F(DatasetFixture, ANonNumericDistanceIsNamedWithItsLine) {
    dir.write("manifest.csv", "left,right,actual_cm\nl1.png,r1.png,32.5\nl2.png,r2.png,far\n");
    const Outcome r = rangefinder({"measure", "--dataset", dir.path(), "--json"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(r.err, HasSubstr("manifest.csv:3:"));
    EXPECT_THAT(r.err, HasSubstr("'far' is not a number"));
}

// Issue 14, defect 8: a header-only manifest measured 0 pairs and exited 0.
TEST_F(DatasetFixture, AManifestWithoutPairsIsBadInput) {
    dir.write("manifest.csv", "left,right,actual_cm\n");
    const Outcome r = rangefinder({"measure", "--dataset", dir.path(), "--json"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(r.err, HasSubstr("manifest.csv: no pairs to measure"));
}

TEST_F(DatasetFixture, ARowWithAMissingFieldIsNamedWithItsLine) {
    dir.write("manifest.csv", "left,right,actual_cm\nl1.png,32.5\n");
    const Outcome r = rangefinder({"measure", "--dataset", dir.path()});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("manifest.csv:2: expected 3 fields, found 2"));
}

TEST_F(DatasetFixture, AMissingImageStopsTheRunBeforeAnythingIsPrinted) {
    dir.write("manifest.csv", "left,right,actual_cm\nl1.png,r1.png,32.5\ngone.png,r2.png,35\n");
    const Outcome r = rangefinder({"measure", "--dataset", dir.path(), "--json"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_EQ(r.out, "");
    EXPECT_THAT(r.err, HasSubstr("manifest.csv:3:"));
    EXPECT_THAT(r.err, HasSubstr("gone.png"));
}

TEST_F(DatasetFixture, AFolderWithoutAManifestIsNamed) {
    const Outcome r = rangefinder({"measure", "--dataset", dir.path()});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("manifest.csv"));
}

// ---- settings --------------------------------------------------------------------------

TEST(ABadSettingsFile, StopsMeasureAndSolveWithItsLineAndExit78) {
    test::TempDir dir;
    const auto bad = dir.write("rf.toml", "[vision]\nsat_min = 999\n");
    const auto l = discFrame(dir, "l.png", 330, 240, 69);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"measure", "--config", bad, "--left", l, "--right", l},
          std::vector<std::string>{"solve", "--config", bad, "--area", "13466.3"}}) {
        const Outcome r = rangefinder(args);
        EXPECT_EQ(r.code, kBadConfig);
        EXPECT_EQ(r.out, "");
        EXPECT_THAT(r.err, HasSubstr(bad.string() + ":2: vision.sat_min: 999 is outside"));
    }
}

TEST(ASettingsFile, ChangesWhatMeasureSees) {
    test::TempDir dir;
    const auto l = discFrame(dir, "l.png", 330, 240, 69);
    const auto strict = dir.write("rf.toml", "[vision]\nsat_min = 250\n"); // ruby's S is 205
    const Outcome r =
        rangefinder({"measure", "--config", strict, "--left", l, "--right", l, "--json"});
    EXPECT_EQ(r.code, kNotOk);
    EXPECT_EQ(Json::parse(r.out)["status"], "no_target");
}

TEST(ConfigCheck, SaysOkForTheExampleAnd78ForABadFile) {
    test::TempDir dir;
    const Outcome example = rangefinder({"config", "--example"});
    EXPECT_EQ(example.code, 0);
    const auto good = dir.write("good.toml", example.out);
    EXPECT_EQ(rangefinder({"config", "--check", good}).code, 0);
    const auto bad = dir.write("bad.toml", "[measure]\ncapture = \"later\"\n");
    const Outcome r = rangefinder({"config", "--check", bad});
    EXPECT_EQ(r.code, kBadConfig);
    EXPECT_THAT(r.err, HasSubstr(":2: measure.capture:"));
}

// Issue 14, defect 7: config --check said ok for a profile that measure then refused.
TEST(ConfigCheck, LoadsTheProfileTheSettingsName) {
    test::TempDir dir;
    const auto settings = dir.write("rf.toml", "[ranging]\nprofile = \"gone.toml\"\n");
    const Outcome r = rangefinder({"config", "--check", settings});
    EXPECT_EQ(r.code, kBadConfig);
    EXPECT_THAT(r.err, HasSubstr(settings.string() + ":2: ranging.profile: "));
    EXPECT_THAT(r.err, HasSubstr("gone.toml"));
    EXPECT_THAT(r.out, Not(HasSubstr("ok")));
}

// Issue 14, defects 2 and 6: a deep key crashed the CLI (139); a folder was empty settings.
TEST(ConfigCheck, RefusesADeepKeyAndAFolderWith78) {
    test::TempDir dir;
    std::string deep = "[a";
    for (int i = 0; i < 40000; ++i)
        deep += ".a";
    const auto dd = dir.write("dd.toml", deep + "]\n");
    const Outcome d = rangefinder({"config", "--check", dd});
    EXPECT_EQ(d.code, kBadConfig);
    EXPECT_THAT(d.err, HasSubstr(dd.string() + ":1: a key nested more than 64 parts deep"));
    const Outcome f = rangefinder({"config", "--check", dir.path().string()});
    EXPECT_EQ(f.code, kBadConfig);
    EXPECT_THAT(f.err, HasSubstr(": is a directory"));
}

// ---- help ------------------------------------------------------------------------------

// The subcommands the parser lists in the top-level help (its "Subcommands:" section).
std::vector<std::string> listedSubcommands(const std::string& help) {
    std::istringstream lines(help.substr(help.find("Subcommands:") + 1));
    std::vector<std::string> names;
    std::string line;
    std::getline(lines, line); // the heading
    while (std::getline(lines, line) && line.starts_with("  "))
        names.push_back(line.substr(2, line.find(' ', 2) - 2));
    return names;
}

TEST(EverySubcommand, HasHelp) {
    const Outcome top = rangefinder({"--help"});
    EXPECT_EQ(top.code, 0);
    const std::vector<std::string> names = listedSubcommands(top.out);
    // The contract's ten (CONTRIBUTING.md), as the parser lists them: none added unseen.
    EXPECT_THAT(names, ::testing::ElementsAre("solve", "measure", "config", "press", "list-cameras",
                                              "history", "report", "calibrate", "calibrate-stereo",
                                              "record"))
        << top.out;
    for (const std::string& cmd : names) {
        const Outcome r = rangefinder({cmd, "--help"});
        EXPECT_EQ(r.code, 0) << cmd;
        EXPECT_THAT(r.out, HasSubstr("Usage: rangefinder " + cmd + " ")) << cmd;
        EXPECT_THAT(r.out, HasSubstr("Exit codes")) << cmd;
    }
}

TEST(AnUnknownSubcommand, IsAUsageError) {
    const Outcome r = rangefinder({"teleport"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_EQ(r.out, "");
}

TEST(TheVersionFlag, PrintsTheVersionOnALine) {
    const Outcome r = rangefinder({"--version"});
    EXPECT_EQ(r.code, 0);
    EXPECT_EQ(r.out, "rangefinder " + std::string(version()) + "\n");
    // git describe's 0.1.0-3-gabc1234+dirty, or a package's 0.1.0+git3.gabc1234.dirty
    EXPECT_THAT(r.out,
                ::testing::MatchesRegex("rangefinder [0-9]+\\.[0-9]+\\.[0-9]+[-+.~0-9a-z]*\n"));
}

} // namespace
} // namespace rangefinder::cli
