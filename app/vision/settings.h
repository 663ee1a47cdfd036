// SPDX-License-Identifier: Apache-2.0
// Every threshold of the vision pipeline, with the thesis' values as defaults.
#pragma once

#include <optional>
#include <string>

namespace rangefinder::vision {

// Red in OpenCV's HSV (H 0..179, S and V 0..255) wraps around hue 0, so it is two bands:
// [hueLowMin, hueLowMax] and [hueHighMin, hueHighMax].
struct RedThreshold {
    int hueLowMin = 0;
    int hueLowMax = 10;
    int hueHighMin = 160;
    int hueHighMax = 179;
    int satMin = 131;
    int satMax = 255;
    int valMin = 40; // not the thesis' 100: see docs/method.md 1 (issue 16)
    int valMax = 235;

    bool operator==(const RedThreshold&) const = default;
};

// What counts as the target: the thesis' red disc, or any red object (for measuring the
// size of a board or a box; the area models then do not apply, only stereo does).
enum class TargetShape { Disc, Any };

struct VisionSettings {
    RedThreshold red;
    int erodeIterations = 3; // the thesis' cv2.erode(..., iterations = 3)
    int erodeKernelSize = 3; // a 3x3 rectangle, OpenCV's default kernel
    double minAreaPx = 50;   // the thesis' minArea, applied to each component
    // 4*pi*area / perimeter^2 of the blob (perimeter of its convex hull): 1 for a disc,
    // 0.79 for a square, 0.6 for an equilateral triangle. Below this: "not round".
    double minRoundness = 0.85;
    // A blob whose bounding box comes within this many pixels of the image edge is cut off.
    int borderMarginPx = 0;
    TargetShape targetShape = TargetShape::Disc;
    // Fit the sub-pixel edge of the un-eroded target (Blob::edge), for stereo and object size.
    bool subpixelEdge = true;
};

// The first setting that contradicts another (a band whose start is past its end, an even
// kernel), as "key: reason"; nullopt when they agree. Each value's own range is checked
// where it is read (app/config). Keys are the config file's names (vision.hue_low_max, ...).
std::optional<std::string> validate(const VisionSettings& settings);

} // namespace rangefinder::vision
