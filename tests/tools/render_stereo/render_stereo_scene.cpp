// SPDX-License-Identifier: Apache-2.0
// render_stereo_scene: renders what two webcams on a stereo rig see of a red disc, to PNG/JPEG.
#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/ranging/rig.h"
#include "tests/tools/render_stereo/renderer.h"

namespace render = rangefinder::render;

namespace {

struct Options {
    std::string left, right;
    std::uint64_t seed = 1;
    double baselineMm = rangefinder::ranging::kDefaultRig.baselineMm;
    std::string leftCamera = "c270", rightCamera = "c270";
    std::vector<std::string> leftParams, rightParams;
    std::vector<double> leftRotation{0, 0, 0}, rightRotation{0, 0, 0};
    double targetCm = 0;
    std::vector<double> targetOffsetMm{0, 0};
    double targetDiameterMm = 82;
    std::vector<double> targetTiltDeg{0, 0};
    std::string targetColour = "ruby";
    bool noTarget = false;
    std::vector<std::string> objects;
    double light = 1.0;
    double lightKelvin = 0; // 0: the white the cameras are balanced for
    std::vector<double> lightGradient{0.12, -0.08};
    std::string paper = "paper";
    double backgroundMm = 1200;
    double jitterMm = 0, jitterDeg = 0, jitterLight = 0;
    int supersample = 8;
    bool supersampleAll = false;
    bool truth = false;
};

int fail(const std::string& message) {
    std::cerr << "render_stereo_scene: " << message << "\n";
    return 2;
}

std::string vec(const render::Vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%.3f,%.3f,%.3f]", v[0], v[1], v[2]);
    return buf;
}

// Where the camera's pinhole model puts a rig point, as JSON "[u,v]" (null behind it).
std::string projected(const render::CameraModel& camera, const render::Pose& pose,
                      const render::Vec3& point) {
    const render::Vec3 p = pose.rotation.t() * (point - pose.position);
    if (p[2] <= 0)
        return "null";
    const cv::Vec2d uv = camera.project(p[0] / p[2], p[1] / p[2]);
    char buf[64];
    std::snprintf(buf, sizeof buf, "[%.3f,%.3f]", uv[0], uv[1]);
    return buf;
}

