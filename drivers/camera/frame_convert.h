// SPDX-License-Identifier: Apache-2.0
// Between a Frame's YUYV and BGR: the BGR image to record or show, YUYV as a camera sends it.
#pragma once

#include <opencv2/core/mat.hpp>

#include "drivers/camera/frame_source.h"

namespace rangefinder::drivers {

// A BGR (CV_8UC3) image of the frame: the frame's own pixels when it is BGR already (no
// copy), a new image converted from YUYV otherwise.
cv::Mat toBgr(const Frame& frame);

// Packs a BGR image (CV_8UC3, even width) into YUYV 4:2:2 (CV_8UC2) as a UVC camera sends it:
// BT.601 limited range, each pair of pixels with the mean of their chroma. For replaying
// recorded frames as a YUYV camera (OpenCV has no BGR->YUYV conversion). Throws
// std::invalid_argument for another type or an odd width.
cv::Mat toYuyv(const cv::Mat& bgr);

} // namespace rangefinder::drivers
