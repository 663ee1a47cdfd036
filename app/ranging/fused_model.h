// SPDX-License-Identifier: Apache-2.0
// Several distance methods combined by their variances, and the models a calibration profile
// describes.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "app/ranging/area_fit.h"
#include "app/ranging/consistency.h"
#include "app/ranging/disc_pose.h"
#include "app/ranging/model.h"
#include "app/ranging/stereo_calibration.h"

namespace rangefinder::ranging {

struct FusionPart {
    std::unique_ptr<DistanceModel> model;
    bool discOnly = false; // an area model: only for a target that passed the roundness check
};

// Each part answers for itself; the answers are first tested against each other by `rule`
// (consistency.h; outside its span a method has an extrapolation term), the area parts
// (discOnly) counting as one group: a method the agreeing majority disagrees with is left out
// and named (Estimate::dropped); without such a majority (two area methods against stereo are
// none) the estimate is not consistent (and combines them all). Of the methods kept, those
// inside their spans (all of them when none is) are combined with weights 1 / sigma^2. When they
// still scatter by more than their sigmas say (reduced chi-square above 1), the combined sigma is
// widened by its square root (Birge's ratio), so the uncertainty stays honest. The disc's tilt is
// the mean of the parts' (Estimate::tiltDeg); above `maxTiltDeg` the estimate is tooTilted.
// Given the `rig` its parts were made with, the pair's tilt (pairTilt: undistorting both edges
// and fitting their conics) is worked out once, for a pair of discs, and handed to every part.
class FusedModel final : public DistanceModel {
public:
    explicit FusedModel(std::vector<FusionPart> parts, std::string name = "fused",
                        std::optional<cv::Size> imageSize = std::nullopt, ConsistencyRule rule = {},
                        double maxTiltDeg = kDefaultMaxTiltDeg,
                        std::optional<StereoCalibration> rig = std::nullopt);

    std::string_view name() const override { return name_; }
    DistanceRange span() const override; // the nearest to the farthest any part covers
    Estimate estimate(const vision::Blob& left, const vision::Blob& right) const override;
    bool usesAreasOnly() const override;
    const CameraIntrinsics* intrinsics(core::Side side) const override;
    std::optional<std::string> frameSizeError(cv::Size size) const override;

private:
    std::vector<FusionPart> parts_;
    std::string name_;
    std::optional<cv::Size> imageSize_;
    ConsistencyRule rule_;
    double maxTiltDeg_;
    std::optional<StereoCalibration> rig_;
};

enum class AreaFit {
    Pinhole,     // pi (F / d - e)^2 per camera
    Cubic,       // the thesis' cubic fitted per camera
    CentreCubic, // the thesis' cubic fitted to the virtual centre camera (its own procedure)
};

enum class Methods { All, Area, Stereo };

// The model a profile describes: the chosen area fit (each camera turned into a distance
// before they are combined, unless CentreCubic) and the stereo triangulation, fused. An error
// when `methods` asks for a part the profile does not have. `rule` tests the methods (and a
// centre cubic's two cameras) against each other. With a stereo calibration the pinhole fits
// correct the disc's tilt (AreaPinholeModel), and a disc turned more than `maxTiltDeg` is
// tooTilted.
tl::expected<std::unique_ptr<DistanceModel>, std::string>
makeCalibratedModel(const std::optional<AreaCalibration>& area,
                    const std::optional<StereoCalibration>& stereo, AreaFit fit = AreaFit::Pinhole,
                    Methods methods = Methods::All, ConsistencyRule rule = {},
                    double maxTiltDeg = kDefaultMaxTiltDeg);

} // namespace rangefinder::ranging
