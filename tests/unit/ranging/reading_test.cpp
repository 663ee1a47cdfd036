// SPDX-License-Identifier: Apache-2.0
// Tests of pair readings and of combining repeated pairs into one reading.
#include <vector>

#include <gtest/gtest.h>

#include "app/ranging/area_cubic_model.h"
#include "app/ranging/reading.h"
#include "tests/unit/support/detections.h"

namespace rangefinder::ranging {
namespace {

using test::failed;
using test::seen;

TEST(APair, SeenByBothCamerasGivesTheModelsDistance) {
    const AreaCubicModel model;
    const PairReading r = measurePair(seen(13400), seen(13532.6), model);
    EXPECT_EQ(r.status, Status::Ok);
    EXPECT_DOUBLE_EQ(r.areaMean, 13466.3);
    ASSERT_TRUE(r.distanceCm);
    EXPECT_NEAR(*r.distanceCm, 32.58, 0.01);
}

TEST(APair, OutsideTheCalibratedSpanIsOutOfRangeButKeepsItsRoot) {
    const AreaCubicModel model;
    const PairReading r = measurePair(seen(29167.1), seen(29167.1), model);
    EXPECT_EQ(r.status, Status::OutOfRange);
    ASSERT_TRUE(r.distanceCm);
    EXPECT_NEAR(*r.distanceCm, 21.91, 0.01);
}

TEST(APair, WithOneSideCutOffIsCutOff) {
    const AreaCubicModel model;
    const PairReading r = measurePair(seen(13000), failed(vision::TargetStatus::CutOff), model);
    EXPECT_EQ(r.status, Status::TargetCutOff);
    EXPECT_FALSE(r.distanceCm);
    EXPECT_EQ(r.areaMean, 0);
}

TEST(APair, ReportsTheMoreInformativeOfTwoFailures) {
    const AreaCubicModel model;
    EXPECT_EQ(measurePair(failed(vision::TargetStatus::NoTarget),
                          failed(vision::TargetStatus::NotRound), model)
                  .status,
              Status::NotRound);
}

TEST(RepeatedPairs, CombineIntoAMeanWithItsSpread) {
    const AreaCubicModel model;
    std::vector<PairReading> pairs;
    for (const double a : {13300.0, 13466.3, 13632.6})
        pairs.push_back(measurePair(seen(a), seen(a), model));
    const Reading r = combine(pairs, model);
    EXPECT_EQ(r.status, Status::Ok);
    EXPECT_EQ(r.measured, 3u);
    EXPECT_NEAR(r.distance.mean,
                (*pairs[0].distanceCm + *pairs[1].distanceCm + *pairs[2].distanceCm) / 3, 1e-12);
    EXPECT_GT(r.distance.stddev, 0);
    EXPECT_NEAR(r.leftArea.mean, 13466.3, 1e-9);
}

TEST(RepeatedPairs, WithTooFewMeasuredReportTheCommonestFailure) {
    const AreaCubicModel model;
    std::vector<PairReading> pairs{
        measurePair(seen(13466), seen(13466), model),
        measurePair(failed(vision::TargetStatus::CutOff), seen(1), model),
        measurePair(failed(vision::TargetStatus::CutOff), seen(1), model),
        measurePair(failed(vision::TargetStatus::NoTarget), seen(1), model),
    };
    const Reading r = combine(pairs, model, 3);
    EXPECT_EQ(r.status, Status::TargetCutOff);
    EXPECT_FALSE(r.distanceCm);
}

TEST(RepeatedPairs, NeedHalfOfThemMeasuredByDefault) {
    const AreaCubicModel model;
    std::vector<PairReading> pairs{
        measurePair(seen(13466), seen(13466), model),
        measurePair(seen(13466), seen(13466), model),
        measurePair(failed(vision::TargetStatus::NoTarget), seen(1), model),
        measurePair(failed(vision::TargetStatus::NoTarget), seen(1), model),
    };
    EXPECT_EQ(combine(pairs, model).status, Status::Ok);
    pairs.push_back(measurePair(failed(vision::TargetStatus::NoTarget), seen(1), model));
    EXPECT_EQ(combine(pairs, model).status, Status::NoTarget);
}

TEST(NoPairs, AreNoTarget) {
    const AreaCubicModel model;
    EXPECT_EQ(combine({}, model).status, Status::NoTarget);
}

} // namespace
} // namespace rangefinder::ranging
