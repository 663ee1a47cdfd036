// SPDX-License-Identifier: Apache-2.0
// Tests of `rangefinder record`: pairs from the configured cameras (here a replayed dataset)
// become a dataset the pipeline measures again; refusals are named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/unit/cli/run_cli.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::cli {
namespace {

using ::testing::HasSubstr;

std::string replayConfig(const test::TempDir& dir) {
    return dir
        .write("rf.toml", "[cameras]\nsource = \"replay\"\n"
                          "dataset = \"" RANGEFINDER_TEST_DATA_DIR "/demo\"\n")
        .string();
}

TEST(Record, WritesADatasetThatMeasuresAsTheSceneDid) {
    test::TempDir dir;
    const std::string out = (dir / "calib30").string();
    const Outcome r = rangefinder({"record", "--config", replayConfig(dir), "--out", out, "--pairs",
                                   "4", "--actual-cm", "35"});
    ASSERT_EQ(r.code, kMeasured) << r.err;
    EXPECT_THAT(r.out, HasSubstr("recorded 4 pair(s)"));

    // A second session adds to the same dataset.
    ASSERT_EQ(rangefinder({"record", "--config", replayConfig(dir), "--out", out, "--pairs", "2",
                           "--actual-cm", "35"})
                  .code,
              kMeasured);
    const Outcome m = rangefinder({"measure", "--dataset", out, "--json"});
    EXPECT_EQ(m.code, kMeasured) << m.err;
    const auto lines = jsonLines(m.out);
    ASSERT_EQ(lines.size(), 7u);
    EXPECT_EQ(lines[0]["actual_cm"], 35.0);
    EXPECT_NEAR(lines[0]["distance_cm"].get<double>(), 35, 0.5);
    EXPECT_EQ(lines.back()["summary"]["count"], 6);
}

TEST(Record, IntoAFolderWithAnotherManifestIsRefused) {
    test::TempDir dir;
    dir.write("manifest.csv", "left,right,actual_cm,seed\n");
    const Outcome r = rangefinder(
        {"record", "--config", replayConfig(dir), "--out", dir.path().string(), "--pairs", "1"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("header is not"));
}

TEST(Record, FromCamerasThatDoNotOpenSaysSo) {
    test::TempDir dir;
    const auto cfg = dir.write("rf.toml", "[cameras]\nleft = \"/dev/nonexistent-video\"\n"
                                          "right = \"/dev/nonexistent-video\"\n");
    const Outcome r = rangefinder({"record", "--config", cfg.string(), "--out",
                                   (dir / "x").string(), "--pairs", "1", "--timeout-s", "2"});
    EXPECT_EQ(r.code, kNotOk);
    EXPECT_THAT(r.err, HasSubstr("nonexistent-video"));
}

} // namespace
} // namespace rangefinder::cli
