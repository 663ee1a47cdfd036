// SPDX-License-Identifier: Apache-2.0
// True stereo ranging: the target's centre in both cameras, undistorted and triangulated.
#pragma once

#include <optional>

#include "app/ranging/model.h"
#include "app/ranging/stereo_calibration.h"

namespace rangefinder::ranging {

// Where one camera sees the target's centre, as an undistorted normalized point, and one
// standard deviation of that position in pixels.
struct CentreView {
    cv::Point2d centre;
    double sigmaPx = 0;
};

// The centre of the target in one camera, whose plane has the normal `normal` in that
// camera's frame. With a sub-pixel edge: the edge is undistorted first (at 15 cm a disc spans
// half the frame, and the centroid of a distorted blob is not the distorted image of its
// centre: about 1 px off for a C270, more for a wider lens); then a disc's centre is the pole
// of its plane's vanishing line with respect to a conic fitted to the edge (a disc seen at a
// slant images to an ellipse whose centre is not its centre's image: 0.3 % of the distance
// at 25 cm for a camera turned 1.2 degrees), and another shape's is the centroid of its
// sub-pixel edge's convex hull (outline.h). Without an edge, the eroded blob's centroid.
std::optional<CentreView> centreView(const vision::Blob& blob, const CameraIntrinsics& camera,
                                     const cv::Vec3d& normal = {0, 0, 1});

// The disparity a sub-pixel centre resolves, in pixels: stereo's model term (consistency.h),
// z^2 / (f B) of it.
inline constexpr double kDisparityQuantumPx = 0.1;

class StereoModel final : public DistanceModel {
public:
    explicit StereoModel(StereoCalibration calibration);

    std::string_view name() const override { return "stereo"; }
    DistanceRange span() const override { return calibration_.span; }
    bool usesAreasOnly() const override { return false; }
    const CameraIntrinsics* intrinsics(core::Side side) const override {
        return side == core::Side::Left ? &calibration_.left : &calibration_.right;
    }
    std::optional<std::string> frameSizeError(cv::Size size) const override;

    // The depth of the triangulated centre: its distance from the baseline along the rig's
    // mean optical axis (both cameras' axes averaged, square to the baseline), which for
    // parallel cameras is the Z of either. The target is taken to face the rig (its normal
    // along that axis), as the thesis' disc does. Its uncertainty combines the centre positions'
    // and the calibration's (its stereo RMS error over sqrt(views) as a disparity error, its
    // focal lengths' as a scale error).
    Estimate estimate(const vision::Blob& left, const vision::Blob& right) const override;
    Estimate estimateWithTilt(const vision::Blob& left, const vision::Blob& right,
                              const PairTilt& tilt) const override;

    const StereoCalibration& calibration() const { return calibration_; }

private:
    StereoCalibration calibration_;
    cv::Vec3d depthAxis_; // in the left camera's frame
};

} // namespace rangefinder::ranging
