// SPDX-License-Identifier: Apache-2.0
// Unit tests of calibration profiles: exact round trips, file:line errors, partial updates.
#include <tuple>

#include <gtest/gtest.h>

#include "app/config/profile.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::config {
namespace {

ranging::AreaCalibration area() {
    ranging::AreaCalibration a;
    a.dataset = "calib";
    a.imageSize = {640, 480};
    a.span = {26.25, 48.75};
    a.pairs = 30;
    a.distances = 10;
    a.pinholeLeft.fit = {2298.4530498564577, 4.9234474993493755};
    a.pinholeRight.fit = {2299.9, 4.95};
    for (auto* f : {&a.pinholeLeft.residuals, &a.pinholeRight.residuals, &a.cubicCentre.residuals,
                    &a.cubicLeft.residuals, &a.cubicRight.residuals})
        *f = {30, 0.044, 0.1188198529560597, 0.31};
    a.cubicCentre.cubic = a.cubicLeft.cubic = a.cubicRight.cubic = ranging::kThesisCubic;
    return a;
}

ranging::StereoCalibration stereo() {
    ranging::StereoCalibration s;
    s.dataset = "chess";
    s.pattern = {9, 6};
    s.squareMm = 25;
    s.imageSize = {640, 480};
    s.views = 20;
    s.left.matrix = {562.05, 0, 319.9, 0, 562.2, 239.7, 0, 0, 1};
    s.right.matrix = {561.8, 0, 321.4, 0, 561.9, 239.3, 0, 0, 1};
    s.left.distortion = {-0.0377, 0.0116, 0.00044, -0.00009, 0};
    s.left.rmsPx = s.right.rmsPx = 0.051;
    s.left.sigma = s.right.sigma = {0.35, 0.34, 0.56, 0.37};
    s.translationMm = {-79.989, 0.004, -0.561};
    s.rmsStereoPx = 0.053;
    s.maxTiltDeg = 39.7;
    s.span = {10, 899};
    return s;
}

TEST(AProfile, ReadsBackExactlyWhatWasWritten) {
    const Profile written{area(), stereo()};
    const auto read = parseProfile(profileText(written), "p.toml");
    ASSERT_TRUE(read) << read.error();
    ASSERT_TRUE(read->area && read->stereo);
    EXPECT_EQ(read->area->pinholeLeft.fit.focalPxCm, 2298.4530498564577);
    EXPECT_EQ(read->area->pinholeLeft.residuals.rmsPct, 0.1188198529560597);
    EXPECT_EQ(read->area->cubicCentre.cubic.c, ranging::kThesisCubic.c);
    EXPECT_EQ(read->area->span.maxCm, 48.75);
    EXPECT_EQ(read->stereo->left.fx(), 562.05);
    EXPECT_EQ(read->stereo->translationMm, stereo().translationMm);
    EXPECT_EQ(read->stereo->left.distortion, stereo().left.distortion);
    EXPECT_EQ(profileText(*read), profileText(written));
}

TEST(AProfile, NamesTheLineOfAMissingKey) {
    std::string text = profileText({area(), std::nullopt});
    const auto at = text.find("focal_px_cm = 2298");
    text.erase(at, text.find('\n', at) - at + 1);
    const auto read = parseProfile(text, "p.toml");
    ASSERT_FALSE(read);
    EXPECT_NE(read.error().find("p.toml:"), std::string::npos) << read.error();
    EXPECT_NE(read.error().find("area.pinhole_left.focal_px_cm"), std::string::npos)
        << read.error();
}

// Found by tests/fuzz (profile): a missing image_size was a null dereference (SIGSEGV).
TEST(AProfile, NamesAMissingImageSizeOfEitherPart) {
    for (const auto& [part, key] :
         {std::pair{Profile{area(), std::nullopt}, "area.image_size"},
          std::pair{Profile{std::nullopt, stereo()}, "stereo.image_size"}}) {
        std::string text = profileText(part);
        const auto at = text.find("image_size = ");
        ASSERT_NE(at, std::string::npos);
        text.erase(at, text.find('\n', at) - at + 1);
        const auto read = parseProfile(text, "p.toml");
        ASSERT_FALSE(read) << key;
        EXPECT_NE(read.error().find(std::string(key) + ": missing"), std::string::npos)
            << read.error();
    }
}

// Found by the profile fuzzer: a count or board size beyond int was cast to int (undefined).
TEST(AProfile, RefusesACountOrBoardBeyondItsRangeNamingIt) {
    for (const auto& [from, to, key] :
         {std::tuple{"views = ", "views = 222711539941\n",
                     "stereo.views: 222711539941.0 is outside 1.0..1e+06"},
          std::tuple{"board = ", "board = [1e20, 6]\n", "stereo.board: expected two whole"}}) {
        std::string text = profileText({std::nullopt, stereo()});
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, text.find('\n', at) - at + 1, to);
        const auto read = parseProfile(text, "p.toml");
        ASSERT_FALSE(read) << key;
        EXPECT_NE(read.error().find(key), std::string::npos) << read.error();
    }
}

