// SPDX-License-Identifier: Apache-2.0
// The sub-pixel edge of the target before erosion, for stereo centroids and object size.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "app/vision/bit_mask.h"

namespace rangefinder::vision {

// Buffers of subpixelEdge, kept between frames. The zones of the region around the target, in
// chessboard distance d from the eroded target (what a square kernel's erosion moves): inside
// (d = 0), near (d <= EdgeReach::nearPx, where the halfway line can lie), reach (d <=
// EdgeReach::ringPx) and ring (reach but not near: the surroundings).
struct EdgeBuffers {
    cv::Mat target, value, sum, count, scratchMat;
    BitMask inside, near, reach, ring, positive, windowed, scratch;
    std::vector<double> columnSum, columnCount;
};

// How far from the eroded target the zones reach (pixels): near to nearPx (the halfway line
// lies a pixel or two beyond the un-eroded mask's edge, more at the ends of a thin bar, which
// is the erosion radius beyond the eroded one), the ring to ringPx; the surroundings' level
// is averaged over windowPx x windowPx squares.
struct EdgeReach {
    int nearPx, ringPx, windowPx;
};
EdgeReach edgeReach(int erosionRadiusPx);

// The two whole-region operations of subpixelEdge. Ours work on bit rows and exact sums; the
// tests' reference passes OpenCV's distanceTransform and boxFilter, which must agree.
struct EdgePrimitives {
    // b.inside, b.near and b.reach from `target` (CV_8U, nonzero on the eroded target).
    void (*zones)(const cv::Mat& target, int erosionRadiusPx, EdgeBuffers& b);
    // At each pixel, over the window x window square around it: `sum` of `value` (CV_32F) on
    // b.ring's pixels and `count` of them, both CV_32F (the sums of two unnormalised
    // boxFilters with BORDER_CONSTANT, exact).
    void (*ringSums)(const cv::Mat& value, int window, EdgeBuffers& b);
};
extern const EdgePrimitives kFastEdgePrimitives;

// The region of the frame subpixelEdge reads around a target whose eroded blob has bounding
// box `box`: the box grown by how far the edge and the target's surroundings lie from it,
// within the frame.
cv::Rect edgeRegion(cv::Rect box, int erosionRadiusPx, cv::Size frame);

// The points where the frame crosses halfway between the target and its surroundings, found
// on the rows and columns of pixel centres near the target (linear interpolation between
// neighbours), each with the direction the coverage falls in there (the edge's normal). `bgr`
// (CV_8UC3) is the frame over the region edgeRegion gives, whose top-left corner is `origin`
// in the frame; `target` (CV_8U, the same size) is nonzero on the eroded target's pixels and
// `erosionRadiusPx` is how far the erosion moved its edge in. The points are in the frame.
//
// Halfway is taken in linear light (the sRGB curve undone) on green + blue, where ruby red and
// paper differ most, between the target's level and its surroundings' (a ring a few pixels
// outside the un-eroded target, averaged locally so an uneven light does not tilt the edge):
// a pixel half covered by the target is then at 0.5 whatever the light, the white balance or
// the blur (a symmetric blur moves a straight edge's halfway line nowhere). The red mask's
// edge is biased instead: a pixel needs about 90 % red to pass S >= 131. Empty when the target
// does not stand out from its surroundings. Only a sensor that clips the surroundings (green
// or blue at code 255: white paper at twice the exposure) hides their level and pulls the line
// in; clippedShare says how much of the ring it clipped.
struct Edge {
    std::vector<cv::Point2f> points;
    std::vector<cv::Point2f> normals; // at each point, unit length, pointing out of the target
    float clippedShare = 0;           // of the ring's pixels, those with green or blue at 255
};
Edge subpixelEdge(const cv::Mat& bgr, const cv::Mat& target, cv::Point origin, int erosionRadiusPx,
                  EdgeBuffers& buffers, const EdgePrimitives& primitives = kFastEdgePrimitives);

} // namespace rangefinder::vision
