// SPDX-License-Identifier: Apache-2.0
// The bookkeeping of tests/data: manifests, READMEs with their commands, size, disjoint sets.
#include <fstream>
#include <iterator>
#include <set>

#include <gtest/gtest.h>

#include "drivers/camera/dataset.h"
#include "tests/data/data_support.h"

namespace rangefinder::datatest {
namespace {

const std::vector<std::string> kDatasets{"sample",       "exp1",       "exp2",        "exp3",
                                         "exp4",         "exp5",       "negatives",   "calib",
                                         "calib_mixed",  "chess_c270", "chess_mixed", "stereo_c270",
                                         "stereo_mixed", "board",      "tilt",        "exposure",
                                         "colour",       "red_things", "mixed"};

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::set<double> distancesOf(const std::string& name) {
    std::set<double> out;
    auto ds = drivers::readManifest(dataDir(name));
    EXPECT_TRUE(ds) << (ds ? "" : ds.error());
    if (ds)
        for (const auto& row : ds->rows)
            if (row.actualCm)
                out.insert(*row.actualCm);
    return out;
}

TEST(TheRecordedDatasets, EachHaveAManifestWhoseImagesExist) {
    for (const std::string& name : kDatasets) {
        SCOPED_TRACE(name);
        auto ds = drivers::readManifest(dataDir(name));
        ASSERT_TRUE(ds) << ds.error();
        EXPECT_FALSE(ds->rows.empty());
        EXPECT_TRUE(std::find(ds->columns.begin(), ds->columns.end(), "seed") != ds->columns.end());
        for (const auto& row : ds->rows) {
            EXPECT_TRUE(std::filesystem::is_regular_file(ds->leftPath(row))) << row.left;
            EXPECT_TRUE(std::filesystem::is_regular_file(ds->rightPath(row))) << row.right;
        }
    }
}

TEST(TheRecordedDatasets, EachHaveAReadmeWithTheCommandThatMadeThem) {
    for (const std::string& name : kDatasets) {
        SCOPED_TRACE(name);
        const std::string readme = slurp(dataDir(name) / "README.md");
        EXPECT_NE(readme.find("make_datasets.sh " + (name == "calib_mixed" ? "calib" : name)),
                  std::string::npos);
        EXPECT_NE(readme.find("render_stereo_scene --left"), std::string::npos);
    }
}

TEST(TheRecordedDatasets, FitInThirtyMegabytes) {
    std::uintmax_t bytes = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dataDir()))
        if (entry.is_regular_file())
            bytes += entry.file_size();
    EXPECT_LT(bytes, 30u * 1024 * 1024);
}

TEST(TheCalibrationSets, ShareNoDistanceWithTheScoredSets) {
    std::set<double> scored;
    for (const char* name :
         {"exp1", "exp2", "exp3", "exp4", "exp5", "tilt", "exposure", "colour", "mixed"})
        scored.merge(distancesOf(name));
    for (const char* name : {"calib", "calib_mixed"}) {
        const std::set<double> calib = distancesOf(name);
        EXPECT_EQ(calib.size(), 10u) << name;
        for (const double d : calib)
            EXPECT_FALSE(scored.contains(d)) << name << " has " << d << " cm";
    }
}

TEST(TheCalibrationSets, GiveADistanceForEveryPair) {
    for (const char* name : {"calib", "calib_mixed"}) {
        const cli::MeasuredDataset& m = measure(name);
        ASSERT_EQ(m.rows.size(), 30u) << name;
        for (const cli::Row& row : m.rows)
            EXPECT_TRUE(row.pair.distanceCm) << name << " at " << *row.actualCm;
    }
}

} // namespace
} // namespace rangefinder::datatest
