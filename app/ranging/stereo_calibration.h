// SPDX-License-Identifier: Apache-2.0
// A calibrated stereo rig: each camera's intrinsics and the pose of the right camera in the
// left one's frame, from chessboard views (cv::calibrateCamera, cv::stereoCalibrate).
#pragma once

#include <span>
#include <string>
#include <vector>

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>
#include <tl/expected.hpp>

#include "app/ranging/model.h"

namespace rangefinder::ranging {

// A pinhole camera with OpenCV's distortion model, and how well it was determined.
class CameraIntrinsics {
public:
    cv::Matx33d matrix = cv::Matx33d::eye();      // fx 0 cx / 0 fy cy / 0 0 1
    cv::Vec<double, 5> distortion{0, 0, 0, 0, 0}; // k1 k2 p1 p2 k3
    double rmsPx = 0;                             // RMS reprojection error of its calibration
    // One standard deviation of fx, fy, cx, cy from the calibration (cv::calibrateCamera's).
    cv::Vec4d sigma{0, 0, 0, 0};

    double fx() const { return matrix(0, 0); }
    double fy() const { return matrix(1, 1); }
    double cx() const { return matrix(0, 2); }
    double cy() const { return matrix(1, 2); }

    // Distorted pixel positions -> undistorted normalized image coordinates (x / z, y / z).
    std::vector<cv::Point2d> normalize(std::span<const cv::Point2f> pixels) const;
    cv::Point2d normalize(cv::Point2d pixel) const;
};

struct StereoCalibration {
    std::string dataset;
    cv::Size pattern; // inner corners of the chessboard, cols x rows
    double squareMm = 0;
    cv::Size imageSize;
    int views = 0; // pairs with the whole board found in both frames
    CameraIntrinsics left, right;
    cv::Matx33d rotation = cv::Matx33d::eye(); // a left-camera point X is R X + T in the right's
    cv::Vec3d translationMm{-80, 0, 0};
    double rmsStereoPx = 0; // cv::stereoCalibrate's RMS reprojection error, both cameras
    double maxTiltDeg = 0;  // the most tilted board, for the record
    DistanceRange span;     // where the triangulation is trusted (see calibrateStereo)

    double baselineMm() const { return cv::norm(translationMm); }
    // The rig's depth axis in the left camera's frame: both cameras' optical axes averaged and
    // made square to the baseline (for parallel cameras, the Z of either).
    cv::Vec3d depthAxis() const;
};

// One stereo pair's chessboard corners, both in OpenCV's order.
struct BoardView {
    std::vector<cv::Point2f> left, right;
};

inline constexpr int kMinStereoViews = 8;
inline constexpr double kMinTiltDeg = 10;
inline constexpr double kMaxRmsPx = 1.0;

// Calibrates both cameras, then the rig. Refuses, with the reason, a set that cannot pin the
// cameras down: fewer than kMinStereoViews views; boards never tilted by kMinTiltDeg both
// about the vertical and about the horizontal axis (fronto-parallel boards cannot tell the
// focal length from the distance); corners that no camera model fits within kMaxRmsPx (a
// wrong pattern size or square, a moving board). The span runs from 10 cm to the distance at
// which a 0.1 px error in the disparity is 2 % of the distance.
tl::expected<StereoCalibration, std::string> calibrateStereo(std::span<const BoardView> views,
                                                             cv::Size pattern, double squareMm,
                                                             cv::Size imageSize);

} // namespace rangefinder::ranging