TEST(AProfile, RefusesAnUnknownKey) {
    const auto read = parseProfile(profileText({area(), std::nullopt}) + "colour = 3\n", "p.toml");
    ASSERT_FALSE(read);
    EXPECT_NE(read.error().find("colour"), std::string::npos) << read.error();
}

TEST(AProfile, RefusesPartsForDifferentFrameSizes) {
    ranging::StereoCalibration s = stereo();
    s.imageSize = {1280, 720};
    const auto read = parseProfile(profileText({area(), s}), "p.toml");
    ASSERT_FALSE(read);
    EXPECT_NE(read.error().find("different cameras"), std::string::npos) << read.error();
}

TEST(AProfile, RefusesAFileWithNeitherPart) {
    EXPECT_FALSE(parseProfile("# nothing\n", "p.toml"));
}

TEST(UpdatingAProfile, KeepsThePartItDoesNotReplace) {
    const test::TempDir dir;
    const auto path = dir / "p.toml";
    ASSERT_TRUE(updateProfile(path, area()));
    const auto both = updateProfile(path, stereo());
    ASSERT_TRUE(both) << both.error();
    EXPECT_TRUE(both->area);
    const auto read = readProfile(path);
    ASSERT_TRUE(read) << read.error();
    EXPECT_TRUE(read->area && read->stereo);
}

TEST(TheSettingsModel, IsTheProfilesWhenTheSettingsNameOne) {
    const test::TempDir dir;
    ASSERT_TRUE(updateProfile(dir / "p.toml", area()));
    const auto settings = parse("[ranging]\nprofile = 'p.toml'\n", (dir / "s.toml").string());
    ASSERT_TRUE(settings) << settings.error();
    const auto model = makeModel(*settings);
    ASSERT_TRUE(model) << model.error();
    EXPECT_EQ((*model)->name(), "fused");
    EXPECT_EQ((*model)->span().minCm, 26.25);
}

TEST(TheSettingsModel, IsAnErrorNamingAMissingProfile) {
    const test::TempDir dir;
    const auto settings = parse("[ranging]\nprofile = 'none.toml'\n", (dir / "s.toml").string());
    ASSERT_TRUE(settings) << settings.error();
    const auto model = makeModel(*settings);
    ASSERT_FALSE(model);
    EXPECT_NE(model.error().find("none.toml"), std::string::npos) << model.error();
}

// Issue 14, defect 7: the message of a missing profile carries the settings line.
TEST(TheSettingsModel, NamesTheSettingsLineOfAMissingProfile) {
    const test::TempDir dir;
    const auto path = dir.write("s.toml", "# settings\n[ranging]\nprofile = 'none.toml'\n");
    const auto settings = load(path);
    ASSERT_TRUE(settings) << settings.error();
    const auto model = makeModel(*settings);
    ASSERT_FALSE(model);
    EXPECT_EQ(model.error().rfind(path.string() + ":3: ranging.profile: ", 0), 0u) << model.error();
}

TEST(TheSettingsModel, IsTheThesisCubicWithoutAProfile) {
    const auto model = makeModel(Config{});
    ASSERT_TRUE(model) << model.error();
    EXPECT_EQ((*model)->name(), "thesis_cubic");
}

} // namespace
} // namespace rangefinder::config
