// SPDX-License-Identifier: Apache-2.0
// Gates of issue 16 (tilt) on tests/data/tilt: area, stereo and fused within 0.5 % up to 45 deg.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include <gtest/gtest.h>

#include "app/config/profile.h"
#include "app/ranging/fused_model.h"
#include "tests/data/data_support.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::datatest {
namespace {

// The identical rig's profile, made with the CLI from calib and chess_c270 only (once).
const std::filesystem::path& c270Profile() {
    static const test::TempDir dir;
    static const std::filesystem::path path = [] {
        const std::filesystem::path out = dir / "c270.toml";
        EXPECT_EQ(runCli({"calibrate", "--dataset", dataDir("calib").string(), "--out",
                          out.string(), "--no-plot"})
                      .code,
                  0);
        EXPECT_EQ(runCli({"calibrate-stereo", "--dataset", dataDir("chess_c270").string(),
                          "--board", "9x6", "--square-mm", "25", "--out", out.string()})
                      .code,
                  0);
        return out;
    }();
    return path;
}

struct TiltRow {
    double actualCm = 0, yawDeg = 0, pitchDeg = 0;
    ranging::PairReading pair;

    // The angle between the disc's normal and the rig's axis.
    double tiltDeg() const {
        constexpr double k = std::numbers::pi / 180;
        return std::acos(std::cos(yawDeg * k) * std::cos(pitchDeg * k)) / k;
    }
};

// Every pair of the tilt set through the profile's `methods` (`stereo` false: a profile of the
// area fits alone, which knows no intrinsics).
std::vector<TiltRow> measureTilt(ranging::Methods methods, bool stereo = true,
                                 double maxTiltDeg = ranging::kDefaultMaxTiltDeg) {
    auto profile = config::readProfile(c270Profile());
    EXPECT_TRUE(profile) << (profile ? "" : profile.error());
    if (!profile)
        return {};
    auto model =
        ranging::makeCalibratedModel(profile->area, stereo ? profile->stereo : std::nullopt,
                                     ranging::AreaFit::Pinhole, methods, {}, maxTiltDeg);
    EXPECT_TRUE(model) << (model ? "" : model.error());
    auto measured = model ? cli::measureDataset(dataDir("tilt"), **model)
                          : tl::expected<cli::MeasuredDataset, std::string>{};
    EXPECT_TRUE(measured) << (measured ? "" : measured.error());
    std::vector<TiltRow> rows;
    for (std::size_t i = 0; measured && i < measured->rows.size(); ++i) {
        const std::string& tilt = measured->dataset.rows[i].extra.at("tilt_deg");
        const std::size_t slash = tilt.find('/');
        rows.push_back({*measured->rows[i].actualCm, std::stod(tilt.substr(0, slash)),
                        std::stod(tilt.substr(slash + 1)), measured->rows[i].pair});
    }
    return rows;
}

double errorPct(double distanceCm, double actualCm) {
    return std::abs(ranging::errorPercent(distanceCm, actualCm));
}

// The largest |error| of one method's own distance over the rows, and the rows it answered.
std::pair<double, std::size_t> worstOf(const std::vector<TiltRow>& rows,
                                       const std::string& method) {
    double worst = 0;
    std::size_t answered = 0;
    for (const TiltRow& r : rows)
        for (const ranging::MethodEstimate& m : r.pair.methods)
            if (m.method == method) {
                worst = std::max(worst, errorPct(m.distanceCm, r.actualCm));
                ++answered;
            }
    std::cout << method << ": worst " << worst << " % over " << answered << " pairs\n";
    return {worst, answered};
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

TEST(AreaMethodsOnATiltedDisc, AreWithinHalfAPercentUpToFortyFiveDegrees) {
    const std::vector<TiltRow> rows = measureTilt(ranging::Methods::Area);
    for (const char* method : {"pinhole_left", "pinhole_right"}) {
        const auto [worst, answered] = worstOf(rows, method);
        EXPECT_EQ(answered, rows.size()) << method;
        EXPECT_LE(worst, 0.5) << method;
    }
}

TEST(FusedMethodsOnATiltedDisc, AreOkWithinHalfAPercentAndNoWorseThanTheBestMethod) {
    const std::vector<TiltRow> rows = measureTilt(ranging::Methods::All);
    double fused = 0;
    for (const TiltRow& r : rows) {
        EXPECT_EQ(r.pair.status, ranging::Status::Ok)
            << r.actualCm << " cm " << r.yawDeg << "/" << r.pitchDeg;
        ASSERT_TRUE(r.pair.distanceCm);
        fused = std::max(fused, errorPct(*r.pair.distanceCm, r.actualCm));
    }
    std::cout << "fused: worst " << fused << " %\n";
    EXPECT_LE(fused, 0.5);
    double best = 1e9;
    for (const char* method : {"pinhole_left", "pinhole_right", "stereo"})
        best = std::min(best, worstOf(rows, method).first);
    EXPECT_LE(fused, best);
}

TEST(TheTiltOfADisc, IsEstimatedWithinTwoDegrees) {
    // The set's jitter turns each disc by a further 0.5 degrees (one sigma) about each axis.
    double worst = 0;
    for (const TiltRow& r : measureTilt(ranging::Methods::All)) {
        ASSERT_TRUE(r.pair.tiltDeg) << r.actualCm << " cm " << r.yawDeg << "/" << r.pitchDeg;
        worst = std::max(worst, std::abs(*r.pair.tiltDeg - r.tiltDeg()));
    }
    std::cout << "tilt: worst error " << worst << " degrees\n";
    EXPECT_LE(worst, 2.0);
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

} // namespace
} // namespace rangefinder::datatest
