// SPDX-License-Identifier: Apache-2.0
// The one-method estimate shared by the single-method models.
#include "app/ranging/model.h"

#include <algorithm>
#include <cmath>

namespace rangefinder::ranging {

Estimate Estimate::single(std::string_view method, std::optional<double> distanceCm,
                          double relativeUncertainty, const DistanceRange& span,
                          double relativeModelTerm) {
    Estimate e;
    e.distanceCm = distanceCm;
    if (!distanceCm)
        return e;
    e.uncertaintyCm = relativeUncertainty * *distanceCm;
    e.inSpan = span.contains(*distanceCm);
    e.method = method;
    // Beyond its span a fit is extrapolated: a tenth of the distance outside it is added.
    const double beyond = *distanceCm - std::clamp(*distanceCm, span.minCm, span.maxCm);
    e.methods.push_back({e.method, *distanceCm, e.uncertaintyCm, e.inSpan,
                         std::hypot(relativeModelTerm * *distanceCm, kExtrapolationTerm * beyond)});
    return e;
}

} // namespace rangefinder::ranging
