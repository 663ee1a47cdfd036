// SPDX-License-Identifier: Apache-2.0
// Every way two detections of one frame can differ, said in words (for the property tests).
#pragma once

#include <string>

#include "app/vision/target.h"

namespace rangefinder::test {

// Empty when `fused` and `reference` are identical to the last bit: status, candidates, and
// the blob's area, centroid, box, border contact, roundness, outline and edge. Otherwise the
// first few differences, e.g. "area 13466 != 13417; centroid.x 320.25 != 320.31".
std::string differences(const vision::Detection& fused, const vision::Detection& reference);

} // namespace rangefinder::test
