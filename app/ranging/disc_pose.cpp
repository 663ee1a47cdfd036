// SPDX-License-Identifier: Apache-2.0
// The circle pose from its image conic, and each camera's tilt correction of a pair.
#include "app/ranging/disc_pose.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

#include <opencv2/core.hpp>

#include "app/ranging/outline.h"

namespace rangefinder::ranging {
namespace {

// A camera's edge, undistorted, as a conic in normalized coordinates.
std::optional<cv::Matx33d> edgeConic(const vision::Blob& blob, const CameraIntrinsics& camera) {
    if (blob.edge.size() < 8)
        return std::nullopt;
    const std::vector<cv::Point2d> points = camera.normalize(blob.edge);
    return fitConic(points);
}

struct CameraPoses {
    std::array<DiscPose, 2> poses;
    double ellipseArea = 0;
};

std::optional<CameraPoses> cameraPoses(const vision::Blob& blob, const CameraIntrinsics& camera) {
    const auto conic = edgeConic(blob, camera);
    if (!conic)
        return std::nullopt;
    const auto poses = discPoses(*conic);
    const auto area = ellipseArea(*conic);
    if (!poses || !area)
        return std::nullopt;
    return CameraPoses{*poses, *area};
}

double angleDeg(const cv::Vec3d& normal, const cv::Vec3d& axis) {
    return std::acos(std::clamp(std::abs(normal.dot(axis)), 0.0, 1.0)) * 180 / std::numbers::pi;
}

// One pose's view: `normal` is the pose's normal in the left camera's frame.
TiltView viewOf(const DiscPose& pose, const cv::Vec3d& normal, double ellipseArea,
                const cv::Vec3d& axis) {
    const double faceOnRadius = 1 / pose.centre[2];
    return {angleDeg(normal, axis), faceOnRadius / std::sqrt(ellipseArea / std::numbers::pi),
            normal};
}

// One pose's view, its tilt taken to the camera's line of sight to the disc's centre.
TiltView sightView(const DiscPose& pose, double ellipseArea) {
    return viewOf(pose, pose.normal, ellipseArea, pose.centre / cv::norm(pose.centre));
}

TiltView meanOf(const TiltView& a, const TiltView& b) {
    const cv::Vec3d normal = a.normal + b.normal;
    return {0.5 * (a.tiltDeg + b.tiltDeg), 0.5 * (a.radiusScale + b.radiusScale),
            normal / cv::norm(normal)};
}

} // namespace

std::optional<double> ellipseArea(const cv::Matx33d& c) {
    const double det2 = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
    const double det3 = cv::determinant(c);
    // An ellipse: a definite 2x2 part; a real one: det3 of the opposite sign to its trace.
    if (!(det2 > 0) || !(det3 * (c(0, 0) + c(1, 1)) < 0))
        return std::nullopt;
    return std::numbers::pi * std::abs(det3) / std::pow(det2, 1.5);
}

std::optional<std::array<DiscPose, 2>> discPoses(const cv::Matx33d& conic) {
    if (!ellipseArea(conic))
        return std::nullopt; // also a hyperbola's matrix is a cone, but not one through a disc
    cv::Matx31d values;
    cv::Matx33d vectors; // rows, for descending values
    if (!cv::eigen(conic, values, vectors))
        return std::nullopt;
    // Two positive eigenvalues and one negative (the sign of C is free): l1 >= l2 > 0 > l3.
    double l1 = values(0), l2 = values(1), l3 = values(2);
    int first = 0, last = 2;
    if (l2 < 0) {
        std::tie(l1, l2, l3) = std::tuple(-values(2), -values(1), -values(0));
        std::swap(first, last);
    }
    if (!(l2 > 0) || !(l3 < 0))
        return std::nullopt;
    cv::Vec3d e1(vectors(first, 0), vectors(first, 1), vectors(first, 2));
    cv::Vec3d e3(vectors(last, 0), vectors(last, 1), vectors(last, 2));
    if (e3[2] < 0)
        e3 = -e3; // the cone's axis, into the scene
    // The plane n . X = h cuts the cone in a circle of radius 1 where C - l2 I factors into
    // planes: n = (+-a e1 + b e3) / N, and the circle lies on a sphere through the camera
    // centre whose centre is -(h N^2 / (2 l2)) m, m = (+-a e1 - b e3) / N.
    const double a = std::sqrt(l1 - l2), b = std::sqrt(l2 - l3), n2 = l1 - l3;
    const double h = l2 / std::sqrt(-l1 * l3);
    std::array<DiscPose, 2> poses;
    for (int i = 0; i < 2; ++i) {
        const double s = i == 0 ? 1 : -1;
        const cv::Vec3d n = (s * a * e1 + b * e3) / std::sqrt(n2);
        const cv::Vec3d m = (s * a * e1 - b * e3) / std::sqrt(n2);
        const cv::Vec3d sphere = -(h * n2 / (2 * l2)) * m;
        poses[i] = {sphere + (h - n.dot(sphere)) * n, n};
    }
    return poses;
}

std::optional<double> edgeArea(const vision::Blob& blob) {
    if (blob.edge.size() < 8)
        return std::nullopt;
    const std::vector<cv::Point2d> points(blob.edge.begin(), blob.edge.end());
    const auto conic = fitConic(points);
    return conic ? ellipseArea(*conic) : std::nullopt;
}

std::optional<double> PairTilt::tiltDeg() const {
    if (left && right)
        return 0.5 * (left->tiltDeg + right->tiltDeg);
    if (left || right)
        return (left ? left : right)->tiltDeg;
    return std::nullopt;
}

PairTilt pairTilt(const vision::Blob& left, const vision::Blob& right,
                  const StereoCalibration& rig) {
    const cv::Vec3d axis = rig.depthAxis();
    const cv::Matx33d toLeft = rig.rotation.t(); // a right-camera direction in the left frame
    const auto l = cameraPoses(left, rig.left);
    const auto r = cameraPoses(right, rig.right);
    PairTilt t;
    if (l && r) {
        double best = -1;
        for (const DiscPose& pl : l->poses)
            for (const DiscPose& pr : r->poses) {
                const cv::Vec3d nr = toLeft * pr.normal;
                if (const double agree = pl.normal.dot(nr); agree > best) {
                    best = agree;
                    t.left = viewOf(pl, pl.normal, l->ellipseArea, axis);
                    t.right = viewOf(pr, nr, r->ellipseArea, axis);
                }
            }
        return t;
    }
    // One camera alone: the angle to its line of sight, the same for both poses.
    if (l)
        t.left =
            meanOf(sightView(l->poses[0], l->ellipseArea), sightView(l->poses[1], l->ellipseArea));
    if (r)
        t.right =
            meanOf(sightView(r->poses[0], r->ellipseArea), sightView(r->poses[1], r->ellipseArea));
    return t;
}

} // namespace rangefinder::ranging
