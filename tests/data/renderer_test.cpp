// SPDX-License-Identifier: Apache-2.0
// The stereo scene renderer: reproducible to the byte, exact in its geometry, and the source
// of the committed frames.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/data/data_support.h"
#include "tests/tools/render_stereo/renderer.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::datatest {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

std::string shellQuoted(const std::string& s) {
    std::string q = "'";
    for (const char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs render_stereo_scene with the arguments; its exit code.
int render(const std::vector<std::string>& args) {
    std::string command = shellQuoted(RENDER_STEREO_SCENE);
    for (const std::string& a : args)
        command += " " + shellQuoted(a);
    command += " 2>/dev/null";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool samePixels(const fs::path& a, const fs::path& b) {
    const cv::Mat x = cv::imread(a.string(), cv::IMREAD_UNCHANGED);
    const cv::Mat y = cv::imread(b.string(), cv::IMREAD_UNCHANGED);
    return !x.empty() && x.size() == y.size() && x.type() == y.type() &&
           cv::norm(x, y, cv::NORM_INF) == 0;
}

const std::vector<std::string> kScene{
    "--target-cm",   "31.5",  "--jitter-mm", "0.5",
    "--jitter-deg",  "0.5",   "--object",    "rect:x=-90,y=60,z=400,w=40,h=40,colour=orange",
    "--left-camera", "usb5mp"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

TEST(TheStereoRenderer, WritesTheSameBytesForTheSameCommandAndSeed) {
    TempDir dir;
    for (const char* ext : {".png", ".jpg"}) {
        SCOPED_TRACE(ext);
        const fs::path l1 = dir / (std::string("a_left") + ext),
                       r1 = dir / (std::string("a_right") + ext);
        const fs::path l2 = dir / (std::string("b_left") + ext),
                       r2 = dir / (std::string("b_right") + ext);
        ASSERT_EQ(render(with(kScene, {"--seed", "42", "--left", l1, "--right", r1})), 0);
        ASSERT_EQ(render(with(kScene, {"--seed", "42", "--left", l2, "--right", r2})), 0);
        EXPECT_FALSE(bytesOf(l1).empty());
        EXPECT_EQ(bytesOf(l1), bytesOf(l2));
        EXPECT_EQ(bytesOf(r1), bytesOf(r2));
    }
}

TEST(TheStereoRenderer, WritesOtherNoiseForAnotherSeed) {
    TempDir dir;
    ASSERT_EQ(render(with(kScene, {"--seed", "42", "--left", dir / "a.png"})), 0);
    ASSERT_EQ(render(with(kScene, {"--seed", "43", "--left", dir / "b.png"})), 0);
    // Both written, or "other pixels" would hold of a missing second file.
    ASSERT_FALSE(cv::imread((dir / "a.png").string()).empty());
    ASSERT_FALSE(cv::imread((dir / "b.png").string()).empty());
    EXPECT_FALSE(samePixels(dir / "a.png", dir / "b.png"));
}

TEST(TheStereoRenderer, RendersAViewAloneAsItRendersItInAPair) {
    TempDir dir;
    ASSERT_EQ(
        render(with(kScene, {"--seed", "7", "--left", dir / "l.png", "--right", dir / "r.png"})),
        0);
    ASSERT_EQ(render(with(kScene, {"--seed", "7", "--right", dir / "r_alone.png"})), 0);
    EXPECT_TRUE(samePixels(dir / "r.png", dir / "r_alone.png"));
}

TEST(TheStereoRenderer, RegeneratesTheCommittedSamplePair) {
    // The command in tests/data/sample/README.md.
    TempDir dir;
    ASSERT_EQ(render({"--left", dir / "left.png", "--right", dir / "right.png", "--target-cm", "35",
                      "--seed", "1"}),
              0);
    EXPECT_TRUE(samePixels(dir / "left.png", dataDir("sample") / "left.png"));
    EXPECT_TRUE(samePixels(dir / "right.png", dataDir("sample") / "right.png"));
}

TEST(TheStereoRenderer, RegeneratesACommittedJpegPair) {
    // The first row of tests/data/exp3 (see its README): a usb5mp and a c270, JPEG.
    TempDir dir;
    ASSERT_EQ(render({"--left", dir / "l.jpg", "--right", dir / "r.jpg", "--target-cm", "25.0",
                      "--seed", "3000", "--left-camera", "usb5mp", "--right-camera", "c270",
                      "--jitter-mm", "0.5", "--jitter-deg", "0.5", "--jitter-light", "0.02"}),
              0);
    EXPECT_TRUE(samePixels(dir / "l.jpg", dataDir("exp3") / "25.0cm_01_left.jpg"));
    EXPECT_TRUE(samePixels(dir / "r.jpg", dataDir("exp3") / "25.0cm_01_right.jpg"));
}

TEST(TheStereoRenderer, RefusesABadCommandWithExitTwo) {
    TempDir dir;
    EXPECT_EQ(render({"--left", dir / "l.png", "--target-cm", "35", "--left-camera", "nokia"}), 2);
    EXPECT_EQ(render({"--left", dir / "l.png"}), 2); // no distance and no --no-target
    EXPECT_EQ(render({"--left", dir / "l.bmp", "--target-cm", "35"}), 2);
    EXPECT_EQ(render({"--left", dir / "l.png", "--target-cm", "35", "--object", "star:z=300"}), 2);
    EXPECT_FALSE(fs::exists(dir / "l.png"));
}

// A distortion-free camera, small enough to supersample every pixel quickly.
render::CameraModel idealCamera() {
    render::CameraModel c;
    c.width = 320;
    c.height = 240;
    c.fx = c.fy = 281;
    c.cx = 159.5;
    c.cy = 119.5;
    return c;
}

render::Scene discScene(const render::Vec3& centre, double diameterMm) {
    render::Scene scene;
    scene.background = render::paperBackground(1200, render::linearFromSrgb({236, 233, 222}));
    scene.objects.push_back(
        {"target",
         {centre, render::Mat3::eye()},
         std::make_shared<render::Disc>(diameterMm, render::linearFromSrgb({134, 26, 34}))});
    return scene;
}

TEST(TheStereoRenderer, CoversExactlyTheProjectedAreaOfAnOffAxisDisc) {
    // A disc parallel to the image plane images as a circle of radius f R / Z wherever it is.
    const render::CameraModel camera = idealCamera();
    const render::Vec3 centre(-30, 20, 300);
    const cv::Mat coverage =
        render::renderCoverage(discScene(centre, 82), camera, render::Pose{}, "target", 16);
    const double radiusPx = camera.fx * 41 / 300;
    EXPECT_NEAR(cv::sum(coverage)[0], std::numbers::pi * radiusPx * radiusPx,
                std::numbers::pi * radiusPx * radiusPx * 5e-4);
    const cv::Moments m = cv::moments(coverage);
    EXPECT_NEAR(m.m10 / m.m00, camera.cx + camera.fx * -30 / 300, 0.01);
    EXPECT_NEAR(m.m01 / m.m00, camera.cy + camera.fy * 20 / 300, 0.01);
}

TEST(TheStereoRenderer, SupersamplesEdgesAsIfItSupersampledEverything) {
    const render::CameraModel camera = idealCamera();
    const render::Scene scene = discScene({10, -5, 350}, 82);
    const cv::Mat fast = render::renderRadiance(scene, camera, render::Pose{}, {8, false});
    const cv::Mat full = render::renderRadiance(scene, camera, render::Pose{}, {8, true});
    // Inside a patch only the smooth light varies, which the pixel centre stands for.
    EXPECT_LT(cv::norm(fast, full, cv::NORM_INF), 1e-5);
}

TEST(TheStereoRenderer, ShowsTheRubyRedOfRal3003WhenFullyLit) {
    render::CameraModel camera = idealCamera();
    camera.vignette = 0;
    camera.readNoiseDn = camera.shotNoiseDn = 0;
    render::Scene scene = discScene({0, 0, 300}, 82);
    scene.light.gradientPerM = {0, 0};
    render::Prng noise(1);
    const cv::Mat bgr =
        render::expose(render::renderRadiance(scene, camera, render::Pose{}), camera, noise);
    EXPECT_EQ(bgr.at<cv::Vec3b>(120, 160), cv::Vec3b(34, 26, 134));
}

// The paper behind the disc at the centre of the ideal camera under `scene`'s light, as sRGB.
cv::Vec3b paperUnder(render::Scene scene) {
    render::CameraModel camera = idealCamera();
    camera.vignette = 0;
    camera.readNoiseDn = camera.shotNoiseDn = 0;
    scene.objects.clear();
    scene.light.gradientPerM = {0, 0};
    render::Prng noise(1);
    const cv::Mat bgr =
        render::expose(render::renderRadiance(scene, camera, render::Pose{}), camera, noise);
    const cv::Vec3b p = bgr.at<cv::Vec3b>(120, 160);
    return {p[2], p[1], p[0]};
}

TEST(TheStereoRenderer, TintsTheSceneByTheLampsColourTemperature) {
    // The cameras are balanced for 5000 K: under it the paper keeps its colour exactly.
    const render::Rgb balanced = render::lampColour(render::kBalancedKelvin);
    EXPECT_NEAR(cv::norm(balanced - render::Rgb(1, 1, 1)), 0.0, 1e-12);
    render::Scene scene = discScene({0, 0, 300}, 82);
    EXPECT_EQ(paperUnder(scene), cv::Vec3b(236, 233, 222));
    // A warm lamp: red above green above blue; a cold one: blue above green above red.
    scene.light.colour = render::lampColour(2700);
    const cv::Vec3b warm = paperUnder(scene);
    EXPECT_GT(warm[0], warm[1] + 20);
    EXPECT_GT(warm[1], warm[2] + 40);
    scene.light.colour = render::lampColour(6500);
    const cv::Vec3b cold = paperUnder(scene);
    EXPECT_GT(cold[2], cold[1] + 5);
    EXPECT_GT(cold[1], cold[0] + 5);
    // The colour changes the hue, not the brightness: luminance 1.
    for (const double k : {2700.0, 4000.0, 6500.0}) {
        const render::Rgb c = render::lampColour(k);
        EXPECT_NEAR(0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2], 1.0, 1e-12) << k;
    }
}

TEST(TheStereoRenderer, ClipsTheSensorAtTwiceTheExposure) {
    render::Scene scene = discScene({0, 0, 300}, 82);
    scene.light.level = 2.0;
    EXPECT_EQ(paperUnder(scene), cv::Vec3b(255, 255, 255));
    scene.light.level = 0.4;
    const cv::Vec3b dim = paperUnder(scene);
    EXPECT_LT(dim[0], 170);
    EXPECT_GT(dim[0], 150); // 236 in linear light times 0.4, encoded again
}

TEST(TheStereoRenderer, RefusesALampColourOutsideThePlanckianFit) {
    TempDir dir;
    EXPECT_EQ(render({"--left", dir / "l.png", "--target-cm", "35", "--light-kelvin", "1000"}), 2);
    EXPECT_FALSE(fs::exists(dir / "l.png"));
}

} // namespace
} // namespace rangefinder::datatest
