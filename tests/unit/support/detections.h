// SPDX-License-Identifier: Apache-2.0
// Detections made up for unit tests: a found disc of a given area, or a failed look.
#pragma once

#include <opencv2/core/types.hpp>

#include "app/vision/target.h"

namespace rangefinder::test {

// A round disc found with `area` px^2 whose centroid is at `centroid` (an Ok look is round).
inline vision::Detection seen(double area, cv::Point2d centroid = {}) {
    vision::Detection d;
    d.status = vision::TargetStatus::Ok;
    d.blob = vision::Blob{};
    d.blob->area = area;
    d.blob->centroid = centroid;
    d.blob->round = true;
    return d;
}

// No disc: the look ended with `status`.
inline vision::Detection failed(vision::TargetStatus status) {
    vision::Detection d;
    d.status = status;
    return d;
}

} // namespace rangefinder::test
