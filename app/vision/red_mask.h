// SPDX-License-Identifier: Apache-2.0
// The colour stages of the pipeline: camera frame -> HSV -> binary red mask -> eroded mask.
#pragma once

#include <opencv2/core/mat.hpp>

#include "app/vision/settings.h"
#include "base/core/pixel_format.h"

namespace rangefinder::vision {

// Converts a frame to HSV (OpenCV's 0..179 hue) in `hsv`, reusing its buffer. `scratch`
// holds the BGR intermediate of a YUYV frame. Throws std::invalid_argument when the Mat's
// type does not match `format`.
void toHsv(const cv::Mat& frame, core::PixelFormat format, cv::Mat& hsv, cv::Mat& scratch);

// 255 where the pixel is red (either hue band, within the S and V limits), 0 elsewhere.
void redMask(const cv::Mat& hsv, const RedThreshold& red, cv::Mat& mask, cv::Mat& scratch);

// `iterations` erosions with a kernelSize x kernelSize rectangle. Pixels outside the image
// count as set, so a blob cut by the border keeps touching it.
void erodeMask(const cv::Mat& mask, int iterations, int kernelSize, cv::Mat& eroded);

} // namespace rangefinder::vision
