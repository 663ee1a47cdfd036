// SPDX-License-Identifier: Apache-2.0
// Distance from a blob area through the (thesis or calibrated) cubic.
#include "app/ranging/area_cubic_model.h"

#include <cmath>

namespace rangefinder::ranging {

AreaCubicModel::AreaCubicModel(Cubic cubic, DistanceRange span, std::string_view name,
                               AreaSource source, double relativeUncertainty)
    : cubic_(cubic), span_(span), name_(name), source_(source),
      relativeUncertainty_(relativeUncertainty) {}

Estimate AreaCubicModel::estimate(const vision::Blob& left, const vision::Blob& right) const {
    return Estimate::single(name_, distanceForArea(areaOf(source_, left, right)),
                            relativeUncertainty_, span_);
}

std::optional<double> AreaCubicModel::distanceForArea(double area) const {
    if (!std::isfinite(area) || area <= 0)
        return std::nullopt;
    const std::vector<double> roots = solve(cubic_, area);
    std::optional<double> best;
    double bestGap = 0;
    for (const double x : roots) {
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
