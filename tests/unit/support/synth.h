// SPDX-License-Identifier: Apache-2.0
// Synthetic camera frames for unit tests: paper background, anti-aliased discs, YUYV.
#pragma once

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "drivers/camera/frame_convert.h"

namespace rangefinder::test {

// Colours as BGR.
inline const cv::Scalar kRuby{34, 26, 134};    // RAL 3003 ruby red, RGB 134,26,34
inline const cv::Scalar kOrange{0, 140, 255};  // hue ~16 in OpenCV units: outside both bands
inline const cv::Scalar kShadow{12, 9, 35};    // dark red in deep shadow: V 35 < 40
inline const cv::Scalar kDimRuby{20, 15, 70};  // the disc in a room a quarter as bright: V 70
inline const cv::Scalar kPaper{228, 236, 240}; // off-white paper

// A 640x480 (or `size`) frame of plain paper.
cv::Mat paper(cv::Size size = {640, 480});

// Draws a filled disc with anti-aliased edges at a sub-pixel centre (1/16 px).
void drawDisc(cv::Mat& frame, cv::Point2d centre, double radius, const cv::Scalar& bgr);

// Packs a BGR frame into YUYV 4:2:2 (BT.601 limited range, as UVC cameras send it).
using drivers::toYuyv;

} // namespace rangefinder::test
