// SPDX-License-Identifier: Apache-2.0
// YUYV to BGR with OpenCV (the BT.601 conversion V4L2 cameras use).
#include "drivers/camera/frame_convert.h"

#include <opencv2/imgproc.hpp>

namespace rangefinder::drivers {

cv::Mat toBgr(const Frame& frame) {
    if (frame.format == core::PixelFormat::Bgr || frame.image.empty())
        return frame.image;
    cv::Mat bgr;
    cv::cvtColor(frame.image, bgr, cv::COLOR_YUV2BGR_YUYV);
    return bgr;
}

} // namespace rangefinder::drivers
