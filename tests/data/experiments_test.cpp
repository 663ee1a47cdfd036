// SPDX-License-Identifier: Apache-2.0
// Accuracy gates of the thesis' five experiments on our recorded frames, with the thesis' cubic.
// The bounds are what the method achieves today plus a little room; later issues tighten them.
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

// The gate of the identical-camera experiments: every pair measured, every distance within
// 1.5 % (mean 0.7 %), and no single pair beyond 1.5 %. Today: 1.1-1.3 % and 0.4-0.5 %.
void expectIdenticalCameraAccuracy(const std::string& name, std::size_t pairs,
                                   std::size_t distances) {
    const Accuracy a = accuracyOf(name);
    EXPECT_EQ(a.pairs, pairs);
    EXPECT_EQ(a.measured, pairs);
    EXPECT_EQ(a.tableError.rows, distances);
    EXPECT_LE(a.tableError.maxPct, 1.5);
    EXPECT_LE(a.tableError.meanPct, 0.7);
    EXPECT_LE(a.pairMaxPct, 1.5);
}

TEST(TheExp1Frames, AreWithinOnePointFivePercentAtEveryDistance) {
    expectIdenticalCameraAccuracy("exp1", 22, 11);
}

TEST(TheExp2Frames, AreWithinOnePointFivePercentAtEveryDistance) {
    expectIdenticalCameraAccuracy("exp2", 66, 11);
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

TEST(TheExp3Frames, ReadTooNearByTwelveToNineteenPercentLikeTheThesis) {
    const Accuracy a = accuracyOf("exp3");
    EXPECT_EQ(a.measured, 66u);
    ASSERT_EQ(a.table.size(), 11u);
    for (const cli::TableRow& t : a.table) {
        SCOPED_TRACE(*t.actualCm);
        ASSERT_TRUE(t.errorPct);
        EXPECT_LE(*t.errorPct, -12.5);
        EXPECT_GE(*t.errorPct, -19.5);
        // Table 4.12 against 4.11: the left camera sees the disc 1.55-1.98 times larger.
        EXPECT_GE(t.leftArea / t.rightArea, 1.55);
        EXPECT_LE(t.leftArea / t.rightArea, 1.98);
    }
}

TEST(TheExp4Frames, AreWithinOnePointFivePercentDespiteTheKnockedCameras) {
    expectIdenticalCameraAccuracy("exp4", 24, 8);
}

TEST(TheExp5Frames, ReadTooNearByTwelveToSeventeenPercentLikeTheThesis) {
    const Accuracy a = accuracyOf("exp5");
    EXPECT_EQ(a.measured, a.pairs);
    ASSERT_EQ(a.table.size(), 8u);
    for (const cli::TableRow& t : a.table) {
        SCOPED_TRACE(*t.actualCm);
        ASSERT_TRUE(t.errorPct);
        EXPECT_LE(*t.errorPct, -12.5);
        EXPECT_GE(*t.errorPct, -17.0);
    }
}

// The consistency rule (docs/method.md 6a): two identical cameras always agree...
TEST(TheIdenticalCameraSets, NeverTripTheConsistencyRule) {
    for (const char* name : {"exp1", "exp2", "exp4", "sample", "negatives"}) {
        std::size_t measured = 0;
        for (const cli::Row& r : measure(name).rows) {
            SCOPED_TRACE(std::string(name) + " at " + std::to_string(r.actualCm.value_or(0)));
            EXPECT_NE(r.pair.status, ranging::Status::Inconsistent)
                << *r.pair.leftCm << " / " << *r.pair.rightCm << " cm";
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
