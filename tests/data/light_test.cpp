// SPDX-License-Identifier: Apache-2.0
// Issue 16's light gates: the disc from 0.4x to 2.0x the light, under 2700-6500 K, no red thing ok.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "tests/data/data_support.h"
#include "tests/data/profiles.h"

namespace rangefinder::datatest {
namespace {

// One value of a light dataset's column (a light level, a colour temperature), over its pairs.
struct Light {
    std::size_t pairs = 0, ok = 0;
    double maxPct = 0; // |error| of the worst pair that has a distance
};

const char* nameOf(ranging::Methods m) {
    return m == ranging::Methods::Area ? "area" : m == ranging::Methods::Stereo ? "stereo" : "all";
}

// Every pair of `dataset` measured with the identical rig's profile and `methods`, grouped by
// the manifest's `column`.
std::map<std::string, Light> byLight(const std::string& dataset, const std::string& column,
                                     ranging::Methods methods) {
    const config::Profile p = profile(Profiles::c270());
    auto model = ranging::makeCalibratedModel(p.area, p.stereo, ranging::AreaFit::Pinhole, methods);
    EXPECT_TRUE(model) << (model ? "" : model.error());
    auto measured = model ? cli::measureDataset(dataDir(dataset), **model)
                          : tl::expected<cli::MeasuredDataset, std::string>{};
    EXPECT_TRUE(measured) << (measured ? "" : measured.error());
    std::map<std::string, Light> out;
    for (std::size_t i = 0; measured && i < measured->rows.size(); ++i) {
        const cli::Row& r = measured->rows[i];
        Light& l = out[measured->dataset.rows[i].extra.at(column)];
        ++l.pairs;
        l.ok += r.pair.status == ranging::Status::Ok ? 1 : 0;
        if (r.pair.distanceCm && r.actualCm)
            l.maxPct = std::max(l.maxPct,
                                std::abs(ranging::errorPercent(*r.pair.distanceCm, *r.actualCm)));
    }
    // The numbers the README's table quotes.
    for (const auto& [value, l] : out)
        std::cout << dataset << " " << column << " " << value << " --methods " << nameOf(methods)
                  << ": " << l.ok << "/" << l.pairs << " ok, max |error| " << l.maxPct << " %\n";
    return out;
}

// The worst pair of a set under one method, over all its lights, at most `gatePct`, and every
// pair `ok`.
void expectEveryPairOkWithin(const std::map<std::string, Light>& lights, double gatePct) {
    double worst = 0;
    for (const auto& [value, l] : lights) {
        EXPECT_EQ(l.ok, l.pairs) << value;
        EXPECT_LE(l.maxPct, gatePct) << value;
        worst = std::max(worst, l.maxPct);
    }
    std::cout << "worst pair " << worst << " % (gate " << gatePct << " %)\n";
}

// The gates of the README's light table ("after" columns, the worst light of each method):
// each is the worst of three renderings (the committed frames and SEED_OFFSET=100000, 200000 of
// tests/tools/make_datasets.sh, calib and chess_c270 re-rendered too) plus 10 %, rounded up to
// the next 0.01, so a re-rendered set passes; the renderer's noise alone moves the worst pair
// of these 16-24 pairs 1.4-2.2x, so a gate is 1.5-1.7x the README's figure (exposure) or the
// old 0.5 % (colour), never looser than that (tests/data/README.md, "The gates' margins").
struct LightGate {
    ranging::Methods methods;
    double gatePct;
};

// README: area 0.27 %, stereo 0.28 %, fused 0.26 %; the renderings' worst: area 0.40, stereo
// 0.43, fused 0.36 (SEED_OFFSET=100000; 200000: 0.33, 0.29, 0.27); the gates 1.6x, 1.7x, 1.5x.
constexpr LightGate kExposureGates[] = {{ranging::Methods::Area, 0.44},
                                        {ranging::Methods::Stereo, 0.48},
                                        {ranging::Methods::All, 0.40}};
// README: area 0.35 %, stereo 0.21 %, fused 0.26 %; the renderings' worst: area 0.47 and 0.58,
// stereo 0.30 and 0.46, fused 0.34 and 0.50 (SEED_OFFSET=100000, 200000), so the old 0.5 % stays
// for all three (1.4x, 2.4x, 1.9x the README's): the lamps' four pairs each are too few for a
// tighter gate that a re-rendered set passes, and a re-rendered set can fail even this one.
constexpr LightGate kColourGates[] = {
    {ranging::Methods::Area, 0.5}, {ranging::Methods::Stereo, 0.5}, {ranging::Methods::All, 0.5}};

TEST(TheExposureFrames, AreOkAndWithinTheirPublishedAccuracyFromPointFourToTwiceTheLight) {
    for (const auto& [methods, gatePct] : kExposureGates) {
        SCOPED_TRACE(nameOf(methods));
        const auto lights = byLight("exposure", "light", methods);
        ASSERT_EQ(lights.size(), 6u);
        expectEveryPairOkWithin(lights, gatePct);
    }
}

// Under a warm lamp with the white balance fixed the paper turns orange and the pixels the
// disc's rim half covers pass the red rule: the blob area read 1.2 % near at 2700 K (and fused,
// `inconsistent`). The area methods range from the sub-pixel edge, which no lamp's colour moves.
TEST(TheColourFrames, AreOkAndWithinTheirPublishedAccuracyWithEveryMethodUnderEveryLamp) {
    for (const auto& [methods, gatePct] : kColourGates) {
        SCOPED_TRACE(nameOf(methods));
        const auto lamps = byLight("colour", "kelvin", methods);
        ASSERT_EQ(lamps.size(), 4u); // 2700, 4000, 5000 (the balanced white) and 6500 K
        expectEveryPairOkWithin(lamps, gatePct);
    }
}

// Calibrating where the sensor clips the paper around the disc (twice the light): the clipped
// edge is pulled in, and an edge fit of it would read every unclipped disc near. So the profile
// gets no edge fit, and calibrate says why; at the calibration's light it gets one.
TEST(CalibratingInTwiceTheLight, GivesTheProfileNoEdgeFitAndSaysWhy) {
    for (const auto& [light, clipped] : {std::pair{"2.0", true}, std::pair{"1.0", false}}) {
        SCOPED_TRACE(light);
        const test::TempDir dir;
        std::string manifest = "left,right,actual_cm\n";
        for (const std::string cm : {"27.5", "32.5", "40.0", "47.5"}) {
            const std::string stem = std::string(light) + "_" + cm + "cm_";
            for (const std::string side : {"left.jpg", "right.jpg"})
                std::filesystem::copy_file(dataDir("exposure") / (stem + side),
                                           dir / (stem + side));
            manifest += stem + "left.jpg," + stem + "right.jpg," + cm + "\n";
        }
        dir.write("manifest.csv", manifest);
        const auto r = runCli({"calibrate", "--dataset", dir.path().string(), "--out",
                               (dir / "p.toml").string(), "--no-plot"});
        ASSERT_EQ(r.code, 0) << r.err;
        const config::Profile p = profile(dir / "p.toml");
        ASSERT_TRUE(p.area);
        EXPECT_EQ(p.area->edgeLeft.has_value(), !clipped);
        EXPECT_EQ(p.area->edgeRight.has_value(), !clipped);
        EXPECT_EQ(r.err.find("the sensor clipped the paper around the disc") != std::string::npos,
                  clipped)
            << r.err;
    }
}

// A false positive: a frame without the disc that reads `ok` (or gives any distance).
TEST(RedThingsThatAreNotTheDisc, AreNeverOkInAnyLight) {
    std::size_t frames = 0, positives = 0;
    const cli::MeasuredDataset& m = measure("red_things");
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
        const cli::Row& r = m.rows[i];
        const auto& extra = m.dataset.rows[i].extra;
        ++frames;
        const bool positive = r.pair.status == ranging::Status::Ok || r.pair.distanceCm;
        positives += positive ? 1 : 0;
        EXPECT_FALSE(positive) << extra.at("case") << " " << extra.at("light") << ": "
                               << ranging::toString(r.pair.status);
    }
    std::cout << "red_things: " << positives << " false positives in " << frames << " pairs\n";
    EXPECT_EQ(frames, 25u);
}

TEST(RedThingsThatAreNotTheDisc, KeepTheirStatusWordInEveryLight) {
    const std::map<std::string, std::string> expected{{"orange_note", "no_target"},
                                                      {"red_square", "not_round"},
                                                      {"red_bar", "not_round"},
                                                      {"red_bar_cut_by_border", "target_cut_off"},
                                                      {"red_strip", "not_round"}};
    const cli::MeasuredDataset& m = measure("red_things");
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
        const auto& extra = m.dataset.rows[i].extra;
        ++seen[extra.at("case")];
        EXPECT_EQ(ranging::toString(m.rows[i].pair.status), expected.at(extra.at("case")))
            << extra.at("case") << " " << extra.at("light");
    }
    for (const auto& [what, word] : expected)
        EXPECT_EQ(seen[what], 5u) << what; // 0.4x, 1x, 2x, 2700 K, 6500 K
}

TEST(TheNegativesThatMustBeRefused, AreNeverOk) {
    std::size_t frames = 0, positives = 0;
    const cli::MeasuredDataset& m = measure("negatives");
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
        if (m.dataset.rows[i].extra.at("expect") == "ok")
            continue;
        ++frames;
        positives += m.rows[i].pair.status == ranging::Status::Ok ? 1 : 0;
    }
    std::cout << "negatives: " << positives << " false positives in " << frames << " pairs\n";
    EXPECT_EQ(positives, 0u);
    EXPECT_EQ(frames, 9u);
}

} // namespace
} // namespace rangefinder::datatest
