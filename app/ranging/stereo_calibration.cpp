// SPDX-License-Identifier: Apache-2.0
// Per-camera and stereo calibration from chessboard corners, with the checks that make a
// calibration set good enough.
#include "app/ranging/stereo_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <opencv2/calib3d.hpp>

namespace rangefinder::ranging {
namespace {

std::string fixed(double x, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    return buf;
}

struct CameraFit {
    CameraIntrinsics intrinsics;
    std::vector<cv::Vec3d> rvecs;
};

CameraFit calibrateOne(const std::vector<std::vector<cv::Point3f>>& board,
                       const std::vector<std::vector<cv::Point2f>>& corners, cv::Size imageSize) {
    cv::Mat k, dist, stdIntrinsics, stdExtrinsics, perView;
    std::vector<cv::Mat> rvecs, tvecs;
    // k3 stays 0: a webcam's lens is described by k1, k2, p1, p2, and a free k3 over-fits.
    const double rms = cv::calibrateCamera(board, corners, imageSize, k, dist, rvecs, tvecs,
                                           stdIntrinsics, stdExtrinsics, perView, cv::CALIB_FIX_K3);
    CameraFit fit;
    fit.intrinsics.matrix = cv::Matx33d(k);
    for (int i = 0; i < 5; ++i)
        fit.intrinsics.distortion[i] = dist.at<double>(i);
    fit.intrinsics.rmsPx = rms;
    for (int i = 0; i < 4; ++i)
        fit.intrinsics.sigma[i] = stdIntrinsics.at<double>(i);
    for (const cv::Mat& r : rvecs)
        fit.rvecs.emplace_back(r);
    return fit;
}

} // namespace

cv::Vec3d StereoCalibration::depthAxis() const {
    // The right camera's centre and optical axis in the left camera's frame.
    const cv::Vec3d baseline = -(rotation.t() * translationMm);
    const cv::Vec3d rightAxis = rotation.t() * cv::Vec3d(0, 0, 1);
    const cv::Vec3d e1 = baseline / cv::norm(baseline);
    cv::Vec3d axis = cv::Vec3d(0, 0, 1) + rightAxis;
    axis -= axis.dot(e1) * e1;
    return axis / cv::norm(axis);
}

std::vector<cv::Point2d> CameraIntrinsics::normalize(std::span<const cv::Point2f> pixels) const {
    std::vector<cv::Point2d> out;
    if (pixels.empty())
        return out;
    std::vector<cv::Point2d> in(pixels.begin(), pixels.end());
    cv::undistortPoints(
        in, out, matrix, distortion, cv::noArray(), cv::noArray(),
        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
    return out;
}

cv::Point2d CameraIntrinsics::normalize(cv::Point2d pixel) const {
    const cv::Point2f p(static_cast<float>(pixel.x), static_cast<float>(pixel.y));
    return normalize(std::span<const cv::Point2f>(&p, 1)).front();
}

tl::expected<StereoCalibration, std::string> calibrateStereo(std::span<const BoardView> views,
                                                             cv::Size pattern, double squareMm,
                                                             cv::Size imageSize) {
    if (static_cast<int>(views.size()) < kMinStereoViews)
        return tl::unexpected("the whole board was found in both frames of " +
                              std::to_string(views.size()) + " pair(s); calibrating needs " +
                              std::to_string(kMinStereoViews) +
                              " or more, at different distances and tilts");
    std::vector<cv::Point3f> corners3d;
    for (int r = 0; r < pattern.height; ++r)
        for (int c = 0; c < pattern.width; ++c)
            corners3d.emplace_back(static_cast<float>(c * squareMm),
                                   static_cast<float>(r * squareMm), 0.0f);
    std::vector<std::vector<cv::Point3f>> board(views.size(), corners3d);
    std::vector<std::vector<cv::Point2f>> left, right;
    for (const BoardView& v : views) {
        if (v.left.size() != corners3d.size() || v.right.size() != corners3d.size())
            return tl::unexpected(std::string("a view does not have every corner of the pattern"));
        left.push_back(v.left);
        right.push_back(v.right);
    }
    const CameraFit l = calibrateOne(board, left, imageSize);
    const CameraFit r = calibrateOne(board, right, imageSize);

    // The boards' normals in the left camera: tilted about the vertical axis moves x, about
    // the horizontal axis moves y. Both are needed for the focal lengths and centres.
    double maxX = 0, maxY = 0, maxTilt = 0;
    for (const cv::Vec3d& rv : l.rvecs) {
        cv::Matx33d rot;
        cv::Rodrigues(rv, rot);
        const cv::Vec3d n(rot(0, 2), rot(1, 2), rot(2, 2));
        maxX = std::max(maxX, std::abs(n[0]));
        maxY = std::max(maxY, std::abs(n[1]));
        maxTilt =
            std::max(maxTilt, std::acos(std::min(1.0, std::abs(n[2]))) * 180 / std::numbers::pi);
    }
    const double minSin = std::sin(kMinTiltDeg * std::numbers::pi / 180);
    if (maxX < minSin || maxY < minSin)
        return tl::unexpected(
            "the boards are too nearly fronto-parallel (tilted at most " +
            fixed(std::asin(maxX) * 180 / std::numbers::pi, 1) +
            " degrees about the vertical and " +
            fixed(std::asin(maxY) * 180 / std::numbers::pi, 1) +
            " about the horizontal axis): the focal length cannot be told from the distance; "
            "tilt the board by 20-40 degrees both ways in some of the views");
    for (const auto* fit : {&l, &r})
        if (!(fit->intrinsics.rmsPx <= kMaxRmsPx))
            return tl::unexpected(
                std::string(fit == &l ? "left" : "right") +
                " camera: the corners do not fit a "
                "camera model (RMS reprojection error " +
                fixed(fit->intrinsics.rmsPx, 2) + " px, more than " + fixed(kMaxRmsPx, 1) +
                "): a wrong --board size, or the board moved between the two frames?");

    StereoCalibration cal;
    cal.pattern = pattern;
    cal.squareMm = squareMm;
    cal.imageSize = imageSize;
    cal.views = static_cast<int>(views.size());
    cal.left = l.intrinsics;
    cal.right = r.intrinsics;
    cal.maxTiltDeg = maxTilt;
    cv::Mat kl(l.intrinsics.matrix), kr(r.intrinsics.matrix);
    cv::Mat dl(l.intrinsics.distortion), dr(r.intrinsics.distortion);
    cv::Mat rot, t, essential, fundamental;
    cal.rmsStereoPx = cv::stereoCalibrate(
        board, left, right, kl, dl, kr, dr, imageSize, rot, t, essential, fundamental,
        cv::CALIB_FIX_INTRINSIC,
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-10));
    if (!(cal.rmsStereoPx <= kMaxRmsPx))
        return tl::unexpected(
            "the two cameras' corners do not fit one rig (stereo RMS error " +
            fixed(cal.rmsStereoPx, 2) + " px, more than " + fixed(kMaxRmsPx, 1) +
            "): are the left and right frames of each pair from the same moment?");
    cal.rotation = cv::Matx33d(rot);
    cal.translationMm = cv::Vec3d(t);
    const double f = 0.5 * (cal.left.fx() + cal.right.fx());
    cal.span = {10, 0.02 * f * cal.baselineMm() / 10 / 0.1};
    return cal;
}

} // namespace rangefinder::ranging