int run(const Options& opt) {
    if (opt.left.empty() && opt.right.empty())
        return fail("nothing to render: give --left FILE, --right FILE or both");
    if (!opt.noTarget && !(opt.targetCm > 0))
        return fail("--target-cm Z is required (or --no-target)");
    if (opt.supersample < 4)
        return fail("--supersample must be at least 4");
    if (opt.lightKelvin != 0 && !(opt.lightKelvin >= 1667 && opt.lightKelvin <= 25000))
        return fail("--light-kelvin must be 1667-25000 K");

    render::StereoRig rig;
    rig.baselineMm = opt.baselineMm;
    auto camera = [](const std::string& preset, const std::vector<std::string>& params,
                     render::CameraModel& out) -> std::optional<std::string> {
        const auto c = render::cameraPreset(preset);
        if (!c)
            return "unknown camera '" + preset + "' (c270, usb5mp)";
        out = *c;
        for (const std::string& p : params)
            if (auto error = render::setCameraParameter(out, p))
                return error;
        return std::nullopt;
    };
    if (auto e = camera(opt.leftCamera, opt.leftParams, rig.left))
        return fail("left camera: " + *e);
    if (auto e = camera(opt.rightCamera, opt.rightParams, rig.right))
        return fail("right camera: " + *e);
    if (rig.left.width != rig.right.width || rig.left.height != rig.right.height)
        return fail("both cameras must have one frame size (the pipeline compares them)");
    rig.leftRotation =
        render::rotationDeg(opt.leftRotation[0], opt.leftRotation[1], opt.leftRotation[2]);
    rig.rightRotation =
        render::rotationDeg(opt.rightRotation[0], opt.rightRotation[1], opt.rightRotation[2]);

    // The jitter of a repeated capture: the target is put back a little differently and the
    // light flickers. Drawn from its own stream so the noise streams do not depend on it.
    render::Prng jitter(render::deriveSeed(opt.seed, 0));
    const double dx = opt.jitterMm * jitter.normal(), dy = opt.jitterMm * jitter.normal();
    const double dz = opt.jitterMm * jitter.normal();
    const double dyaw = opt.jitterDeg * jitter.normal(), dpitch = opt.jitterDeg * jitter.normal();
    const double lightScale = 1 + opt.jitterLight * jitter.normal();

    render::Scene scene;
    scene.light.level = opt.light * lightScale;
    scene.light.gradientPerM = {opt.lightGradient[0], opt.lightGradient[1]};
    if (opt.lightKelvin > 0)
        scene.light.colour = render::lampColour(opt.lightKelvin);
    const auto paper = render::srgbColour(opt.paper);
    if (!paper)
        return fail("unknown --paper colour '" + opt.paper + "'");
    scene.background = render::paperBackground(opt.backgroundMm, render::linearFromSrgb(*paper));
    render::Vec3 target(0, 0, 0);
    if (!opt.noTarget) {
        const auto colour = render::srgbColour(opt.targetColour);
        if (!colour)
            return fail("unknown --target-colour '" + opt.targetColour + "'");
        target = {opt.targetOffsetMm[0] + dx, opt.targetOffsetMm[1] + dy, opt.targetCm * 10 + dz};
        scene.objects.push_back({"target",
                                 {target, render::rotationDeg(opt.targetTiltDeg[0] + dyaw,
                                                              opt.targetTiltDeg[1] + dpitch, 0)},
                                 std::make_shared<render::Disc>(opt.targetDiameterMm,
                                                                render::linearFromSrgb(*colour))});
    }
    for (const std::string& spec : opt.objects) {
        auto object = render::parseObject(spec);
        if (!object)
            return fail(object.error());
        scene.objects.push_back(std::move(*object));
    }

    const render::RenderOptions ro{opt.supersample, opt.supersampleAll};
    auto renderOne = [&](const std::string& path, const render::CameraModel& cam,
                         const render::Pose& pose, std::uint64_t stream) -> int {
        if (path.empty())
            return 0;
        render::Prng noise(render::deriveSeed(opt.seed, stream));
        const cv::Mat frame =
            render::expose(render::renderRadiance(scene, cam, pose, ro), cam, noise);
        if (auto error = render::writeFrame(path, frame, cam.jpegQuality))
            return fail(*error);
        return 0;
    };
    if (int rc = renderOne(opt.left, rig.left, rig.leftPose(), 1))
        return rc;
    if (int rc = renderOne(opt.right, rig.right, rig.rightPose(), 2))
        return rc;
    if (opt.truth) {
        std::cout << "{\"seed\":" << opt.seed;
        if (!opt.noTarget)
            std::cout << ",\"target_mm\":" << vec(target)
                      << ",\"left_px\":" << projected(rig.left, rig.leftPose(), target)
                      << ",\"right_px\":" << projected(rig.right, rig.rightPose(), target);
        std::cout << ",\"light\":" << scene.light.level << "}\n";
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Options opt;
    CLI::App app{"Renders a stereo pair of a red disc (or other flat objects) as two webcams "
                 "would see it, deterministically for a seed"};
    app.add_option("--left", opt.left, "Left camera image to write (.png or .jpg)");
    app.add_option("--right", opt.right, "Right camera image to write (.png or .jpg)");
    app.add_option("--seed", opt.seed, "Seed of the sensor noise and the jitter")
        ->capture_default_str();
    auto* rigGroup = app.add_option_group("Rig");
    rigGroup->add_option("--baseline-mm", opt.baselineMm, "Camera centre to camera centre")
        ->capture_default_str();
    rigGroup->add_option("--left-camera", opt.leftCamera, "Preset: c270 or usb5mp")
        ->capture_default_str();
    rigGroup->add_option("--right-camera", opt.rightCamera, "Preset: c270 or usb5mp")
        ->capture_default_str();
    rigGroup->add_option("--left-param", opt.leftParams,
                         "Override a left camera parameter, key=value (fx fy cx cy k1 k2 k3 p1 "
                         "p2 blur gain=R/G/B exposure vignette read_noise shot_noise jpeg)");
    rigGroup->add_option("--right-param", opt.rightParams, "Override a right camera parameter");
    rigGroup
        ->add_option("--left-rotation-deg", opt.leftRotation,
                     "Left camera's mounting error: yaw,pitch,roll")
        ->delimiter(',')
        ->expected(3);
    rigGroup
        ->add_option("--right-rotation-deg", opt.rightRotation,
                     "Right camera's mounting error: yaw,pitch,roll")
        ->delimiter(',')
        ->expected(3);
    auto* targetGroup = app.add_option_group("Target");
    targetGroup->add_option("--target-cm", opt.targetCm,
                            "Distance of the disc along the optical axes, camera centres to disc");
    targetGroup
        ->add_option("--target-offset-mm", opt.targetOffsetMm,
                     "Disc centre from the rig's centre line: x,y (y down)")
        ->delimiter(',')
        ->expected(2);
    targetGroup->add_option("--target-diameter-mm", opt.targetDiameterMm, "Disc diameter")
        ->capture_default_str();
    targetGroup->add_option("--target-tilt-deg", opt.targetTiltDeg, "Disc yaw,pitch")
        ->delimiter(',')
        ->expected(2);
    targetGroup->add_option("--target-colour", opt.targetColour, "ruby (RAL 3003), R/G/B, ...")
        ->capture_default_str();
    targetGroup->add_flag("--no-target", opt.noTarget, "Leave the disc out");
    auto* sceneGroup = app.add_option_group("Scene");
    sceneGroup->add_option("--object", opt.objects,
                           "Another flat object: disc:x=,y=,z=,d=,colour= or "
                           "rect:x=,y=,z=,w=,h=,yaw=,pitch=,roll=,colour= or "
                           "chess:cols=,rows=,square=,margin=,x=,y=,z=,yaw=,pitch=,roll= "
                           "(mm, deg; cols x rows inner corners)");
    sceneGroup->add_option("--light", opt.light, "Light level (1 = daylight office; 0.4 = dim)")
        ->capture_default_str();
    sceneGroup->add_option("--light-kelvin", opt.lightKelvin,
                           "The lamp's colour temperature, 1667-25000 K; the cameras stay balanced "
                           "for 5000 K (default: that white)");
    sceneGroup
        ->add_option("--light-gradient", opt.lightGradient,
                     "Relative change of the light per metre: x,y")
        ->delimiter(',')
        ->expected(2);
    sceneGroup->add_option("--paper", opt.paper, "Background colour")->capture_default_str();
    sceneGroup->add_option("--background-mm", opt.backgroundMm, "Depth of the background sheet")
        ->capture_default_str();
    auto* jitterGroup = app.add_option_group("Jitter (per seed)");
    jitterGroup->add_option("--jitter-mm", opt.jitterMm, "Sigma of the disc position, each axis");
    jitterGroup->add_option("--jitter-deg", opt.jitterDeg, "Sigma of the disc tilt");
    jitterGroup->add_option("--jitter-light", opt.jitterLight, "Relative sigma of the light");
    app.add_option("--supersample", opt.supersample, "N x N samples in an edge pixel (>= 4)")
        ->capture_default_str();
    app.add_flag("--supersample-all", opt.supersampleAll, "Supersample every pixel (slow)");
    app.add_flag("--truth", opt.truth,
                 "Print the target's position and its projected centres as JSON");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }
    try {
        return run(opt);
    } catch (const std::exception& e) {
        return fail(e.what());
    }
}
