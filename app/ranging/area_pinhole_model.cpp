// SPDX-License-Identifier: Apache-2.0
// Distance from one camera's blob area through the pinhole model pi (F / d - e)^2.
#include "app/ranging/area_pinhole_model.h"

#include <cmath>
#include <numbers>

namespace rangefinder::ranging {

double PinholeFit::areaAt(double distanceCm) const {
    const double r = focalPxCm / distanceCm - edgeLossPx;
    return r > 0 ? std::numbers::pi * r * r : 0.0;
}

std::optional<double> PinholeFit::distanceFor(double area) const {
    if (!std::isfinite(area) || area <= 0 || !(focalPxCm > 0))
        return std::nullopt;
    const double r = std::sqrt(area / std::numbers::pi) + edgeLossPx;
    if (!(r > 0))
        return std::nullopt;
    return focalPxCm / r;
}

AreaPinholeModel::AreaPinholeModel(PinholeFit fit, DistanceRange span, std::string_view name,
                                   AreaSource source, double relativeUncertainty)
    : fit_(fit), span_(span), name_(name), source_(source),
      relativeUncertainty_(relativeUncertainty) {}

Estimate AreaPinholeModel::estimate(const vision::Blob& left, const vision::Blob& right) const {
    Estimate e = Estimate::single(name_, fit_.distanceFor(areaOf(source_, left, right)),
                                  relativeUncertainty_, span_, tiltTerm(source_, left, right));
    if (source_ == AreaSource::Left)
        e.leftCm = e.distanceCm;
    else if (source_ == AreaSource::Right)
        e.rightCm = e.distanceCm;
    return e;
}

} // namespace rangefinder::ranging
