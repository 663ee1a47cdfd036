// SPDX-License-Identifier: Apache-2.0
// Triangulating the target's centre from both undistorted views.
#include "app/ranging/stereo_model.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>

#include "app/ranging/disc_pose.h"
#include "app/ranging/outline.h"

namespace rangefinder::ranging {
namespace {

// The hull's centre's own scatter is not estimated: this is about what a few hundred
// sub-pixel edge points give on the rendered frames.
constexpr double kPolygonCentreSigmaPx = 0.05;

} // namespace

std::optional<CentreView> centreView(const vision::Blob& blob, const CameraIntrinsics& camera,
                                     const cv::Vec3d& normal) {
    const double f = camera.fx();
    if (blob.edge.size() < 8)
        return CentreView{camera.normalize(blob.centroid), 0.5};
    std::vector<cv::Point2d> points = camera.normalize(blob.edge);
    for (auto& p : points)
        p *= f; // pixel units, for the moments' and the fit's scale
    CentreView view;
    if (blob.round) {
        const auto circle = fitCircle(points);
        const auto conic = fitConic(points);
        if (!circle || !conic)
            return std::nullopt;
        // The vanishing line n . (x, y, 1) = 0 of normalized coordinates, in pixel units.
        const auto centre = projectedCentre(*conic, {normal[0], normal[1], f * normal[2]});
        view.centre = centre ? *centre : circle->centre;
        // Each point's radial scatter, spread over the fit.
        view.sigmaPx = circle->rmsResidual * std::sqrt(2.0 / static_cast<double>(points.size()));
    } else {
        // The area centroid of the edge points' convex hull, not of the paper's polygon: a
        // corner the merge leaves cut off in one view (a fifth vertex on a thin board) moves
        // the polygon's centroid by up to a pixel, 15 % of the distance at 5 m.
        const std::vector<cv::Point2d> polygon = convexHull(points);
        if (polygon.size() < 3)
            return std::nullopt;
        view.centre = polygonCentroid(polygon);
        view.sigmaPx = kPolygonCentreSigmaPx;
    }
    view.centre *= 1 / f;
    return view;
}

StereoModel::StereoModel(StereoCalibration calibration)
    : calibration_(std::move(calibration)), depthAxis_(calibration_.depthAxis()) {}

std::optional<std::string> StereoModel::frameSizeError(cv::Size size) const {
    if (size == calibration_.imageSize)
        return std::nullopt;
    return "the stereo calibration is for " + std::to_string(calibration_.imageSize.width) + "x" +
           std::to_string(calibration_.imageSize.height) + " frames, these are " +
           std::to_string(size.width) + "x" + std::to_string(size.height);
}

Estimate StereoModel::estimate(const vision::Blob& left, const vision::Blob& right) const {
    return estimateWithTilt(
        left, right, left.round && right.round ? pairTilt(left, right, calibration_) : PairTilt{});
}

Estimate StereoModel::estimateWithTilt(const vision::Blob& left, const vision::Blob& right,
                                       const PairTilt& tilt) const {
    Estimate e;
    // The disc's plane: its normal from the cameras' edges (disc_pose.h), else facing the rig.
    const cv::Vec3d normal = tilt.left    ? tilt.left->normal
                             : tilt.right ? tilt.right->normal
                                          : depthAxis_;
    const auto l = centreView(left, calibration_.left, normal);
    const auto r = centreView(right, calibration_.right, calibration_.rotation * normal);
    if (!l || !r)
        return e;
    const cv::Matx34d p1 = cv::Matx34d::eye();
    cv::Matx34d p2;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
            p2(i, j) = calibration_.rotation(i, j);
        p2(i, 3) = calibration_.translationMm[i];
    }
    cv::Mat xl = (cv::Mat_<double>(2, 1) << l->centre.x, l->centre.y);
    cv::Mat xr = (cv::Mat_<double>(2, 1) << r->centre.x, r->centre.y);
    cv::Mat x;
    cv::triangulatePoints(p1, p2, xl, xr, x);
    const double w = x.at<double>(3);
    if (!(std::abs(w) > 0))
        return e;
    const cv::Vec3d point(x.at<double>(0) / w, x.at<double>(1) / w, x.at<double>(2) / w);
    const double depthMm = point.dot(depthAxis_);
    if (!(depthMm > 0))
        return e; // behind the rig: the two centres do not belong to one target
    const double z = depthMm / 10;

    // Disparity error (normalized units) from both centres and from the rig's calibration;
    // scale error from the focal lengths. The principal points' own uncertainties (half a pixel)
    // do not count: stereoCalibrate turns the cameras to make up for them, and what it leaves
    // in the disparity is what its reprojection error says, once per view it averaged.
    const CameraIntrinsics& cl = calibration_.left;
    const CameraIntrinsics& cr = calibration_.right;
    const double rig = calibration_.rmsStereoPx / std::sqrt(std::max(1, calibration_.views));
    const double disparitySigma = std::hypot(std::hypot(l->sigmaPx / cl.fx(), r->sigmaPx / cr.fx()),
                                             rig * 2 / (cl.fx() + cr.fx()));
    const double scaleSigma = 0.5 * (cl.sigma[0] / cl.fx() + cr.sigma[0] / cr.fx());
    const double baselineCm = calibration_.baselineMm() / 10;
    const double sigma = std::hypot(z * z / baselineCm * disparitySigma, z * scaleSigma);
    // The model term: the disparity's quantisation, what the sub-pixel centres resolve.
    const double quantum = kDisparityQuantumPx * 2 / (cl.fx() + cr.fx());
    return Estimate::single("stereo", z, sigma / z, calibration_.span, z / baselineCm * quantum);
}

} // namespace rangefinder::ranging
