// SPDX-License-Identifier: Apache-2.0
// The one-method estimate shared by the single-method models.
#include "app/ranging/model.h"

namespace rangefinder::ranging {

Estimate Estimate::single(std::string_view method, std::optional<double> distanceCm,
                          double relativeUncertainty, const DistanceRange& span) {
    Estimate e;
    e.distanceCm = distanceCm;
    if (!distanceCm)
        return e;
    e.uncertaintyCm = relativeUncertainty * *distanceCm;
    e.inSpan = span.contains(*distanceCm);
    e.method = method;
    e.methods.push_back({e.method, *distanceCm, e.uncertaintyCm, e.inSpan});
    return e;
}

} // namespace rangefinder::ranging
