// SPDX-License-Identifier: Apache-2.0
// The sub-pixel edge of the target before erosion, for stereo centroids and object size.
#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace rangefinder::vision {

// Buffers of subpixelEdge, kept between frames.
struct EdgeBuffers {
    cv::Mat outside, distance, value, ring, ringValue;
};

// The points where the frame crosses halfway between the target and its surroundings, found
// on the rows and columns of pixel centres near the target (linear interpolation between
// neighbours), each with the direction the coverage falls in there (the edge's normal). `labels`
// and `label` select the eroded target (connectedComponents' output), `box` is its bounding box and
// `erosionRadiusPx` how far the erosion moved its edge in.
//
// Halfway is taken in linear light (the sRGB curve undone) on green + blue, where ruby red and
// paper differ most, between the target's level and its surroundings' (a ring a few pixels
// outside the un-eroded target, averaged locally so an uneven light does not tilt the edge):
// a pixel half covered by the target is then at 0.5 whatever the light, the white balance or
// the blur (a symmetric blur moves a straight edge's halfway line nowhere). The red mask's
// edge is biased instead: a pixel needs about 90 % red to pass S >= 131. Empty when the target
// does not stand out from its surroundings.
struct Edge {
    std::vector<cv::Point2f> points;
    std::vector<cv::Point2f> normals; // at each point, unit length, pointing out of the target
};
Edge subpixelEdge(const cv::Mat& bgr, const cv::Mat& labels, int label, cv::Rect box,
                  int erosionRadiusPx, EdgeBuffers& buffers);

} // namespace rangefinder::vision
