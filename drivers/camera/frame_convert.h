// SPDX-License-Identifier: Apache-2.0
// Turning a Frame into the BGR image the vision code measures.
#pragma once

#include <opencv2/core/mat.hpp>

#include "drivers/camera/frame_source.h"

namespace rangefinder::drivers {

// A BGR (CV_8UC3) image of the frame: the frame's own pixels when it is BGR already (no
// copy), a new image converted from YUYV otherwise.
cv::Mat toBgr(const Frame& frame);

} // namespace rangefinder::drivers
