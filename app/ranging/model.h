// SPDX-License-Identifier: Apache-2.0
// The interface every distance model implements: one stereo pair's blobs -> a distance, its
// uncertainty and the methods that made it.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/types.hpp>

#include "app/vision/target.h"
#include "base/core/side.h"

namespace rangefinder::ranging {

// The distances a model was calibrated on; readings outside are flagged out of range.
struct DistanceRange {
    double minCm = 25;
    double maxCm = 50;

    bool contains(double cm) const { return cm >= minCm && cm <= maxCm; }
};

// A method's model term outside its span: this fraction of the distance beyond it (a fit's
// error grows with the extrapolation: 0.13 cm at 25 cm for a 26.25 cm span, 10 cm at 150 cm
// for one ending at 48.75 cm).
inline constexpr double kExtrapolationTerm = 0.1;

// What one method (one camera's area fit, stereo triangulation, ...) says about a pair.
struct MethodEstimate {
    std::string method;       // "pinhole_left", "stereo", ...
    double distanceCm = 0;    // also outside the span: the flag says so
    double uncertaintyCm = 0; // one standard deviation of this pair's distance
    bool inSpan = false;      // within the distances the method was calibrated on
    // What the method cannot see, as a distance error (area: the disc's tilt; stereo: the
    // disparity's quantisation): added to the sigma when methods are tested against each other.
    double modelTermCm = 0;
};

// A model's answer for one pair.
struct Estimate {
    std::optional<double> distanceCm; // nullopt: no method had an answer (no real root, ...)
    double uncertaintyCm = std::numeric_limits<double>::quiet_NaN(); // one standard deviation
    bool inSpan = false;                 // the answer comes from methods inside their spans
    std::string method;                  // the methods combined, joined by '+'
    std::vector<MethodEstimate> methods; // every method that answered, used or not
    // Each camera's own distance (its area alone through the model), when the model has one.
    std::optional<double> leftCm, rightCm;
    // False when the methods (or the two cameras) disagree beyond what their uncertainties
    // allow and no majority of them agrees (consistency.h): the status is then inconsistent.
    bool consistent = true;
    std::vector<std::string> dropped; // methods left out because the majority disagreed
    // The disc's tilt (degrees, between its normal and the rig's depth axis) when the model
    // sees it (an area method with the cameras' intrinsics: disc_pose.h).
    std::optional<double> tiltDeg;
    bool tooTilted = false; // tiltDeg is beyond what the model trusts (`[ranging] max_tilt_deg`)

    // The answer of a model of one method: `distanceCm` with `relativeUncertainty` of it, and
    // `relativeModelTerm` of it as the method's model term, with kExtrapolationTerm of the
    // distance outside the span added (in quadrature).
    static Estimate single(std::string_view method, std::optional<double> distanceCm,
                           double relativeUncertainty, const DistanceRange& span,
                           double relativeModelTerm = 0);
};

class CameraIntrinsics;
struct PairTilt;

class DistanceModel {
public:
    virtual ~DistanceModel() = default;

    // A short name for logs and JSON ("thesis_cubic", "fused", ...).
    virtual std::string_view name() const = 0;
    // The calibrated distances; for a model of several methods, from the nearest to the
    // farthest any of them covers.
    virtual DistanceRange span() const = 0;

    // The distance to a target measured as `left` and `right` in one stereo pair.
    virtual Estimate estimate(const vision::Blob& left, const vision::Blob& right) const = 0;
    // estimate() with the pair's tilt already known (pairTilt over the rig the model was made
    // with, disc_pose.h): a FusedModel works it out once for all its parts. A model that does
    // not look at the tilt ignores it.
    virtual Estimate estimateWithTilt(const vision::Blob& left, const vision::Blob& right,
                                      const PairTilt& /*tilt*/) const {
        return estimate(left, right);
    }

    // estimate().distanceCm: nullopt when the model has no answer for these measurements.
    std::optional<double> distanceCm(const vision::Blob& left, const vision::Blob& right) const {
        return estimate(left, right).distanceCm;
    }

    // True when the model's answer depends on the blob areas (and centroids) only, so the
    // thesis' procedure of asking it about the mean of repeated pairs is meaningful; a model
    // that needs each pair's outline (stereo) is asked about every pair instead.
    virtual bool usesAreasOnly() const { return true; }

    // A camera's calibrated intrinsics (for object size), when the model has them.
    virtual const CameraIntrinsics* intrinsics(core::Side) const { return nullptr; }

    // Why frames of this size cannot be measured with the model (it was calibrated on
    // another size), or nullopt.
    virtual std::optional<std::string> frameSizeError(cv::Size) const { return std::nullopt; }
};

} // namespace rangefinder::ranging
