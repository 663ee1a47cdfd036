// SPDX-License-Identifier: Apache-2.0
// Distance from one camera's blob area through the pinhole model pi (F / d - e)^2.
#include "app/ranging/area_pinhole_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rangefinder::ranging {

double PinholeFit::areaAt(double distanceCm) const {
    const double r = focalPxCm / distanceCm - edgeLossPx;
    return r > 0 ? std::numbers::pi * r * r : 0.0;
}

std::optional<double> PinholeFit::distanceFor(double area, double radiusScale) const {
    if (!std::isfinite(area) || area <= 0 || !(focalPxCm > 0))
        return std::nullopt;
    const double r = radiusScale * (std::sqrt(area / std::numbers::pi) + edgeLossPx);
    if (!(r > 0))
        return std::nullopt;
    return focalPxCm / r;
}

AreaPinholeModel::AreaPinholeModel(PinholeFit fit, DistanceRange span, std::string_view name,
                                   AreaSource source, double relativeUncertainty,
                                   std::optional<TiltCorrection> tilt)
    : fit_(fit), span_(span), name_(name), source_(source),
      relativeUncertainty_(relativeUncertainty), tilt_(std::move(tilt)) {}

std::optional<TiltView> AreaPinholeModel::tiltView(const PairTilt& tilt) const {
    if (!tilt_ || source_ == AreaSource::Centre)
        return std::nullopt;
    return source_ == AreaSource::Left ? tilt.left : tilt.right;
}

Estimate AreaPinholeModel::estimate(const vision::Blob& left, const vision::Blob& right) const {
    return estimateWithTilt(left, right, tilt_ ? pairTilt(left, right, tilt_->rig) : PairTilt{});
}

Estimate AreaPinholeModel::estimateWithTilt(const vision::Blob& left, const vision::Blob& right,
                                            const PairTilt& tilt) const {
    const std::optional<TiltView> view = tiltView(tilt);
    if (!view)
        return withCameraDistance(
            Estimate::single(name_, fit_.distanceFor(areaOf(source_, left, right)),
                             relativeUncertainty_, span_, tiltTerm(source_, left, right)));
    const vision::Blob& blob = source_ == AreaSource::Left ? left : right;
    std::optional<double> d = fit_.distanceFor(blob.area, view->radiusScale);
    // The edge fit's weight: all of it, or with clipped surroundings from kEdgeFromDeg to
    // kEdgeFullDeg.
    const double w =
        !edgeClipped(blob)
            ? 1.0
            : std::clamp((view->tiltDeg - kEdgeFromDeg) / (kEdgeFullDeg - kEdgeFromDeg), 0.0, 1.0);
    const std::optional<double> edge = tilt_->edgeFit && w > 0 ? edgeArea(blob) : std::nullopt;
    const std::optional<double> de =
        edge ? tilt_->edgeFit->distanceFor(*edge, view->radiusScale) : std::nullopt;
    if (d && de)
        d = (1 - w) * *d + w * *de;
    const double clipped = edgeClipped(blob) ? kClippedEdgeUncertainty : 0;
    const double sigma = de ? (1 - w) * relativeUncertainty_ +
                                  w * std::hypot(tilt_->edgeRelativeUncertainty, clipped)
                            : relativeUncertainty_;
    Estimate e = Estimate::single(name_, d, sigma, span_, kTiltResidual);
    e.tiltDeg = view->tiltDeg;
    return withCameraDistance(std::move(e));
}

Estimate AreaPinholeModel::withCameraDistance(Estimate e) const {
    if (source_ == AreaSource::Left)
        e.leftCm = e.distanceCm;
    else if (source_ == AreaSource::Right)
        e.rightCm = e.distanceCm;
    return e;
}

} // namespace rangefinder::ranging
