// SPDX-License-Identifier: Apache-2.0
// The tilt an area method cannot see, from the outline's second moments.
#include "app/ranging/area_source.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace rangefinder::ranging {

double tiltTerm(const vision::Blob& blob) {
    if (blob.outline.size() < 5)
        return 0;
    const cv::Moments m = cv::moments(blob.outline);
    if (!(m.m00 > 0))
        return 0;
    // The eigenvalues of the outline's covariance: the squared major and minor half axes / 4.
    const double a = m.mu20 / m.m00, c = m.mu02 / m.m00, b = m.mu11 / m.m00;
    const double root = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
    const double major = 0.5 * (a + c) + root, minor = 0.5 * (a + c) - root;
    if (!(minor > 0) || !(major > 0))
        return 0;
    const double cosTilt =
        std::max(std::sqrt(minor / major), std::cos(kMaxTiltDeg * std::numbers::pi / 180));
    return 1 / std::sqrt(cosTilt) - 1;
}

double tiltTerm(AreaSource source, const vision::Blob& left, const vision::Blob& right) {
    switch (source) {
    case AreaSource::Left:
        return tiltTerm(left);
    case AreaSource::Right:
        return tiltTerm(right);
    case AreaSource::Centre:
        break;
    }
    return std::max(tiltTerm(left), tiltTerm(right));
}

} // namespace rangefinder::ranging
