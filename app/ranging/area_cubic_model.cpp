// SPDX-License-Identifier: Apache-2.0
// Distance from a blob area through the (thesis or calibrated) cubic.
#include "app/ranging/area_cubic_model.h"

#include <cmath>

namespace rangefinder::ranging {

AreaCubicModel::AreaCubicModel(Cubic cubic, DistanceRange span, std::string_view name,
                               AreaSource source, double relativeUncertainty, ConsistencyRule rule)
    : cubic_(cubic), span_(span), name_(name), source_(source),
      relativeUncertainty_(relativeUncertainty), rule_(rule) {}

Estimate AreaCubicModel::estimate(const vision::Blob& left, const vision::Blob& right) const {
    Estimate e = Estimate::single(name_, distanceForArea(areaOf(source_, left, right)),
                                  relativeUncertainty_, span_, tiltTerm(source_, left, right));
    if (source_ != AreaSource::Right)
        e.leftCm = distanceForArea(left.area);
    if (source_ != AreaSource::Left)
        e.rightCm = distanceForArea(right.area);
    if (source_ != AreaSource::Centre || !e.distanceCm || !e.leftCm || !e.rightCm)
        return e; // one camera's area without a root is far outside the span: out_of_range
    const MethodEstimate cameras[2] = {
        Estimate::single("left", e.leftCm, relativeUncertainty_, span_, tiltTerm(left)).methods[0],
        Estimate::single("right", e.rightCm, relativeUncertainty_, span_, tiltTerm(right))
            .methods[0]};
    e.consistent = rule_.check(cameras).consistent;
    return e;
}

std::optional<double> AreaCubicModel::distanceForArea(double area) const {
    if (!std::isfinite(area) || area <= 0)
        return std::nullopt;
    const std::vector<double> roots = solve(cubic_, area);
    std::optional<double> best;
    double bestGap = 0;
    for (const double x : roots) {
        if (!(x > 0))
            continue; // a root at or behind the camera is no distance
        const double gap =
            span_.contains(x) ? 0 : std::min(std::abs(x - span_.minCm), std::abs(x - span_.maxCm));
        if (!best || gap < bestGap) {
            best = x;
            bestGap = gap;
        }
    }
    return best;
}

} // namespace rangefinder::ranging
