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
