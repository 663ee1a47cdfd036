// SPDX-License-Identifier: Apache-2.0
// The world the renderer draws: flat objects with a pose and a pattern, paper, and light.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/matx.hpp>
#include <tl/expected.hpp>

#include "tests/tools/render_stereo/camera_model.h"

namespace rangefinder::render {

// Rig coordinates, in millimetres: origin midway between the two camera centres, X to the
// right, Y down, Z forward along the (nominal) optical axes, as OpenCV's camera frame.
using Vec3 = cv::Vec3d;
using Mat3 = cv::Matx33d;

// Rotation from yaw (about Y), pitch (about X) and roll (about Z), in degrees, applied roll
// first: R = Ry(yaw) * Rx(pitch) * Rz(roll).
Mat3 rotationDeg(double yawDeg, double pitchDeg, double rollDeg);

struct Pose {
    Vec3 position{0, 0, 0};      // of the object's centre (or the camera's centre)
    Mat3 rotation = Mat3::eye(); // local -> rig; a flat object's local Z is its normal
};

// What lies on a flat object at local plane coordinates (u, v) in mm (u along local X, v along
// local Y). `region` names the patch of uniform colour the point is in; two points with the
// same region and object have the same albedo, which lets the renderer skip supersampling
// inside a patch. A pattern (a chessboard, say) is just a shape with many regions.
struct Surface {
    int region = 0;
    Rgb albedo; // linear RGB reflectance
};

class Shape {
public:
    virtual ~Shape() = default;
    virtual std::optional<Surface> at(double u, double v) const = 0; // nullopt: not on it
};

class Disc final : public Shape {
public:
    Disc(double diameterMm, Rgb albedo) : radius_(diameterMm / 2), albedo_(albedo) {}
    std::optional<Surface> at(double u, double v) const override;

private:
    double radius_;
    Rgb albedo_;
};

class Rectangle final : public Shape {
public:
    Rectangle(double widthMm, double heightMm, Rgb albedo)
        : halfW_(widthMm / 2), halfH_(heightMm / 2), albedo_(albedo) {}
    std::optional<Surface> at(double u, double v) const override;

private:
    double halfW_, halfH_;
    Rgb albedo_;
};

// A printed calibration chessboard: (cols + 1) x (rows + 1) squares of `squareMm` with
// cols x rows inner corners (OpenCV's pattern size), the top-left square dark, on a light
// sheet with a margin of `marginMm` around the squares. Each square is its own region, so the
// renderer supersamples every square edge. Local (0, 0) is the centre of the squares.
class Chessboard final : public Shape {
public:
    Chessboard(int cols, int rows, double squareMm, double marginMm, Rgb dark, Rgb light);
    std::optional<Surface> at(double u, double v) const override;

    // Local plane coordinates (mm) of inner corner (c, r), c < cols, r < rows, in OpenCV's
    // order: row by row from the top-left.
    cv::Vec2d innerCorner(int c, int r) const;

private:
    int cols_, rows_;
    double square_, margin_;
    Rgb dark_, light_;
};

// An unbounded plane of one colour (the paper behind everything).
class Fill final : public Shape {
public:
    explicit Fill(Rgb albedo) : albedo_(albedo) {}
    std::optional<Surface> at(double, double) const override { return Surface{0, albedo_}; }

private:
    Rgb albedo_;
};

struct SceneObject {
    std::string label; // "target", "orange", ... for messages and the ground truth
    Pose pose;
    std::shared_ptr<const Shape> shape;
};

// Irradiance at a rig point P (mm): level * (1 + gradient . (P.x, P.y) / 1000), times the
// cosine between the surface normal and the light, which shines along +Z from behind the rig.
// `colour` multiplies each reflectance: the lamp's white relative to the one the cameras are
// balanced for (lampColour), (1, 1, 1) under that light.
struct Lighting {
    double level = 1.0;
    cv::Vec2d gradientPerM{0.12, -0.08};
    Rgb colour{1, 1, 1};

    double irradiance(const Vec3& point, const Vec3& normal) const;
};

struct Scene {
    std::vector<SceneObject> objects; // the nearest hit along a ray wins
    SceneObject background;           // hit when nothing else is
    Lighting light;
};

// The stereo rig: two cameras `baselineMm` apart on the X axis, each with its own model and a
// small rotation error (camera -> rig) around its nominally parallel axis.
struct StereoRig {
    double baselineMm = 80;
    CameraModel left, right;
    Mat3 leftRotation = Mat3::eye(), rightRotation = Mat3::eye();

    Pose leftPose() const { return {{-baselineMm / 2, 0, 0}, leftRotation}; }
    Pose rightPose() const { return {{baselineMm / 2, 0, 0}, rightRotation}; }
};

// The white balance of the cameras' ISP: the colour temperature they are calibrated for (a
// daylight office), so a lamp of another temperature tints the scene.
constexpr double kBalancedKelvin = 5000;
// A black body's light at `kelvin` (1667-25000 K, the Planckian locus of Kim et al. 2002,
// CIE 1931 xy to linear sRGB) divided channel by channel by that of `balancedKelvin`, scaled
// to a luminance (Rec. 709 Y) of 1: what a white paper looks like to the balanced camera.
Rgb lampColour(double kelvin, double balancedKelvin = kBalancedKelvin);

// Named colours, as sRGB 0..255: "ruby" (RAL 3003, 134/26/34), "paper" (off-white),
// "orange" (RAL 2000), "black", "white", or "R/G/B".
std::optional<cv::Vec3d> srgbColour(std::string_view name);
Rgb linearFromSrgb(const cv::Vec3d& srgb255);

// A background sheet of paper facing the rig at depth zMm.
SceneObject paperBackground(double zMm, Rgb albedo);

// One object from a spec "kind:key=value,...": kinds disc (d), rect (w, h) and chess (cols,
// rows: inner corners; square, margin: mm; dark and light colours); keys x y z (mm, rig
// frame), yaw pitch roll (deg), colour. An error message when the spec is bad.
tl::expected<SceneObject, std::string> parseObject(std::string_view spec);

} // namespace rangefinder::render
