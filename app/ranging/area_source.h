// SPDX-License-Identifier: Apache-2.0
// Which blob area an area model reads: the thesis' virtual centre camera or one camera alone.
#pragma once

#include <string_view>

#include "app/vision/target.h"

namespace rangefinder::ranging {

enum class AreaSource {
    Centre, // the mean of the two areas (thesis ch. 3.5, step 7)
    Left,
    Right,
};

inline double areaOf(AreaSource source, const vision::Blob& left, const vision::Blob& right) {
    switch (source) {
    case AreaSource::Left:
        return left.area;
    case AreaSource::Right:
        return right.area;
    case AreaSource::Centre:
        break;
    }
    return 0.5 * (left.area + right.area);
}

// The most tilt the area methods' model term allows for: 10 degrees. An outline that looks
// more tilted is more often a damaged or half-hidden disc than a turned one, and letting its
// term grow would let such a camera agree with anything.
inline constexpr double kMaxTiltDeg = 10;

// The area methods' model term, as a fraction of the distance: a disc turned by t images with
// cos t of its face-on area, so its area reads 1 / sqrt(cos t) - 1 too far; cos t is the minor
// over the major axis of the blob's outline (from its second moments), t at most kMaxTiltDeg.
// 0 without an outline.
double tiltTerm(const vision::Blob& blob);
// The term of what `source` reads: one camera's, or the larger of the two for the centre.
double tiltTerm(AreaSource source, const vision::Blob& left, const vision::Blob& right);

// "centre", "left", "right": the suffix of a fitted model's name and its profile table.
inline std::string_view toString(AreaSource source) {
    switch (source) {
    case AreaSource::Left:
        return "left";
    case AreaSource::Right:
        return "right";
    case AreaSource::Centre:
        break;
    }
    return "centre";
}

} // namespace rangefinder::ranging
