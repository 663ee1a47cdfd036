// SPDX-License-Identifier: Apache-2.0
// The colour rule of the pipeline: camera frame -> HSV -> binary red mask, with OpenCV.
#pragma once

#include <opencv2/core/mat.hpp>

#include "app/vision/settings.h"
#include "base/core/pixel_format.h"

namespace rangefinder::vision {

// Throws std::invalid_argument, saying what is wrong, unless `frame` is a non-empty image of
// `format` (BGR: CV_8UC3; YUYV: CV_8UC2 with an even width).
void requireFrame(const cv::Mat& frame, core::PixelFormat format);

// Converts a frame to HSV (OpenCV's 0..179 hue) in `hsv`, reusing its buffer. `scratch`
// holds the BGR intermediate of a YUYV frame. Throws as requireFrame.
void toHsv(const cv::Mat& frame, core::PixelFormat format, cv::Mat& hsv, cv::Mat& scratch);

// 255 where the pixel is red (either hue band, within the S and V limits), 0 elsewhere. The
// one definition of "red": the fused detector's table (red_table.h) is built with it.
void redMask(const cv::Mat& hsv, const RedThreshold& red, cv::Mat& mask, cv::Mat& scratch);

} // namespace rangefinder::vision
