// SPDX-License-Identifier: Apache-2.0
// A physical model of one camera's blob area: a pinhole camera and a disc, less the erosion.
#pragma once

#include <string>

#include "app/ranging/area_source.h"
#include "app/ranging/model.h"

namespace rangefinder::ranging {

// A disc of radius R at distance d images as a circle of radius f R / d pixels; the threshold
// and the erosion take e pixels off that radius. So area = pi (F / d - e)^2 with F = f R (px*cm),
// and d = F / (sqrt(area / pi) + e). Unlike a cubic it follows the physics beyond the
// distances it was fitted on (though readings there are still flagged out of range).
struct PinholeFit {
    double focalPxCm = 0;  // F = f R
    double edgeLossPx = 0; // e

    double areaAt(double distanceCm) const;
    std::optional<double> distanceFor(double area) const; // nullopt unless area > 0 and F > 0
};

class AreaPinholeModel final : public DistanceModel {
public:
    AreaPinholeModel(PinholeFit fit, DistanceRange span, std::string_view name, AreaSource source,
                     double relativeUncertainty);

    std::string_view name() const override { return name_; }
    DistanceRange span() const override { return span_; }
    Estimate estimate(const vision::Blob& left, const vision::Blob& right) const override;

    const PinholeFit& fit() const { return fit_; }

private:
    PinholeFit fit_;
    DistanceRange span_;
    std::string name_;
    AreaSource source_;
    double relativeUncertainty_;
};

} // namespace rangefinder::ranging
