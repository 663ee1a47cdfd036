// SPDX-License-Identifier: Apache-2.0
// A physical model of one camera's blob area: a pinhole camera and a disc, less the erosion.
#pragma once

#include <string>

#include "app/ranging/area_source.h"
#include "app/ranging/disc_pose.h"
#include "app/ranging/model.h"
#include "app/ranging/stereo_calibration.h"

namespace rangefinder::ranging {

// A disc of radius R at distance d images as a circle of radius f R / d pixels; the threshold
// and the erosion take e pixels off that radius. So area = pi (F / d - e)^2 with F = f R (px*cm),
// and d = F / (sqrt(area / pi) + e). Unlike a cubic it follows the physics beyond the
// distances it was fitted on (though readings there are still flagged out of range).
struct PinholeFit {
    double focalPxCm = 0;  // F = f R
    double edgeLossPx = 0; // e

    double areaAt(double distanceCm) const;
    // nullopt unless area > 0 and F > 0. `radiusScale` turns the blob's radius sqrt(area / pi) + e
    // into the one of the disc facing the rig (TiltView::radiusScale; 1 for a disc facing it).
    std::optional<double> distanceFor(double area, double radiusScale = 1) const;
};

// The area methods' model term with the disc's tilt corrected (what is left of it over the
// tilt dataset, tests/data/tilt), as a fraction of the distance.
inline constexpr double kTiltResidual = 0.002;

// The distance comes from the edge ellipse's area, which no lamp's colour moves: under a warm
// lamp the paper turns orange and the pixels the disc's rim half covers pass the red rule, so
// the blob area grows (1.2 % near at 2700 K, tests/data/colour). But where the sensor clipped
// more than kMaxClippedShare of the surroundings (white paper at twice the exposure) the edge
// is pulled in (0.9 % far at 2.0x, tests/data/exposure): then between these tilts (degrees) the
// distance goes over from the blob area's (a disc near facing the rig) to the edge's (a turned
// one, whose blob area loses more to the threshold as it catches less light: 0.7 % far at 45,
// tests/data/tilt, and 0.55 % at 1.4x where only the blue clipped, tests/data/mixed).
inline constexpr double kMaxClippedShare = 0.1;
// The sensor clipped more than kMaxClippedShare of the surroundings of the blob's edge.
inline bool edgeClipped(const vision::Blob& blob) {
    return blob.edgeClippedShare > kMaxClippedShare;
}
// What a clipped edge may read wrong, as a fraction of the distance (0.4-0.9 % far at 2.0x,
// tests/data/exposure and tests/data/mixed): added to the edge fit's uncertainty, in quadrature
// and by the edge's weight, so the fusion leans on stereo there.
inline constexpr double kClippedEdgeUncertainty = 0.005;
inline constexpr double kEdgeFromDeg = 5;
inline constexpr double kEdgeFullDeg = 15;

// What an area model needs to see the disc's tilt: the rig's calibration (the cameras'
// intrinsics) and, when the profile has it, the camera's pinhole fit of its edge's ellipse area.
struct TiltCorrection {
    StereoCalibration rig;
    std::optional<PinholeFit> edgeFit;
    double edgeRelativeUncertainty = 0;
};

// With a TiltCorrection, the camera's radius is turned into the disc's face-on radius by the
// disc's pose from its edge (disc_pose.h): the edge ellipse's radius through the edge fit
// (threshold and erosion take more off a dimmer, turned disc than off one facing the light), or
// the blob's without one. So a tilted disc reads its own distance and says its tilt
// (Estimate::tiltDeg), and its model term is kTiltResidual. Without one, or without an edge, the
// tilt is not seen: the model term (tiltTerm) says so to the fusion.
class AreaPinholeModel final : public DistanceModel {
public:
    AreaPinholeModel(PinholeFit fit, DistanceRange span, std::string_view name, AreaSource source,
                     double relativeUncertainty, std::optional<TiltCorrection> tilt = std::nullopt);

    std::string_view name() const override { return name_; }
    DistanceRange span() const override { return span_; }
    Estimate estimate(const vision::Blob& left, const vision::Blob& right) const override;
    Estimate estimateWithTilt(const vision::Blob& left, const vision::Blob& right,
                              const PairTilt& tilt) const override;
    // The tilt correction needs each pair's edge: there is no "mean pair" to ask.
    bool usesAreasOnly() const override { return !tilt_; }

    const PinholeFit& fit() const { return fit_; }

private:
    // This camera's view of the disc's tilt in `tilt`, with a rig and an edge.
    std::optional<TiltView> tiltView(const PairTilt& tilt) const;
    Estimate withCameraDistance(Estimate e) const; // leftCm or rightCm: this camera's distance

    PinholeFit fit_;
    DistanceRange span_;
    std::string name_;
    AreaSource source_;
    double relativeUncertainty_;
    std::optional<TiltCorrection> tilt_;
};

} // namespace rangefinder::ranging
