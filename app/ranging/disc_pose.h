// SPDX-License-Identifier: Apache-2.0
// A disc's pose from the ellipse its edge images to, and what its tilt does to its image.
#pragma once

#include <array>
#include <optional>

#include <opencv2/core/matx.hpp>

#include "app/ranging/stereo_calibration.h"
#include "app/vision/target.h"

namespace rangefinder::ranging {

// `[ranging] max_tilt_deg`'s default and range: a disc turned further is not measured `ok`
// (status too_tilted). At 60 degrees the disc images at half its face-on width.
inline constexpr double kDefaultMaxTiltDeg = 60;
inline constexpr double kMaxTiltDegLimit = 80;

// A disc of radius 1 in a camera's frame: its centre and unit normal (away from the camera).
struct DiscPose {
    cv::Vec3d centre;
    cv::Vec3d normal;
};

// The two poses of a disc of radius 1 whose edge images to `conic` (normalized image
// coordinates, (x, y, 1) C (x, y, 1)^T = 0): the cone through the edge, C itself, cut by a
// plane in a circle (docs/method.md 6b). The two differ in the normal and a little in the
// centre; the image alone cannot tell them apart. nullopt unless the conic is a real ellipse.
std::optional<std::array<DiscPose, 2>> discPoses(const cv::Matx33d& conic);

// The area of the ellipse of `conic`; nullopt unless it is a real ellipse.
std::optional<double> ellipseArea(const cv::Matx33d& conic);

// The area (px^2) of the ellipse fitted to a blob's sub-pixel edge as the camera saw it (not
// undistorted): what the edge pinhole fit reads. nullopt without an edge or an ellipse.
std::optional<double> edgeArea(const vision::Blob& blob);

// What the disc's tilt does to one camera's image of it.
struct TiltView {
    double tiltDeg = 0; // between the disc's normal and the rig's depth axis
    // The radius the disc would image with, facing the rig at the same place, over the
    // ellipse's equivalent radius sqrt(a b): 1 for a disc facing the rig.
    double radiusScale = 1;
    cv::Vec3d normal{0, 0, 1}; // the disc's normal in the left camera's frame
};

// Each camera's view of the disc of one pair, from its undistorted sub-pixel edge: of the two
// poses each camera allows, the pair whose normals (in the left camera's frame) agree best;
// with one camera's edge only, the tilt to its line of sight (both poses have it). nullopt for a
// camera without an edge (or an edge that is no ellipse).
struct PairTilt {
    std::optional<TiltView> left, right;

    // The mean of the cameras' tilts, nullopt without any.
    std::optional<double> tiltDeg() const;
};
PairTilt pairTilt(const vision::Blob& left, const vision::Blob& right,
                  const StereoCalibration& rig);

} // namespace rangefinder::ranging
