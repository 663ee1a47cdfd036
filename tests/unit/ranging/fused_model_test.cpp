// SPDX-License-Identifier: Apache-2.0
// Unit tests of the fusion of distance methods by their variances, and of span flags.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>

#include <gtest/gtest.h>

#include "app/ranging/area_pinhole_model.h"
#include "app/ranging/fused_model.h"
#include "app/ranging/stereo_model.h"
#include "tests/unit/support/tilted_disc.h"

namespace rangefinder::ranging {
namespace {

// A method that answers a fixed distance with a fixed sigma.
class Fixed final : public DistanceModel {
public:
    Fixed(std::string name, double cm, double sigmaCm, DistanceRange span)
        : name_(std::move(name)), cm_(cm), sigma_(sigmaCm), span_(span) {}
    std::string_view name() const override { return name_; }
    DistanceRange span() const override { return span_; }
    Estimate estimate(const vision::Blob&, const vision::Blob&) const override {
        return Estimate::single(name_, cm_, sigma_ / cm_, span_);
    }

private:
    std::string name_;
    double cm_, sigma_;
    DistanceRange span_;
};

FusedModel fuse(Fixed a, Fixed b) {
    std::vector<FusionPart> parts;
    parts.push_back({std::make_unique<Fixed>(std::move(a)), false});
    parts.push_back({std::make_unique<Fixed>(std::move(b)), false});
    return FusedModel(std::move(parts));
}

vision::Blob disc() {
    vision::Blob b;
    b.area = 1000;
    b.round = true;
    return b;
}

TEST(AFusedModel, WeighsAgreeingMethodsByTheInverseOfTheirVariances) {
    const FusedModel m = fuse(Fixed("a", 100, 1, {10, 200}), Fixed("b", 101, 2, {10, 200}));
    const Estimate e = m.estimate(disc(), disc());
    ASSERT_TRUE(e.distanceCm);
    // weights 1 and 1/4: (100 + 101 / 4) / 1.25
    EXPECT_NEAR(*e.distanceCm, 100.2, 1e-9);
    EXPECT_NEAR(e.uncertaintyCm, 1 / std::sqrt(1.25), 1e-9);
    EXPECT_EQ(e.method, "a+b");
    EXPECT_TRUE(e.inSpan);
    EXPECT_EQ(e.methods.size(), 2u);
}

TEST(AFusedModel, WidensTheUncertaintyWhenTheMethodsDisagree) {
    const FusedModel m = fuse(Fixed("a", 100, 1, {10, 200}), Fixed("b", 110, 1, {10, 200}));
    const Estimate e = m.estimate(disc(), disc());
    ASSERT_TRUE(e.distanceCm);
    EXPECT_NEAR(*e.distanceCm, 105, 1e-9);
    // chi2 = 50 over one degree of freedom: sigma 1/sqrt(2) times sqrt(50) = 5.
    EXPECT_NEAR(e.uncertaintyCm, 5, 1e-9);
}

TEST(AFusedModel, UsesOnlyTheMethodsInsideTheirSpansWhenAnyIs) {
    const FusedModel m = fuse(Fixed("area", 100, 0.1, {25, 50}), Fixed("stereo", 99, 1, {10, 900}));
    const Estimate e = m.estimate(disc(), disc());
    ASSERT_TRUE(e.distanceCm);
    EXPECT_NEAR(*e.distanceCm, 99, 1e-9);
    EXPECT_EQ(e.method, "stereo");
    EXPECT_TRUE(e.inSpan);
    ASSERT_EQ(e.methods.size(), 2u);
    EXPECT_FALSE(e.methods[0].inSpan);
}

TEST(AFusedModel, FlagsAnAnswerNoMethodWasCalibratedFor) {
    const FusedModel m = fuse(Fixed("a", 300, 1, {25, 50}), Fixed("b", 302, 1, {25, 60}));
    const Estimate e = m.estimate(disc(), disc());
    ASSERT_TRUE(e.distanceCm);
    EXPECT_NEAR(*e.distanceCm, 301, 1e-9);
    EXPECT_FALSE(e.inSpan);
    EXPECT_EQ(m.span().minCm, 25);
    EXPECT_EQ(m.span().maxCm, 60);
}

TEST(AFusedModel, AsksAnAreaModelOnlyAboutADisc) {
    std::vector<FusionPart> parts;
    parts.push_back({std::make_unique<Fixed>("area", 100, 1, DistanceRange{10, 200}), true});
    const FusedModel m(std::move(parts));
    vision::Blob square = disc();
    square.round = false;
    EXPECT_FALSE(m.estimate(square, square).distanceCm);
    EXPECT_TRUE(m.estimate(disc(), disc()).distanceCm);
}

TEST(TheCalibratedModel, TurnsEachCameraIntoADistanceBeforeAveraging) {
    AreaCalibration cal;
    cal.imageSize = {640, 480};
    cal.span = {25, 50};
    cal.pinholeLeft.fit = {2971, 4.5};
    cal.pinholeRight.fit = {2222, 3};
    cal.pinholeLeft.residuals.rmsPct = cal.pinholeRight.residuals.rmsPct = 0.1;
    auto model = makeCalibratedModel(cal, std::nullopt);
    ASSERT_TRUE(model) << model.error();
    vision::Blob l = disc(), r = disc();
    l.area = cal.pinholeLeft.fit.areaAt(30);
    r.area = cal.pinholeRight.fit.areaAt(30);
    const Estimate e = (*model)->estimate(l, r);
    ASSERT_TRUE(e.distanceCm);
    EXPECT_NEAR(*e.distanceCm, 30, 1e-6);
    EXPECT_EQ(e.method, "pinhole_left+pinhole_right");
    EXPECT_TRUE((*model)->frameSizeError({1280, 720}));
    EXPECT_FALSE((*model)->frameSizeError({640, 480}));
}

TEST(TheCalibratedModel, SaysWhatTheProfileLacks) {
    const auto model =
        makeCalibratedModel(std::nullopt, std::nullopt, AreaFit::Pinhole, Methods::Stereo);
    ASSERT_FALSE(model);
    EXPECT_NE(model.error().find("no stereo calibration"), std::string::npos);
}

// The area is ranged from the edge ellipse, which a warm lamp does not move, but not where the
// sensor clipped the surroundings and so pulled the edge in: then from the blob, facing the rig.
TEST(APinholeModelWithItsEdgeFit, RangesFromTheEdgeUnlessTheSensorClippedTheSurroundings) {
    const AreaCalibration areas = test::idealAreas();
    const AreaPinholeModel model(areas.pinholeLeft.fit, areas.span, "pinhole_left",
                                 AreaSource::Left, 1e-3,
                                 TiltCorrection{test::idealRig(), areas.edgeLeft->fit, 1e-3});
    const cv::Vec3d centre(0, 0, 300), facing(0, 0, 1);
    vision::Blob left = test::blobOf(centre, facing, 0, 720);
    const vision::Blob right = test::blobOf(centre, facing, 80, 720);
    left.area *= 1.1; // a warm lamp: the rim's half-covered pixels pass the red rule
    const auto fromEdge = model.estimate(left, right).distanceCm;
    ASSERT_TRUE(fromEdge);
    EXPECT_NEAR(*fromEdge, 30, 0.01);
    left.edgeClippedShare = 0.5;
    const auto fromBlob = model.estimate(left, right).distanceCm;
    ASSERT_TRUE(fromBlob);
    EXPECT_NEAR(*fromBlob, 30 / std::sqrt(1.1), 0.01);
}

// The calibrated model works the pair's tilt out once and hands it to its parts: each method
// must answer as it does asked on its own, which works the tilt out for itself.
TEST(TheCalibratedModel, HandsItsPartsThePairsTiltAsTheyWouldWorkItOut) {
    const StereoCalibration rig = test::idealRig();
    const AreaCalibration areas = test::idealAreas();
    const auto model = makeCalibratedModel(areas, rig);
    ASSERT_TRUE(model);
    const cv::Vec3d centre(40, 10, 300), normal = test::normalOf(30, -20);
    const vision::Blob left = test::blobOf(centre, normal, 0),
                       right = test::blobOf(centre, normal, 80);
    const Estimate fused = (*model)->estimate(left, right);
    ASSERT_EQ(fused.methods.size(), 3u);
    const TiltCorrection tilt{rig, areas.edgeLeft->fit, 1e-3};
    const AreaPinholeModel pinholeLeft(areas.pinholeLeft.fit, areas.span, "pinhole_left",
                                       AreaSource::Left, 1e-3, tilt);
    const AreaPinholeModel pinholeRight(areas.pinholeRight.fit, areas.span, "pinhole_right",
                                        AreaSource::Right, 1e-3, tilt);
    const StereoModel stereo(rig);
    for (const DistanceModel* alone :
         std::initializer_list<const DistanceModel*>{&pinholeLeft, &pinholeRight, &stereo}) {
        const Estimate own = alone->estimate(left, right);
        ASSERT_TRUE(own.distanceCm) << alone->name();
        const auto m =
            std::find_if(fused.methods.begin(), fused.methods.end(),
                         [&](const MethodEstimate& e) { return e.method == alone->name(); });
        ASSERT_NE(m, fused.methods.end()) << alone->name();
        EXPECT_DOUBLE_EQ(m->distanceCm, *own.distanceCm) << alone->name();
    }
    ASSERT_TRUE(fused.tiltDeg);
    EXPECT_NEAR(*fused.tiltDeg, std::acos(normal[2]) * 180 / std::numbers::pi, 0.1);
    EXPECT_NEAR(*fused.distanceCm, cv::norm(centre) / 10, 0.3); // the centre's depth, about
}

} // namespace
} // namespace rangefinder::ranging
