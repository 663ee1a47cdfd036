// SPDX-License-Identifier: Apache-2.0
// Unit tests of the area fits: the pinhole model and the cubic by least squares, and their checks.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "app/ranging/area_fit.h"

namespace rangefinder::ranging {
namespace {

// The thesis' Exp 2 areas fit F = 2222 px*cm, e = 3 px (issue 7).
const PinholeFit kExp2{2222, 3};

std::vector<AreaSample> samplesOf(const PinholeFit& left, const PinholeFit& right) {
    std::vector<AreaSample> s;
    for (double d = 25; d <= 50; d += 2.5)
        s.push_back({d, left.areaAt(d), right.areaAt(d)});
    return s;
}

TEST(APinholeFit, InvertsItsOwnArea) {
    for (double d : {10.0, 25.0, 37.5, 200.0})
        EXPECT_NEAR(*kExp2.distanceFor(kExp2.areaAt(d)), d, 1e-9 * d);
}

TEST(APinholeFit, HasNoDistanceForAnAreaThatIsNotPositive) {
    EXPECT_FALSE(kExp2.distanceFor(0));
    EXPECT_FALSE(kExp2.distanceFor(-5));
    EXPECT_FALSE(kExp2.distanceFor(std::nan("")));
}

TEST(FittingThePinholeModel, RecoversTheFocalLengthAndEdgeLossOfExactAreas) {
    std::vector<double> d, a;
    for (double x = 25; x <= 50; x += 2.5) {
        d.push_back(x);
        a.push_back(kExp2.areaAt(x));
    }
    const auto fit = fitPinhole(d, a);
    ASSERT_TRUE(fit) << fit.error();
    EXPECT_NEAR(fit->focalPxCm, 2222, 1e-6);
    EXPECT_NEAR(fit->edgeLossPx, 3, 1e-8);
}

TEST(FittingThePinholeModel, RefusesAreasThatGrowWithDistance) {
    const std::vector<double> d{25, 30, 35}, a{5000, 8000, 12000};
    const auto fit = fitPinhole(d, a);
    ASSERT_FALSE(fit);
    EXPECT_NE(fit.error().find("do not shrink"), std::string::npos);
}

TEST(FittingThePinholeModel, NeedsTwoDistances) {
    const std::vector<double> d{30, 30}, a{16000, 16100};
    EXPECT_FALSE(fitPinhole(d, a));
}

TEST(FittingACubic, RecoversTheThesisCubicFromItsOwnPoints) {
    const Cubic thesis{{120700, -6670.88, 134.5, -0.94447}};
    std::vector<double> x, y;
    for (double d = 25; d <= 50; d += 2.5) {
        x.push_back(d);
        y.push_back(thesis(d));
    }
    const auto fit = fitCubic(x, y);
    ASSERT_TRUE(fit) << fit.error();
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(fit->c[k], thesis.c[k], 1e-6 * std::abs(thesis.c[k]));
}

TEST(FittingACubic, NeedsFourDistances) {
    const std::vector<double> x{25, 30, 35, 35}, y{1, 2, 3, 4};
    EXPECT_FALSE(fitCubic(x, y));
}

TEST(CalibratingTheAreas, FitsEachCameraOnItsOwn) {
    const PinholeFit wide{2971, 4.5};
    const auto cal = calibrateAreas(samplesOf(wide, kExp2), {640, 480});
    ASSERT_TRUE(cal) << cal.error();
    EXPECT_NEAR(cal->pinholeLeft.fit.focalPxCm, 2971, 1e-6);
    EXPECT_NEAR(cal->pinholeRight.fit.focalPxCm, 2222, 1e-6);
    EXPECT_NEAR(cal->pinholeLeft.residuals.maxPct, 0, 1e-9);
    EXPECT_EQ(cal->span.minCm, 25);
    EXPECT_EQ(cal->span.maxCm, 50);
    EXPECT_EQ(cal->distances, 11u);
    // A cubic cannot follow 1 / d^2 exactly: its residuals are small but not zero.
    EXPECT_GT(cal->cubicCentre.residuals.rmsPct, 0);
    EXPECT_LT(cal->cubicCentre.residuals.maxPct, 1);
}

TEST(CalibratingTheAreas, RefusesFewerThanFourDistances) {
    std::vector<AreaSample> s = samplesOf(kExp2, kExp2);
    s.resize(3);
    const auto cal = calibrateAreas(s, {640, 480});
    ASSERT_FALSE(cal);
    EXPECT_NE(cal.error().find("four or more distances"), std::string::npos);
}

TEST(FitResidualsOf, ArePercentOfTheActualDistance) {
    const std::vector<double> actual{20, 40};
    const std::vector<std::optional<double>> predicted{20.2, 39.6};
    const auto r = residualsOf(actual, predicted);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->maxPct, 1.0, 1e-9);
    EXPECT_NEAR(r->rmsPct, 1.0, 1e-9);
    EXPECT_NEAR(r->rmsCm, std::sqrt((0.04 + 0.16) / 2), 1e-9);
}

TEST(FitResidualsOf, AreMissingWhenAPredictionIs) {
    const std::vector<double> actual{20, 40};
    const std::vector<std::optional<double>> predicted{20.2, std::nullopt};
    EXPECT_FALSE(residualsOf(actual, predicted));
}

} // namespace
} // namespace rangefinder::ranging
