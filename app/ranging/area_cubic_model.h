// SPDX-License-Identifier: Apache-2.0
// The thesis' model: a blob area (the virtual centre camera's, or one camera's), solved on a
// calibrated cubic.
#pragma once

#include <string>

#include "app/ranging/area_source.h"
#include "app/ranging/consistency.h"
#include "app/ranging/model.h"
#include "app/ranging/polynomial.h"

namespace rangefinder::ranging {

// Eq. 3.2 of the thesis: area = -0.94447 x^3 + 134.5 x^2 - 6670.88 x + 120700 (x in cm).
inline constexpr Cubic kThesisCubic{{120700, -6670.88, 134.5, -0.94447}};

// The thesis' own residual: the RMS of its Table 4.10 (Exp. 2 errors with eq. 3.2), 0.41 %.
inline constexpr double kThesisRelativeUncertainty = 0.0041;

class AreaCubicModel final : public DistanceModel {
public:
    // `relativeUncertainty`: one standard deviation of a pair's distance as a fraction of it
    // (a fit's RMS residual). `rule` tests the two cameras' own distances against each other
    // when the model reads the centre camera.
    explicit AreaCubicModel(Cubic cubic = kThesisCubic, DistanceRange span = {},
                            std::string_view name = "thesis_cubic",
                            AreaSource source = AreaSource::Centre,
                            double relativeUncertainty = kThesisRelativeUncertainty,
                            ConsistencyRule rule = {});

    std::string_view name() const override { return name_; }
    DistanceRange span() const override { return span_; }

    // The area of `source`, then distanceForArea. Each camera's own distance too (leftCm,
    // rightCm); for the centre camera they must agree by the rule, or it is not consistent.
    Estimate estimate(const vision::Blob& left, const vision::Blob& right) const override;

    // The root of cubic(x) == area; when the cubic has several real roots (a fitted one
    // may), the one inside the span, else the one nearest to it. nullopt for an area that
    // is not finite and positive, or without a positive root.
    std::optional<double> distanceForArea(double area) const;

    const Cubic& cubic() const { return cubic_; }

private:
    Cubic cubic_;
    DistanceRange span_;
    std::string name_;
    AreaSource source_;
    double relativeUncertainty_;
    ConsistencyRule rule_;
};

} // namespace rangefinder::ranging
