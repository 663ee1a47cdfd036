// SPDX-License-Identifier: Apache-2.0
// The negatives: frames the pipeline must refuse with the right status word, or measure anyway.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "drivers/camera/dataset.h"
#include "tests/data/data_support.h"

namespace rangefinder::datatest {
namespace {

struct Case {
    std::string name, expect;
    cli::Row row;
};

std::vector<Case> cases() {
    const cli::MeasuredDataset& m = measure("negatives");
    std::vector<Case> out;
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
        const auto& extra = m.dataset.rows[i].extra;
        out.push_back({extra.at("case"), extra.at("expect"), m.rows[i]});
    }
    return out;
}

TEST(TheNegativeFrames, EachAnswerTheStatusWordTheirManifestExpects) {
    const std::vector<Case> all = cases();
    ASSERT_EQ(all.size(), 12u);
    for (const Case& c : all)
        EXPECT_EQ(ranging::toString(c.row.pair.status), c.expect) << c.name;
}

TEST(TheNegativeFrames, CoverEveryRefusalTheIssueNames) {
    std::set<std::string> names, words;
    for (const Case& c : cases()) {
        names.insert(c.name);
        words.insert(c.expect);
    }
    for (const char* name : {"empty", "cut_off_bottom", "red_square", "orange_only", "too_near",
                             "too_far", "dim_light"})
        EXPECT_TRUE(names.contains(name)) << name;
    EXPECT_EQ(words, (std::set<std::string>{"no_target", "target_cut_off", "not_round",
                                            "out_of_range", "ok"}));
}

TEST(TheNegativeFrames, StillMeasureTheTargetBesideDistractorsAndInDimLight) {
    for (const Case& c : cases()) {
        if (c.expect != "ok")
            continue;
        SCOPED_TRACE(c.name);
        ASSERT_TRUE(c.row.pair.distanceCm && c.row.actualCm);
        EXPECT_LT(std::abs(ranging::errorPercent(*c.row.pair.distanceCm, *c.row.actualCm)), 2.0);
    }
}

TEST(TheNegativeFrames, ReportTheRootOutOfRangeForTooNearAndTooFar) {
    for (const Case& c : cases()) {
        if (c.name == "too_near") {
            ASSERT_TRUE(c.row.pair.distanceCm);
            EXPECT_LT(*c.row.pair.distanceCm, 25.0);
        }
        if (c.name == "too_far") {
            ASSERT_TRUE(c.row.pair.distanceCm);
            EXPECT_GT(*c.row.pair.distanceCm, 50.0);
        }
    }
}

TEST(TheNegativeFrames, ExitWithOneOnTheCommandLine) {
    const cli::Outcome r = runCli({"measure", "--dataset", dataDir("negatives").string()});
    EXPECT_EQ(r.code, 1) << r.err;
    for (const char* word : {"no_target", "target_cut_off", "not_round", "out_of_range"})
        EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

} // namespace
} // namespace rangefinder::datatest
