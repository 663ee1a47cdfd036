// SPDX-License-Identifier: Apache-2.0
// Accuracy gates of the thesis' five experiments on our recorded frames, with the thesis' cubic.
// Each gate sits near the README's figure: that figure plus the margin tests/data/README.md gives.
#include <algorithm>
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/data/data_support.h"

namespace rangefinder::datatest {
namespace {

struct Accuracy {
    std::vector<cli::TableRow> table; // the thesis' per-distance rows
    cli::TableError tableError;       // over the distances (mean pair of the repeats)
    double pairMaxPct = 0;            // over every single pair
    std::size_t pairs = 0, measured = 0;
};

Accuracy accuracyOf(const std::string& name) {
    const ranging::AreaCubicModel model;
    const cli::MeasuredDataset& m = measure(name);
    Accuracy a;
    a.table = cli::tableRows(m.rows, model);
    a.tableError = cli::tableError(a.table);
    a.pairs = m.rows.size();
    for (const cli::Row& r : m.rows)
        if (r.pair.distanceCm && r.actualCm) {
            ++a.measured;
            a.pairMaxPct = std::max(
                a.pairMaxPct, std::abs(ranging::errorPercent(*r.pair.distanceCm, *r.actualCm)));
        }
    // The numbers the README's table quotes, so a change shows up in the test log.
    std::cout << name << ": max |error| " << a.tableError.maxPct << " % at "
              << a.tableError.worstActualCm.value_or(0) << " cm, mean |error| "
              << a.tableError.meanPct << " % over " << a.tableError.rows
              << " distances; worst single pair " << a.pairMaxPct << " %\n";
    return a;
}

// The README's figures of one identical-camera experiment and their gates: |error| of each
// distance's mean pair (max, mean) and of the worst single pair, in %.
struct Gate {
    double maxPct, meanPct, pairMaxPct;
};

// The gate of the identical-camera experiments: every pair measured, every distance and pair
// within its gate.
void expectIdenticalCameraAccuracy(const std::string& name, std::size_t pairs,
                                   std::size_t distances, Gate gate) {
    const Accuracy a = accuracyOf(name);
    EXPECT_EQ(a.pairs, pairs);
    EXPECT_EQ(a.measured, pairs);
    EXPECT_EQ(a.tableError.rows, distances);
    EXPECT_LE(a.tableError.maxPct, gate.maxPct);
    EXPECT_LE(a.tableError.meanPct, gate.meanPct);
    EXPECT_LE(a.pairMaxPct, gate.pairMaxPct);
}

// The README's figures (max, mean, worst pair) and their gates: 10 % over the worst of the
// renderings, rounded up to the next 0.01, never looser than the old 1.5 %, so a regression of
// 1.5x the figure fails where the renderer's noise allows (tests/data/README.md, "The gates'
// margins"). Re-rendered with SEED_OFFSET=100000 (tests/tools/make_datasets.sh): exp2 1.15 %,
// 0.48 %, pair 1.44 %; exp1, two repeats a distance and each frame a render of its own, 1.53 %,
// 0.56 %, pair 1.58 %, so its max and pair keep the old 1.5 % (1.25x and 1.21x the README's)
// and a re-rendered exp1 can fail them; exp4 1.07 %, 0.43 %, pair 1.20 %.
constexpr Gate kExp1{1.5, 0.62, 1.5};   // README 1.20 %, 0.47 %, worst pair 1.24 %
constexpr Gate kExp2{1.27, 0.53, 1.5};  // README 1.11 %, 0.48 %, 1.17 %
constexpr Gate kExp4{1.22, 0.48, 1.39}; // README 1.11 %, 0.41 %, 1.26 %

TEST(TheExp1Frames, AreWithinTheirPublishedAccuracyAtEveryDistance) {
    expectIdenticalCameraAccuracy("exp1", 22, 11, kExp1);
}

TEST(TheExp2Frames, AreWithinTheirPublishedAccuracyAtEveryDistance) {
    expectIdenticalCameraAccuracy("exp2", 66, 11, kExp2);
}

TEST(TheExp2Frames, ScatterLessThanAMillimetreBetweenRepeats) {
    for (const cli::TableRow& t : accuracyOf("exp2").table) {
        ASSERT_TRUE(t.standardErrorCm);
        EXPECT_LT(*t.standardErrorCm, 0.1) << "at " << *t.actualCm << " cm";
        EXPECT_GT(*t.standardErrorCm, 0.0) << "repeats must differ (jitter, noise)";
    }
}

// Table 4.8: the thesis' mean areas of its Exp. 2, 25-50 cm.
constexpr double kThesisTable48[] = {23177.3, 19541.4, 15935.5, 13466.3, 11477.5, 10016.9,
                                     8661.9,  7579.1,  6776.5,  6028.3,  5393.0};

TEST(TheExp2Frames, HaveTheThesisAreasWithinThreePercent) {
    const Accuracy a = accuracyOf("exp2");
    ASSERT_EQ(a.table.size(), std::size(kThesisTable48));
    double logSum = 0;
    for (std::size_t i = 0; i < a.table.size(); ++i) {
        const double ratio = a.table[i].meanArea / kThesisTable48[i];
        EXPECT_NEAR(ratio, 1.0, 0.03) << "at " << *a.table[i].actualCm << " cm";
        logSum += std::log(ratio);
    }
    // On average the renderer's c270 is fitted to the thesis' areas.
    EXPECT_NEAR(logSum / double(a.table.size()), 0.0, 0.01);
}

// Two different cameras under the one cubic read 13.6-18.0 % (exp3) and 13.6-15.9 % (exp5) too
// near (the README); each distance is held within half a point of that range. Re-rendered
// (SEED_OFFSET=100000, 200000) the worst distance moved 0.1 points at most.
TEST(TheExp3Frames, ReadTooNearByThirteenToEighteenPercentLikeTheThesis) {
    const Accuracy a = accuracyOf("exp3");
    EXPECT_EQ(a.measured, 66u);
    ASSERT_EQ(a.table.size(), 11u);
    for (const cli::TableRow& t : a.table) {
        SCOPED_TRACE(*t.actualCm);
        ASSERT_TRUE(t.errorPct);
        EXPECT_LE(*t.errorPct, -13.1);
        EXPECT_GE(*t.errorPct, -18.5);
        // Table 4.12 against 4.11: the left camera sees the disc 1.55-1.98 times larger.
        EXPECT_GE(t.leftArea / t.rightArea, 1.55);
        EXPECT_LE(t.leftArea / t.rightArea, 1.98);
    }
}

TEST(TheExp4Frames, AreWithinTheirPublishedAccuracyDespiteTheKnockedCameras) {
    expectIdenticalCameraAccuracy("exp4", 24, 8, kExp4);
}

TEST(TheExp5Frames, ReadTooNearByThirteenToSixteenPercentLikeTheThesis) {
    const Accuracy a = accuracyOf("exp5");
    EXPECT_EQ(a.measured, a.pairs);
    ASSERT_EQ(a.table.size(), 8u);
    for (const cli::TableRow& t : a.table) {
        SCOPED_TRACE(*t.actualCm);
        ASSERT_TRUE(t.errorPct);
        EXPECT_LE(*t.errorPct, -13.1);
        EXPECT_GE(*t.errorPct, -16.4);
    }
}

// The consistency rule (docs/method.md 6a): two identical cameras always agree...
TEST(TheIdenticalCameraSets, NeverTripTheConsistencyRule) {
    for (const char* name : {"exp1", "exp2", "exp4", "sample", "negatives"}) {
        std::size_t measured = 0;
        for (const cli::Row& r : measure(name).rows) {
            SCOPED_TRACE(std::string(name) + " at " + std::to_string(r.actualCm.value_or(0)));
            EXPECT_NE(r.pair.status, ranging::Status::Inconsistent)
                << r.pair.leftCm.value_or(-1) << " / " << r.pair.rightCm.value_or(-1)
                << " cm (-1: no reading)";
            measured += r.pair.leftCm && r.pair.rightCm ? 1 : 0;
        }
        EXPECT_GT(measured, 0u) << name;
    }
}

// ... and two different ones never do under the thesis' one cubic: the usb5mp's own area
// says 23-31 % nearer than the c270's, so every pair, and every distance of the tables, is
// honestly inconsistent (the README's accuracy table says so).
TEST(TheExp3AndExp5Frames, AreInconsistentUnderTheThesisCubic) {
    const ranging::AreaCubicModel model;
    for (const char* name : {"exp3", "exp5"}) {
        const cli::MeasuredDataset& m = measure(name);
        for (const cli::Row& r : m.rows) {
            SCOPED_TRACE(std::string(name) + " at " + std::to_string(r.actualCm.value_or(0)));
            EXPECT_EQ(r.pair.status, ranging::Status::Inconsistent);
            ASSERT_TRUE(r.pair.leftCm && r.pair.rightCm);
            EXPECT_LT(*r.pair.leftCm, 0.85 * *r.pair.rightCm);
        }
        for (const cli::TableRow& t : cli::tableRows(m.rows, model))
            EXPECT_EQ(t.status, ranging::Status::Inconsistent) << name << " " << *t.actualCm;
    }
}

TEST(TheSamplePair, MeasuresItsThirtyFiveCentimetres) {
    const cli::Outcome r =
        runCli({"measure", "--left", (dataDir("sample") / "left.png").string(), "--right",
                (dataDir("sample") / "right.png").string(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_NEAR(j["distance_cm"].get<double>(), 35.0, 0.5);
}

} // namespace
} // namespace rangefinder::datatest
