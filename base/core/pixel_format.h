// SPDX-License-Identifier: Apache-2.0
// How the bytes of a camera frame are laid out, as the drivers deliver and vision reads them.
#pragma once

namespace rangefinder::core {

// OpenCV's BGR (CV_8UC3, what imread gives and MJPEG decodes to) or packed YUYV 4:2:2
// (CV_8UC2, one Y and one alternating U/V per pixel: V4L2_PIX_FMT_YUYV).
enum class PixelFormat { Bgr, Yuyv };

} // namespace rangefinder::core
