// SPDX-License-Identifier: Apache-2.0
// Gates of issue 16 (tilt) on tests/data/tilt and mixed: area, stereo, fused within 0.5 % to 45
// deg, the tilt within 1.41 and 1.27 degrees.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <map>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "app/config/profile.h"
#include "app/ranging/fused_model.h"
#include "tests/data/data_support.h"
#include "tests/data/profiles.h"

namespace rangefinder::datatest {
namespace {

struct TiltRow {
    double actualCm = 0, yawDeg = 0, pitchDeg = 0;
    double kelvin = 5000, light = 1; // manifest columns `kelvin`, `light`; else calib's light
    ranging::PairReading pair;

    // The angle between the disc's normal and the rig's axis.
    double tiltDeg() const {
        constexpr double kRadian = std::numbers::pi / 180; // per degree
        return std::acos(std::cos(yawDeg * kRadian) * std::cos(pitchDeg * kRadian)) / kRadian;
    }
};

// Every pair of a tilted set (`tilt`, `mixed`) through the identical rig's profile and
// `methods` (`stereo` false: a profile of the area fits alone, which knows no intrinsics).
std::vector<TiltRow> measureTilted(const std::string& dataset, ranging::Methods methods,
                                   bool stereo = true,
                                   double maxTiltDeg = ranging::kDefaultMaxTiltDeg) {
    const config::Profile p = profile(Profiles::c270());
    auto model = ranging::makeCalibratedModel(p.area, stereo ? p.stereo : std::nullopt,
                                              ranging::AreaFit::Pinhole, methods, {}, maxTiltDeg);
    EXPECT_TRUE(model) << (model ? "" : model.error());
    auto measured = model ? cli::measureDataset(dataDir(dataset), **model)
                          : tl::expected<cli::MeasuredDataset, std::string>{};
    EXPECT_TRUE(measured) << (measured ? "" : measured.error());
    std::vector<TiltRow> rows;
    for (std::size_t i = 0; measured && i < measured->rows.size(); ++i) {
        const auto& extra = measured->dataset.rows[i].extra;
        const std::string& tilt = extra.at("tilt_deg");
        const std::size_t slash = tilt.find('/');
        const auto number = [&](const char* column, double otherwise) {
            const auto it = extra.find(column);
            return it == extra.end() ? otherwise : std::stod(it->second);
        };
        rows.push_back({*measured->rows[i].actualCm, std::stod(tilt.substr(0, slash)),
                        std::stod(tilt.substr(slash + 1)), number("kelvin", 5000),
                        number("light", 1), measured->rows[i].pair});
    }
    return rows;
}

std::vector<TiltRow> measureTilt(ranging::Methods methods, bool stereo = true,
                                 double maxTiltDeg = ranging::kDefaultMaxTiltDeg) {
    return measureTilted("tilt", methods, stereo, maxTiltDeg);
}

double errorPct(double distanceCm, double actualCm) {
    return std::abs(ranging::errorPercent(distanceCm, actualCm));
}

// The largest |error| of one method's own distance over the rows (`inSpanOnly`: where the
// method was calibrated), and the rows it answered.
std::pair<double, std::size_t> worstOf(const std::vector<TiltRow>& rows, const std::string& method,
                                       bool inSpanOnly = false) {
    double worst = 0;
    std::size_t answered = 0;
    for (const TiltRow& r : rows)
        for (const ranging::MethodEstimate& m : r.pair.methods)
            if (m.method == method) {
                if (m.inSpan || !inSpanOnly)
                    worst = std::max(worst, errorPct(m.distanceCm, r.actualCm));
                ++answered;
            }
    std::cout << method << (inSpanOnly ? " in its span" : "") << ": worst " << worst << " % over "
              << answered << " pairs\n";
    return {worst, answered};
}

// The tilt set's gates, near the README's figures (each area method 0.37 %, fused 0.316 %, the
// tilt within 1.3 degrees): the worst of the renderings (the committed frames and
// SEED_OFFSET=100000, 200000 of tests/tools/make_datasets.sh, calib and chess_c270 re-rendered too)
// plus 10 %, rounded up to the next 0.01, but never looser than the old 0.5 %. The tilt: 1.28, 0.93
// and 1.17 degrees (SEED_OFFSET=200000), so 1.41 (1.1x the README's). The distances:
// re-rendered, the area methods read 0.67 and 0.62 %, fused 0.48 and 0.51 %, so the README's
// 0.37 % is the committed frames' luck and the old 0.5 % stays (1.35x and 1.6x the README's): a
// re-rendered tilt set can fail it, and its figures and this gate must then be measured again
// (tests/data/README.md, "The gates' margins").
constexpr double kTiltAreaPct = 0.5, kTiltFusedPct = 0.5;
constexpr double kTiltDeg = 1.41;

// Each area method answers every row, within `gatePct`.
void expectAreaWithin(const std::vector<TiltRow>& rows, double gatePct) {
    for (const char* method : {"pinhole_left", "pinhole_right"}) {
        const auto [worst, answered] = worstOf(rows, method);
        EXPECT_EQ(answered, rows.size()) << method;
        EXPECT_LE(worst, gatePct) << method;
    }
}

// Every row `ok` with a fused distance; returns the largest |error| of them.
double expectEveryPairOk(const std::vector<TiltRow>& rows) {
    double fused = 0;
    for (const TiltRow& r : rows) {
        EXPECT_EQ(r.pair.status, ranging::Status::Ok)
            << r.actualCm << " cm " << r.yawDeg << "/" << r.pitchDeg << " " << r.light << "x "
            << r.kelvin << " K";
        if (r.pair.distanceCm)
            fused = std::max(fused, errorPct(*r.pair.distanceCm, r.actualCm));
        else
            ADD_FAILURE() << "no distance at " << r.actualCm << " cm";
    }
    std::cout << "fused: worst " << fused << " % over " << rows.size() << " pairs\n";
    return fused;
}

// Each row says its tilt, within `gateDeg` of the true total tilt. The sets' jitter turns each
// disc by a further 0.5 degrees (one sigma) about each axis.
void expectTiltWithin(const std::vector<TiltRow>& rows, double gateDeg) {
    double worst = 0;
    for (const TiltRow& r : rows) {
        ASSERT_TRUE(r.pair.tiltDeg) << r.actualCm << " cm " << r.yawDeg << "/" << r.pitchDeg;
        worst = std::max(worst, std::abs(*r.pair.tiltDeg - r.tiltDeg()));
    }
    std::cout << "tilt: worst error " << worst << " degrees over " << rows.size() << " pairs\n";
    EXPECT_LE(worst, gateDeg);
}

TEST(TheTiltSet, TurnsTheDiscUpToFortyFiveDegreesAboutBothAxes) {
    const std::vector<TiltRow> rows = measureTilt(ranging::Methods::All);
    ASSERT_EQ(rows.size(), 28u);
    double maxYaw = 0, maxPitch = 0;
    for (const TiltRow& r : rows) {
        maxYaw = std::max(maxYaw, r.yawDeg);
        maxPitch = std::max(maxPitch, r.pitchDeg);
    }
    EXPECT_EQ(maxYaw, 45);
    EXPECT_EQ(maxPitch, 45);
}

TEST(AreaMethodsOnATiltedDisc, AreWithinTheirPublishedAccuracyUpToFortyFiveDegrees) {
    expectAreaWithin(measureTilt(ranging::Methods::Area), kTiltAreaPct);
}

TEST(FusedMethodsOnATiltedDisc, AreOkWithinTheirPublishedAccuracyAndNoWorseThanTheBestMethod) {
    const std::vector<TiltRow> rows = measureTilt(ranging::Methods::All);
    const double fused = expectEveryPairOk(rows);
    EXPECT_LE(fused, kTiltFusedPct);
    double best = 1e9;
    for (const char* method : {"pinhole_left", "pinhole_right", "stereo"})
        best = std::min(best, worstOf(rows, method).first);
    EXPECT_LE(fused, best);
}

TEST(TheTiltOfADisc, IsEstimatedWithinItsPublishedAccuracy) {
    expectTiltWithin(measureTilt(ranging::Methods::All), kTiltDeg);
}

TEST(ADiscTurnedBeyondMaxTilt, IsTooTiltedWithItsDistanceKept) {
    std::size_t tilted = 0;
    for (const TiltRow& r : measureTilt(ranging::Methods::All, true, 20)) {
        const bool beyond = r.tiltDeg() > 22, within = r.tiltDeg() < 18;
        if (beyond) {
            EXPECT_EQ(r.pair.status, ranging::Status::TooTilted) << r.yawDeg << "/" << r.pitchDeg;
        }
        if (within) {
            EXPECT_EQ(r.pair.status, ranging::Status::Ok) << r.yawDeg << "/" << r.pitchDeg;
        }
        EXPECT_TRUE(r.pair.distanceCm);
        tilted += r.pair.status == ranging::Status::TooTilted ? 1 : 0;
    }
    EXPECT_EQ(tilted, 16u); // 30 and 45 degrees about either axis, at four distances
}

// Without the cameras' intrinsics (a profile of `calibrate` alone) the area methods cannot see
// the tilt: at 45 degrees they read far by more than 10 %, and no tilt is reported.
TEST(AreaMethodsWithoutIntrinsics, DoNotSeeTheTilt) {
    const std::vector<TiltRow> rows = measureTilt(ranging::Methods::Area, false);
    double worst45 = 0;
    for (const TiltRow& r : rows) {
        EXPECT_FALSE(r.pair.tiltDeg);
        if (r.tiltDeg() > 44 && r.pair.distanceCm)
            worst45 = std::max(worst45, errorPct(*r.pair.distanceCm, r.actualCm));
    }
    std::cout << "area without intrinsics at 45 degrees: worst " << worst45 << " %\n";
    EXPECT_GT(worst45, 10.0);
}

// The mixed set (issue 16 item 4): both axes at once and either way, 0.4-2.0x the light, lamps
// of 2700-6500 K. Its pairs up to kStrictUpToLight, under every lamp, are held to the tilt
// set's gates: every pair `ok`, fused and each area method within 0.5 %, the tilt within 2
// degrees. Not met yet, so held to less: tilted 20 degrees or more at 2.0x the light the paper
// clips, which pulls the edge in (area_pinhole_model.h), and the area methods alone read up to
// 0.9 % far; held within 1 %. Fused, which then leans on stereo (kClippedEdgeUncertainty), is
// held to 0.5 %. When the area methods are fixed, raise kStrictUpToLight to 2.0.
constexpr double kStrictUpToLight = 1.4;
// The mixed set's tilt, README within 1.2 degrees (gated light) and 0.9 (bright): the committed
// frames 1.15 and 0.94, SEED_OFFSET=100000 0.87 and 0.96, so 1.27 (10 % over the worst). Its
// distance gates stay 0.5 and 1 %, 1.04-1.2x the README's figures (re-rendered: fused 0.47 and
// 0.36 %, area 0.49 % in its span, 1.05 % at twice the light).
constexpr double kMixedTiltDeg = 1.27;

enum class Lighting { Gated, Bright };

Lighting lightingOf(const TiltRow& r) {
    return r.light > kStrictUpToLight ? Lighting::Bright : Lighting::Gated;
}

std::vector<TiltRow> mixedRows(ranging::Methods methods, Lighting lighting) {
    std::vector<TiltRow> rows = measureTilted("mixed", methods);
    std::erase_if(rows, [&](const TiltRow& r) { return lightingOf(r) != lighting; });
    return rows;
}

// The README's numbers for one group (--methods all: each method's own distance and the fused
// one, |error| of the worst pair; the status words).
void printGroup(const char* name, const std::vector<TiltRow>& rows) {
    double area = 0, stereo = 0, fused = 0;
    std::map<std::string, int> statuses;
    for (const TiltRow& r : rows) {
        for (const ranging::MethodEstimate& m : r.pair.methods) {
            double& worst = m.method == "stereo" ? stereo : area; // area: pinhole_left, _right
            worst = std::max(worst, errorPct(m.distanceCm, r.actualCm));
        }
        if (r.pair.distanceCm)
            fused = std::max(fused, errorPct(*r.pair.distanceCm, r.actualCm));
        ++statuses[std::string(ranging::toString(r.pair.status))];
    }
    std::cout << "mixed, " << name << ", " << rows.size() << " pairs: area " << area
              << " %, stereo " << stereo << " %, fused " << fused << " %;";
    for (const auto& [word, n] : statuses)
        std::cout << " " << n << " " << word;
    std::cout << "\n";
}

TEST(TheMixedSet, TurnsTheDiscAboutBothAxesAtOnceEitherWayInEveryLight) {
    const std::vector<TiltRow> rows = measureTilted("mixed", ranging::Methods::All);
    ASSERT_EQ(rows.size(), 26u);
    std::size_t both = 0, negativeYaw = 0, negativePitch = 0;
    std::map<double, std::size_t> lamps, lights;
    for (const TiltRow& r : rows) {
        both += r.yawDeg != 0 && r.pitchDeg != 0 ? 1 : 0;
        negativeYaw += r.yawDeg < 0 ? 1 : 0;
        negativePitch += r.pitchDeg < 0 ? 1 : 0;
        EXPECT_LE(r.tiltDeg(), 45.0) << r.yawDeg << "/" << r.pitchDeg;
        ++lamps[r.kelvin];
        ++lights[r.light];
    }
    EXPECT_GE(both, 18u);
    EXPECT_GE(negativeYaw, 8u);
    EXPECT_GE(negativePitch, 8u);
    EXPECT_EQ(lamps, (std::map<double, std::size_t>{{2700, 3}, {4000, 3}, {5000, 10}, {6500, 10}}));
    EXPECT_EQ(lights.size(), 6u); // 0.4, 0.5, 0.7, 1.0, 1.4, 2.0
    for (const auto& [name, lighting] : {std::pair{"gated", Lighting::Gated},
                                         std::pair{"bright (not met yet)", Lighting::Bright}}) {
        std::vector<TiltRow> group;
        std::copy_if(rows.begin(), rows.end(), std::back_inserter(group),
                     [wanted = lighting](const TiltRow& r) { return lightingOf(r) == wanted; });
        printGroup(name, group);
    }
}

// One test, not two: each test process calibrates the profile again (about 5 s).
TEST(TheMixedSetInTheGatedLight, IsOkWithAreaAndFusedWithinHalfAPercentAndItsTilt) {
    const std::vector<TiltRow> rows = mixedRows(ranging::Methods::All, Lighting::Gated);
    EXPECT_EQ(rows.size(), 22u); // 16 at 5000-6500 K, 6 under warm lamps (2700, 4000 K)
    EXPECT_LE(expectEveryPairOk(rows), 0.5);
    expectTiltWithin(rows, kMixedTiltDeg);
    // Each area method's own distance (as with --methods area). Outside the calibrated span
    // (26.25-48.75 cm) the fused reading leaves the area methods out, and the fused gate above
    // holds those pairs (at 25 cm, -30/20, 0.58-0.65 %: the jitter put that disc 1.2 mm
    // farther, 0.49 %, says the renderer's --truth).
    for (const char* method : {"pinhole_left", "pinhole_right"}) {
        const auto [worst, answered] = worstOf(rows, method, true);
        EXPECT_EQ(answered, rows.size()) << method;
        EXPECT_LE(worst, 0.5) << method;
        EXPECT_LE(worstOf(rows, method).first, 1.0) << method;
    }
}

// Fused and stereo are within the gate; the area methods alone are not yet (kStrictUpToLight).
TEST(TheMixedSetInBrightLight, IsOkFusedWithinHalfAPercentAndTheAreaMethodsWithinOne) {
    const std::vector<TiltRow> rows = mixedRows(ranging::Methods::All, Lighting::Bright);
    EXPECT_EQ(rows.size(), 4u);
    EXPECT_LE(expectEveryPairOk(rows), 0.5);
    EXPECT_LE(worstOf(rows, "stereo").first, 0.5);
    for (const char* method : {"pinhole_left", "pinhole_right"})
        EXPECT_LE(worstOf(rows, method).first, 1.0) << method;
    expectTiltWithin(rows, kMixedTiltDeg);
}

} // namespace
} // namespace rangefinder::datatest
