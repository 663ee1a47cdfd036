// SPDX-License-Identifier: Apache-2.0
// Tests of the consistency rule, and of the two places that use it: two cameras, fused methods.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "app/ranging/area_cubic_model.h"
#include "app/ranging/consistency.h"
#include "app/ranging/fused_model.h"
#include "app/ranging/reading.h"
#include "tests/unit/support/detections.h"

namespace rangefinder::ranging {
namespace {

using test::seen;

MethodEstimate at(const char* name, double cm, double sigmaCm, double modelTermCm = 0) {
    return {name, cm, sigmaCm, true, modelTermCm};
}

TEST(TheConsistencyRule, KeepsEstimatesWithinThresholdCombinedSigmas) {
    const ConsistencyRule rule{3};
    // 1 and 1: combined sigma sqrt(2), so 4.2 cm apart agree and 4.3 cm do not.
    EXPECT_TRUE(rule.check(std::vector{at("a", 40, 1), at("b", 44.2, 1)}).consistent);
    EXPECT_FALSE(rule.check(std::vector{at("a", 40, 1), at("b", 44.3, 1)}).consistent);
}

TEST(TheConsistencyRule, CountsEachMethodsModelTerm) {
    const ConsistencyRule rule{3};
    const std::vector apart{at("area", 40, 0.1, 0), at("stereo", 42, 0.1, 0)};
    EXPECT_FALSE(rule.check(apart).consistent);
    const std::vector tilted{at("area", 40, 0.1, 1), at("stereo", 42, 0.1, 0)};
    EXPECT_TRUE(rule.check(tilted).consistent);
}

TEST(TheConsistencyRule, DropsTheOneMethodTheMajorityDisagreesWith) {
    const ConsistencyVerdict v = ConsistencyRule{}.check(
        std::vector{at("a", 40, 0.1), at("b", 47, 0.1), at("c", 40.1, 0.1)});
    EXPECT_TRUE(v.consistent);
    EXPECT_EQ(v.kept, (std::vector<std::size_t>{0, 2}));
    EXPECT_EQ(v.dropped, (std::vector<std::size_t>{1}));
}

TEST(TheConsistencyRule, FindsNoMajorityAmongThreeThatAllDisagree) {
    const ConsistencyVerdict v =
        ConsistencyRule{}.check(std::vector{at("a", 40, 0.1), at("b", 45, 0.1), at("c", 50, 0.1)});
    EXPECT_FALSE(v.consistent);
    EXPECT_TRUE(v.kept.empty());
    EXPECT_TRUE(v.dropped.empty());
}

TEST(TheConsistencyRule, FindsNoMajorityInAChainOfAgreements) {
    // a agrees with b, b with c, but a not with c: which one to drop is not known.
    EXPECT_FALSE(ConsistencyRule{}
                     .check(std::vector{at("a", 40, 1), at("b", 43, 1), at("c", 46, 1)})
                     .consistent);
}

TEST(TheConsistencyRule, TakesOneEstimateOrNoneAsConsistent) {
    EXPECT_TRUE(ConsistencyRule{}.check(std::vector{at("a", 40, 1)}).consistent);
    EXPECT_TRUE(ConsistencyRule{}.check(std::vector<MethodEstimate>{}).consistent);
}

TEST(TheConsistencyRule, FollowsItsThreshold) {
    const std::vector pair{at("a", 40, 1), at("b", 46, 1)}; // 4.2 sigmas apart
    EXPECT_FALSE(ConsistencyRule{3}.check(pair).consistent);
    EXPECT_TRUE(ConsistencyRule{5}.check(pair).consistent);
}

// Issue 14's damaged JPEG: one camera's area 21 % off the other's.
TEST(APairWhoseCamerasDisagree, IsInconsistentWithBothCamerasDistances) {
    const AreaCubicModel model;
    const PairReading r = measurePair(seen(11600), seen(11600 * 1.21), model);
    EXPECT_EQ(r.status, Status::Inconsistent);
    ASSERT_TRUE(r.leftCm && r.rightCm);
    EXPECT_NEAR(*r.leftCm, 34.85, 0.05); // the thesis cubic at 11600 px
    EXPECT_LT(*r.rightCm, 33.0);
    EXPECT_TRUE(r.distanceCm); // the mean area's answer is still reported
}

TEST(APairWhoseCamerasDisagree, IsOkWhenTheThresholdAllowsIt) {
    const AreaCubicModel model(kThesisCubic, {}, "thesis_cubic", AreaSource::Centre,
                               kThesisRelativeUncertainty, ConsistencyRule{100});
    EXPECT_EQ(measurePair(seen(11600), seen(11600 * 1.21), model).status, Status::Ok);
}

TEST(APairWhoseCamerasAgree, IsOkWithBothCamerasDistances) {
    const AreaCubicModel model;
    const PairReading r = measurePair(seen(11600), seen(11650), model);
    EXPECT_EQ(r.status, Status::Ok);
    ASSERT_TRUE(r.leftCm && r.rightCm);
    EXPECT_NEAR(*r.leftCm, *r.rightCm, 0.2);
}

// A method that answers a fixed distance with a fixed sigma.
class Fixed final : public DistanceModel {
public:
    Fixed(std::string name, double cm, double sigmaCm)
        : name_(std::move(name)), cm_(cm), sigma_(sigmaCm) {}
    std::string_view name() const override { return name_; }
    DistanceRange span() const override { return {10, 200}; }
    Estimate estimate(const vision::Blob&, const vision::Blob&) const override {
        return Estimate::single(name_, cm_, sigma_ / cm_, span());
    }

private:
    std::string name_;
    double cm_, sigma_;
};

FusedModel fuse(std::vector<Fixed> methods, ConsistencyRule rule = {}) {
    std::vector<FusionPart> parts;
    for (Fixed& m : methods)
        parts.push_back({std::make_unique<Fixed>(std::move(m)), false});
    return FusedModel(std::move(parts), "fused", std::nullopt, rule);
}

TEST(AFusedReading, LeavesOutAndNamesTheMethodTheOthersDisagreeWith) {
    const FusedModel all = fuse({Fixed("pinhole_left", 40.0, 0.05),
                                 Fixed("pinhole_right", 47, 0.05), Fixed("stereo", 40.04, 0.04)});
    const FusedModel others =
        fuse({Fixed("pinhole_left", 40.0, 0.05), Fixed("stereo", 40.04, 0.04)});
    const Estimate e = all.estimate(*seen(1).blob, *seen(1).blob);
    const Estimate expected = others.estimate(*seen(1).blob, *seen(1).blob);
    EXPECT_TRUE(e.consistent);
    EXPECT_EQ(e.dropped, std::vector<std::string>{"pinhole_right"});
    EXPECT_EQ(e.method, "pinhole_left+stereo");
    ASSERT_TRUE(e.distanceCm && expected.distanceCm);
    EXPECT_DOUBLE_EQ(*e.distanceCm, *expected.distanceCm);
    EXPECT_DOUBLE_EQ(e.uncertaintyCm, expected.uncertaintyCm);
    EXPECT_EQ(e.methods.size(), 3u); // the dropped one is still listed
}

TEST(AFusedReading, DoesNotLetTheTwoAreaMethodsOutvoteStereo) {
    std::vector<FusionPart> parts;
    parts.push_back({std::make_unique<Fixed>("pinhole_left", 30.9, 0.04), true});
    parts.push_back({std::make_unique<Fixed>("pinhole_right", 30.87, 0.04), true});
    parts.push_back({std::make_unique<Fixed>("stereo", 15.0, 0.01), false});
    const FusedModel m(std::move(parts));
    EXPECT_EQ(measurePair(seen(1), seen(1), m).status, Status::Inconsistent);
}

TEST(AFusedReading, DropsOneCamerasAreaMethodThatStereoAndTheOtherCameraDisagreeWith) {
    std::vector<FusionPart> parts;
    parts.push_back({std::make_unique<Fixed>("pinhole_left", 37.0, 0.04), true});
    parts.push_back({std::make_unique<Fixed>("pinhole_right", 40.02, 0.04), true});
    parts.push_back({std::make_unique<Fixed>("stereo", 40.0, 0.03), false});
    const FusedModel m(std::move(parts));
    const PairReading r = measurePair(seen(1), seen(1), m);
    EXPECT_EQ(r.status, Status::Ok);
    EXPECT_EQ(r.dropped, std::vector<std::string>{"pinhole_left"});
}

TEST(TheConsistencyRule, NeedsAMajorityOfTheGroups) {
    const std::vector three{at("area_l", 40, 0.1), at("area_r", 40.1, 0.1), at("stereo", 45, 0.1)};
    EXPECT_TRUE(ConsistencyRule{}.check(three).consistent); // three groups: stereo dropped
    const std::vector<int> groups{0, 0, 1};
    EXPECT_FALSE(ConsistencyRule{}.check(three, groups).consistent); // one of two groups
}

TEST(AFusedReading, IsInconsistentWhenNoMajorityAgrees) {
    const FusedModel m = fuse({Fixed("pinhole_left", 30, 0.05), Fixed("pinhole_right", 40, 0.05),
                               Fixed("stereo", 50, 0.1)});
    const PairReading r = measurePair(seen(1), seen(1), m);
    EXPECT_EQ(r.status, Status::Inconsistent);
    EXPECT_TRUE(r.dropped.empty());
}

TEST(AFusedReading, OfTwoMethodsThatDisagreeIsInconsistent) {
    const FusedModel m = fuse({Fixed("pinhole_left", 40, 0.05), Fixed("stereo", 41, 0.05)});
    EXPECT_EQ(measurePair(seen(1), seen(1), m).status, Status::Inconsistent);
    const FusedModel loose =
        fuse({Fixed("pinhole_left", 40, 0.05), Fixed("stereo", 41, 0.05)}, ConsistencyRule{20});
    EXPECT_EQ(measurePair(seen(1), seen(1), loose).status, Status::Ok);
}

TEST(RepeatedInconsistentPairs, AreAnInconsistentReadingWithEachCamerasDistance) {
    const AreaCubicModel model;
    std::vector<PairReading> pairs;
    for (int i = 0; i < 10; ++i)
        pairs.push_back(measurePair(seen(11600), seen(11600 * 1.21), model));
    const Reading r = combine(pairs, model);
    EXPECT_EQ(r.status, Status::Inconsistent);
    EXPECT_FALSE(r.distanceCm);
    EXPECT_EQ(r.measured, 0u);
    EXPECT_EQ(r.leftCm.n, 10u);
    EXPECT_EQ(r.rightCm.n, 10u);
    EXPECT_GT(r.leftCm.mean - r.rightCm.mean, 1.5);
}

TEST(ReadingsWithADroppedMethod, NameItInTheReading) {
    const FusedModel m = fuse({Fixed("pinhole_left", 40.0, 0.05), Fixed("pinhole_right", 47, 0.05),
                               Fixed("stereo", 40.04, 0.04)});
    const std::vector pairs(3, measurePair(seen(1), seen(1), m));
    const Reading r = combine(pairs, m);
    EXPECT_EQ(r.status, Status::Ok);
    EXPECT_EQ(r.dropped, "pinhole_right");
}

} // namespace
} // namespace rangefinder::ranging
