// SPDX-License-Identifier: Apache-2.0
// A disc turned in front of an ideal stereo rig, as exact sub-pixel edges.
#include "tests/unit/support/tilted_disc.h"

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace rangefinder::test {

cv::Vec3d normalOf(double yawDeg, double pitchDeg) {
    constexpr double kDeg = std::numbers::pi / 180;
    const double y = yawDeg * kDeg, p = pitchDeg * kDeg;
    return {std::sin(y) * std::cos(p), -std::sin(p), std::cos(y) * std::cos(p)};
}

std::vector<cv::Point2d> imagedEdge(const cv::Vec3d& centre, const cv::Vec3d& normal, double radius,
                                    int count) {
    cv::Vec3d u = normal.cross(cv::Vec3d(0, 1, 0));
    u /= cv::norm(u);
    const cv::Vec3d v = normal.cross(u);
    std::vector<cv::Point2d> points;
    for (int i = 0; i < count; ++i) {
        const double t = 2 * std::numbers::pi * i / count;
        const cv::Vec3d x = centre + radius * (std::cos(t) * u + std::sin(t) * v);
        points.emplace_back(x[0] / x[2], x[1] / x[2]);
    }
    return points;
}

ranging::StereoCalibration idealRig() {
    ranging::StereoCalibration rig;
    rig.imageSize = {640, 480};
    for (ranging::CameraIntrinsics* c : {&rig.left, &rig.right})
        c->matrix = cv::Matx33d(560, 0, 320, 0, 560, 240, 0, 0, 1);
    rig.translationMm = {-80, 0, 0};
    return rig;
}

vision::Blob blobOf(const cv::Vec3d& centre, const cv::Vec3d& normal, double cameraX, int count) {
    vision::Blob blob;
    for (const cv::Point2d& p : imagedEdge(centre - cv::Vec3d(cameraX, 0, 0), normal, 41, count))
        blob.edge.emplace_back(static_cast<float>(560 * p.x + 320),
                               static_cast<float>(560 * p.y + 240));
    blob.round = true;
    blob.area = cv::contourArea(blob.edge);
    return blob;
}

ranging::AreaCalibration idealAreas() {
    const ranging::FittedPinhole fit{{560 * 4.1, 0}, {8, 0.03, 0.1, 0.2}};
    ranging::AreaCalibration a;
    a.imageSize = {640, 480};
    a.span = {25, 50};
    a.pinholeLeft = a.pinholeRight = fit;
    a.edgeLeft = a.edgeRight = fit;
    return a;
}

} // namespace rangefinder::test
