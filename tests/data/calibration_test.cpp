// SPDX-License-Identifier: Apache-2.0
// Accuracy gates of issue 7 on frames the calibration never saw: calibrate, calibrate-stereo,
// stereo ranging to 200 cm and the board's width at 2-6 m.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include <gtest/gtest.h>

#include "app/cli/output.h"
#include "app/config/profile.h"
#include "tests/data/data_support.h"
#include "tests/data/profiles.h"

namespace rangefinder::datatest {
namespace {

struct Errors {
    double tableMaxPct = 0; // of the mean pair per distance, as the thesis computes it
    double pairMaxPct = 0;  // of every single pair
    std::size_t pairs = 0, measured = 0;
};

// Every pair of `dataset` measured with the profile's `methods`; only the distances in
// [fromCm, toCm] count.
Errors errorsOf(const std::string& dataset, const std::filesystem::path& profilePath,
                ranging::Methods methods, double fromCm = 0, double toCm = 1e9) {
    const config::Profile p = profile(profilePath);
    auto model = ranging::makeCalibratedModel(p.area, p.stereo, ranging::AreaFit::Pinhole, methods);
    EXPECT_TRUE(model) << (model ? "" : model.error());
    if (!model)
        return {};
    auto measured = cli::measureDataset(dataDir(dataset), **model);
    EXPECT_TRUE(measured) << (measured ? "" : measured.error());
    if (!measured)
        return {};
    Errors e;
    std::vector<cli::Row> rows;
    for (const cli::Row& r : measured->rows) {
        if (!r.actualCm || *r.actualCm < fromCm || *r.actualCm > toCm)
            continue;
        rows.push_back(r);
        ++e.pairs;
        if (r.pair.distanceCm) {
            ++e.measured;
            e.pairMaxPct = std::max(
                e.pairMaxPct, std::abs(ranging::errorPercent(*r.pair.distanceCm, *r.actualCm)));
        }
    }
    const auto table = cli::tableRows(rows, **model);
    e.tableMaxPct = cli::tableError(table).maxPct;
    std::cout << dataset << " " << fromCm << "-" << toCm << " cm: max |error| " << e.tableMaxPct
              << " % (mean pair per distance), worst single pair " << e.pairMaxPct << " %, "
              << e.measured << "/" << e.pairs << " pairs measured\n";
    return e;
}

// Each gate sits near the README's figure: the worst of three renderings of the set (the
// committed frames and SEED_OFFSET=100000 and 200000 of tests/tools/make_datasets.sh, the
// calibration sets re-rendered too) plus 10 % of it, rounded up to the next 0.01, so that a
// re-rendered set passes while a regression of about 1.5x the README's figure fails (each
// comment says how many times the README's figure its gate is). tests/data/README.md, "The
// gates' margins".
struct Gate {
    double tableMaxPct, pairMaxPct; // the README's "max (worst single pair)"
};

// README 0.17 % (0.43 %); the renderings: 0.17 (0.43), 0.25 (0.48): 1.65x and 1.16x the README's
// (the pair's gate stays the old 0.5, tighter than 10 % over 0.48).
constexpr Gate kExp2{0.28, 0.5};
// README 0.11 % (0.34 %); 0.11 (0.34), 0.14 (0.39), 0.15 (0.30): 1.55x and 1.29x the README's.
constexpr Gate kExp3{0.17, 0.44};
// README 0.24 % (0.38 %); 0.24 (0.38), 0.28 (0.46), 0.33 (0.47): 1.54x and 1.37x the README's.
constexpr Gate kExp5{0.37, 0.52};

// Every pair of `dataset` measured (between fromCm and toCm) and within `gate`.
void expectAccuracy(const std::string& dataset, const std::filesystem::path& profilePath,
                    ranging::Methods methods, std::size_t pairs, Gate gate, double fromCm = 0,
                    double toCm = 1e9) {
    const Errors e = errorsOf(dataset, profilePath, methods, fromCm, toCm);
    EXPECT_EQ(e.measured, e.pairs);
    EXPECT_EQ(e.pairs, pairs);
    EXPECT_LE(e.tableMaxPct, gate.tableMaxPct);
    EXPECT_LE(e.pairMaxPct, gate.pairMaxPct);
}

void expectAreaAccuracy(const std::string& dataset, const std::filesystem::path& profilePath,
                        std::size_t pairs, Gate gate) {
    expectAccuracy(dataset, profilePath, ranging::Methods::Area, pairs, gate);
}

TEST(Exp2AfterCalibrate, IsWithinItsPublishedAccuracyOverTwentyFiveToFiftyCentimetres) {
    expectAreaAccuracy("exp2", Profiles::c270(), 66, kExp2);
}

TEST(Exp3AfterCalibrate, IsWithinItsPublishedAccuracyWithTwoDifferentCameras) {
    expectAreaAccuracy("exp3", Profiles::mixed(), 66, kExp3);
}

TEST(Exp5AfterCalibrate, IsWithinItsPublishedAccuracyWithTwoDifferentKnockedCameras) {
    expectAreaAccuracy("exp5", Profiles::mixed(), 24, kExp5);
}

// The renderer's rigs: cameras 80 mm apart; c270 fx = fy = 562 px, usb5mp 735 px. The README:
// baseline 79.991 mm (-0.011 %), fx 562.05 / 561.84, stereo RMS 0.053 px; the mixed pair
// 80.036 mm (+0.045 %), fx 735.43 / 562.43, 0.065 px. The three renderings' worst: c270
// baseline -0.015 %, a focal length 0.039 % off, RMS 0.0545 px; mixed +0.045 %, 0.103 %,
// 0.065 px. The gates, as above: c270 0.02 % (1.8x the README's -0.011 %: the renderer's noise
// is that large), 0.05 %, 0.08 px; mixed 0.05 % (1.1x), 0.12 %, 0.08 px (1.2x its 0.065).
struct RigGate {
    double leftFx, rightFx;              // the rendered rig's
    double baselinePct, focalPct, rmsPx; // the gates
};
constexpr RigGate kC270Rig{562, 562, 0.02, 0.05, 0.08};
constexpr RigGate kMixedRig{735, 562, 0.05, 0.12, 0.08};

void expectRecovered(const std::filesystem::path& path, const RigGate& g) {
    const config::Profile p = profile(path);
    ASSERT_TRUE(p.stereo);
    const ranging::StereoCalibration& s = *p.stereo;
    std::cout << path.filename() << ": baseline " << s.baselineMm() << " mm, fx " << s.left.fx()
              << " / " << s.right.fx() << ", fy " << s.left.fy() << " / " << s.right.fy()
              << " px, stereo RMS " << s.rmsStereoPx << " px\n";
    EXPECT_NEAR(s.baselineMm(), 80.0, g.baselinePct / 100 * 80);
    for (const auto& [focal, rendered] :
         {std::pair{s.left.fx(), g.leftFx}, std::pair{s.left.fy(), g.leftFx},
          std::pair{s.right.fx(), g.rightFx}, std::pair{s.right.fy(), g.rightFx}})
        EXPECT_NEAR(focal, rendered, g.focalPct / 100 * rendered);
    EXPECT_LT(s.rmsStereoPx, g.rmsPx);
}

TEST(CalibrateStereoOnIdenticalCameras, RecoversTheBaselineAndFocalLengths) {
    expectRecovered(Profiles::c270(), kC270Rig);
}

TEST(CalibrateStereoOnDifferentCameras, RecoversTheBaselineAndFocalLengths) {
    expectRecovered(Profiles::mixed(), kMixedRig);
}

// Stereo at 15-200 cm, every pair measured. README 0.05 % (0.17 %) and 0.14 % (0.26 %); the
// three renderings: c270 0.05 (0.17), 0.05 (0.10), 0.04 (0.13): 1.2x and 1.1x the README's;
// mixed 0.14 (0.26), 0.10 (0.48), 0.06 (0.33): 1.1x and 2.0x (one pair at 200 cm, where a
// tenth of a pixel of disparity is 0.3 %, varies that much between renderings).
constexpr Gate kStereoC270{0.06, 0.19};
constexpr Gate kStereoMixed{0.16, 0.53};

void expectStereoAccuracy(const std::string& dataset, const std::filesystem::path& profilePath,
                          std::size_t pairs, Gate gate) {
    expectAccuracy(dataset, profilePath, ranging::Methods::Stereo, pairs, gate, 15, 200);
}

TEST(StereoOnIdenticalCameras, IsWithinItsPublishedAccuracyTo200Centimetres) {
    expectStereoAccuracy("stereo_c270", Profiles::c270(), 39, kStereoC270);
}

TEST(StereoOnDifferentCameras, IsWithinItsPublishedAccuracyTo200Centimetres) {
    expectStereoAccuracy("stereo_mixed", Profiles::mixed(), 37, kStereoMixed);
}

// What the consistency rule made of every pair of `dataset` under a profile's `methods`.
struct Verdicts {
    std::size_t pairs = 0, ok = 0, inconsistent = 0, withDropped = 0;
    std::size_t okOff = 0; // ok, but more than `offPct` off
    double okMaxPct = 0;
};

Verdicts verdictsOf(const std::string& dataset, const std::filesystem::path& profilePath,
                    ranging::Methods methods, double offPct) {
    const config::Profile p = profile(profilePath);
    auto model = ranging::makeCalibratedModel(p.area, p.stereo, ranging::AreaFit::Pinhole, methods);
    EXPECT_TRUE(model) << (model ? "" : model.error());
    auto measured = model ? cli::measureDataset(dataDir(dataset), **model)
                          : tl::expected<cli::MeasuredDataset, std::string>{};
    EXPECT_TRUE(measured) << (measured ? "" : measured.error());
    Verdicts v;
    std::string inconsistentAt;
    for (const cli::Row& r : measured ? measured->rows : std::vector<cli::Row>{}) {
        ++v.pairs;
        if (r.pair.status == ranging::Status::Inconsistent) {
            ++v.inconsistent;
            inconsistentAt += " " + std::to_string(std::lround(r.actualCm.value_or(0)));
        }
        v.withDropped += r.pair.dropped.empty() ? 0 : 1;
        if (r.pair.status != ranging::Status::Ok || !r.actualCm)
            continue;
        ++v.ok;
        const double off = std::abs(ranging::errorPercent(*r.pair.distanceCm, *r.actualCm));
        v.okMaxPct = std::max(v.okMaxPct, off);
        v.okOff += off > offPct ? 1 : 0;
    }
    std::cout << dataset << " with " << profilePath.filename() << ": " << v.pairs << " pairs, "
              << v.ok << " ok (worst " << v.okMaxPct << " %), " << v.inconsistent << " inconsistent"
              << (inconsistentAt.empty() ? "" : " (cm:" + inconsistentAt + ")") << ", "
              << v.withDropped << " with a method dropped\n";
    return v;
}

// What the README's consistency table says of one set under one profile: the pairs, how many
// are `ok` and `inconsistent`, and how far off the worst `ok` pair may be (its figure in
// brackets there, and the margin of tests/data/README.md). The counts are exact: the frames are
// committed, so a model that answered `no_target` everywhere, or `ok` at a wrong distance, fails.
struct Expected {
    const char* dataset;
    const std::filesystem::path& profile;
    std::size_t pairs, ok, inconsistent;
    double okMaxPct;
};

Verdicts expectVerdicts(const Expected& e) {
    SCOPED_TRACE(std::string(e.dataset) + " with " + e.profile.filename().string());
    const Verdicts v = verdictsOf(e.dataset, e.profile, ranging::Methods::All, e.okMaxPct);
    EXPECT_EQ(v.pairs, e.pairs);
    EXPECT_EQ(v.ok, e.ok);
    EXPECT_EQ(v.inconsistent, e.inconsistent);
    EXPECT_LE(v.okMaxPct, e.okMaxPct);
    return v;
}

// Issue 14: the identical rig's profile on the mixed rig's frames fused to 17 % off at 50 cm
// and said ok. Now no pair of them is ok at a wrong distance: exp3's 66 are all inconsistent
// (the README), exp5's 3 ok are within 0.21 %.
TEST(AProfileFromAnotherRig, IsNeverOkAtAWrongDistance) {
    expectVerdicts({"exp3", Profiles::c270(), 66, 0, 66, 1.0});
    expectVerdicts({"exp5", Profiles::c270(), 24, 3, 21, 1.0});
}

// A rig measured with its own profile (exp5 is the rig chess_mixed was taken with) never trips
// the rule: the README's 66 of 66 `ok` (worst 0.49 %) and 24 of 24 (0.37 %). The worst `ok`
// pair's gates as above: exp2 0.49 and 0.40 re-rendered, so 0.54 (1.1x); exp5 0.37, 0.44, 0.42,
// so 0.48 (1.3x).
TEST(TheRigsOwnProfiles, NeverTripTheConsistencyRule) {
    for (const auto& [dataset, profilePath, pairs, okMaxPct] :
         {std::tuple{"exp2", Profiles::c270(), 66u, 0.54},
          std::tuple{"exp5", Profiles::mixed(), 24u, 0.48}}) {
        EXPECT_EQ(expectVerdicts({dataset, profilePath, pairs, pairs, 0, okMaxPct}).withDropped, 0u)
            << dataset;
    }
}

// Where the methods honestly disagree: exp3's and exp4's rigs are not the ones their
// chessboards were taken with (exp4's cameras are knocked a degree, exp3's mixed pair is
// exp5's before the knock), so stereo reads 10-25 % off; and on the stereo sets at 15-20 cm
// both area methods read 27-31 cm. Such pairs are inconsistent, never ok at a wrong distance;
// the README: 66 and 24 `inconsistent`, 31 `ok` (0.21 %) and 8 `inconsistent`, 31 `ok` (0.30 %)
// and 6 `inconsistent` (the other four: discs off the centre line at 30-50 cm whose left area
// method reads 0.8-1.7 % far). The worst `ok` pair of the stereo sets, as above: 0.21, 0.17,
// 0.22, so 0.24 (1.1x); 0.30, 0.48, 0.33, so 0.53 (1.8x). The counts hold for the committed
// frames only: re-rendered, a pair or two near the rule's limit change side.
TEST(AllMethodsTogether, AreNeverOkAtAWrongDistance) {
    expectVerdicts({"exp3", Profiles::mixed(), 66, 0, 66, 1.0});
    expectVerdicts({"exp4", Profiles::c270(), 24, 0, 24, 1.0});
    expectVerdicts({"stereo_c270", Profiles::c270(), 39, 31, 8, 0.24});
    expectVerdicts({"stereo_mixed", Profiles::mixed(), 37, 31, 6, 0.53});
}

// The robot paper's Table I case. The thesis' three erosions take a 9 px tall board at 6 m
// away entirely (and so measure nothing there); one leaves it, and is what this test uses.
TEST(TheBoardAtTwoToSixMetres, MeasuresItsWidthWithinOnePointFivePercent) {
    const config::Profile p = profile(Profiles::c270());
    auto model = ranging::makeCalibratedModel(p.area, p.stereo, ranging::AreaFit::Pinhole,
                                              ranging::Methods::Stereo);
    ASSERT_TRUE(model) << model.error();
    vision::VisionSettings vision;
    vision.targetShape = vision::TargetShape::Any;
    vision.erodeIterations = 1;
    auto measured = cli::measureDataset(dataDir("board"), **model, vision);
    ASSERT_TRUE(measured) << measured.error();
    cli::writeSizeTable(std::cout, measured->rows);
    const auto rows = cli::sizeRows(measured->rows);
    ASSERT_EQ(rows.size(), 5u);
    for (const cli::SizeRow& r : rows) {
        SCOPED_TRACE(r.actualCm.value_or(0));
        EXPECT_EQ(r.widthMm.n, 10u);
        ASSERT_TRUE(r.errorPct);
        EXPECT_LE(std::abs(*r.errorPct), 1.5);
        // The repeats agree: s / sqrt(n) well under the gate.
        EXPECT_LT(r.widthMm.standardError, 5.0);
        EXPECT_NEAR(r.heightMm.mean, 100, 5);
    }
}

} // namespace
} // namespace rangefinder::datatest
