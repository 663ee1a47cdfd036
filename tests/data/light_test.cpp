// SPDX-License-Identifier: Apache-2.0
// Issue 16's light gates: the disc from 0.4x to 2.0x the light, under 2700-6500 K, no red thing ok.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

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

void expectEveryPairOkWithinHalfAPercent(const std::map<std::string, Light>& lights) {
    for (const auto& [value, l] : lights) {
        EXPECT_EQ(l.ok, l.pairs) << value;
        EXPECT_LE(l.maxPct, 0.5) << value;
    }
}

TEST(TheExposureFrames, AreOkAndWithinHalfAPercentFromPointFourToTwiceTheLight) {
    for (const ranging::Methods m :
         {ranging::Methods::Area, ranging::Methods::Stereo, ranging::Methods::All}) {
        SCOPED_TRACE(nameOf(m));
        const auto lights = byLight("exposure", "light", m);
        ASSERT_EQ(lights.size(), 6u);
        expectEveryPairOkWithinHalfAPercent(lights);
    }
}

TEST(TheColourFrames, AreOkAndWithinHalfAPercentWithStereoUnderEveryLamp) {
    const auto lamps = byLight("colour", "kelvin", ranging::Methods::Stereo);
    ASSERT_EQ(lamps.size(), 4u);
    expectEveryPairOkWithinHalfAPercent(lamps);
}

TEST(TheColourFrames, AreOkAndWithinHalfAPercentWithEveryMethodUnderColdLight) {
    for (const ranging::Methods m : {ranging::Methods::Area, ranging::Methods::All}) {
        SCOPED_TRACE(nameOf(m));
        auto lamps = byLight("colour", "kelvin", m);
        std::erase_if(lamps, [](const auto& l) { return std::stod(l.first) < 5000; });
        ASSERT_EQ(lamps.size(), 2u); // 5000 K, the balanced white, and 6500 K
        expectEveryPairOkWithinHalfAPercent(lamps);
    }
}

// Not met yet (issue 16 item 3): under a warm lamp with the white balance fixed the paper turns
// orange, the disc's edge pixels stay red further out and the mask's area grows, so the area
// methods read 0.5-1.5 % near. Fused with stereo the two disagree and the pair is
// `inconsistent`, never `ok` at the wrong distance: that is what this gate holds.
TEST(TheColourFrames, AreNeverOkAtAWrongDistanceUnderAWarmLamp) {
    const config::Profile p = profile(Profiles::c270());
    auto model = ranging::makeCalibratedModel(p.area, p.stereo, ranging::AreaFit::Pinhole,
                                              ranging::Methods::All);
    ASSERT_TRUE(model) << model.error();
    const auto measured = cli::measureDataset(dataDir("colour"), **model);
    ASSERT_TRUE(measured) << measured.error();
    for (std::size_t i = 0; i < measured->rows.size(); ++i) {
        const cli::Row& r = measured->rows[i];
        if (r.pair.status != ranging::Status::Ok)
            continue;
        ASSERT_TRUE(r.pair.distanceCm && r.actualCm);
        EXPECT_LE(std::abs(ranging::errorPercent(*r.pair.distanceCm, *r.actualCm)), 0.5)
            << measured->dataset.rows[i].extra.at("kelvin") << " K at " << *r.actualCm << " cm";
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
