// SPDX-License-Identifier: Apache-2.0
// A disc turned in front of an ideal stereo rig, as exact sub-pixel edges: for the pose tests.
#pragma once

#include <vector>

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>

#include "app/ranging/area_fit.h"
#include "app/ranging/stereo_calibration.h"
#include "app/vision/target.h"

namespace rangefinder::test {

// A disc's unit normal turned by `yawDeg` about the vertical, then `pitchDeg` about the
// horizontal axis, from facing the camera (0, 0, 1).
cv::Vec3d normalOf(double yawDeg, double pitchDeg);

// `count` points of the edge of a disc of `radius` at `centre` with `normal`, imaged by a
// camera at the origin looking along z, in normalized coordinates.
std::vector<cv::Point2d> imagedEdge(const cv::Vec3d& centre, const cv::Vec3d& normal, double radius,
                                    int count = 360);

// A rig of two ideal cameras (f = 560 px, 640x480) 80 mm apart, the right one at +80 mm in x.
ranging::StereoCalibration idealRig();

// A disc of radius 41 mm at `centre` (mm, left camera) with `normal` as the camera of idealRig()
// at `cameraX` mm sees it: round, its sub-pixel edge of `count` points and the area inside.
vision::Blob blobOf(const cv::Vec3d& centre, const cv::Vec3d& normal, double cameraX,
                    int count = 360);

// The area calibration of that disc and rig: every pinhole fit, of the blob and of the edge,
// F = 560 px x 4.1 cm without edge loss, 0.1 % RMS, 25-50 cm.
ranging::AreaCalibration idealAreas();

} // namespace rangefinder::test
