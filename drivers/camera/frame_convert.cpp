// SPDX-License-Identifier: Apache-2.0
// YUYV to BGR with OpenCV (the BT.601 conversion V4L2 cameras use), and back by hand.
#include "drivers/camera/frame_convert.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace rangefinder::drivers {

cv::Mat toBgr(const Frame& frame) {
    if (frame.format == core::PixelFormat::Bgr || frame.image.empty())
        return frame.image;
    cv::Mat bgr;
    cv::cvtColor(frame.image, bgr, cv::COLOR_YUV2BGR_YUYV);
    return bgr;
}

cv::Mat toYuyv(const cv::Mat& bgr) {
    if (bgr.type() != CV_8UC3 || bgr.cols % 2 != 0)
        throw std::invalid_argument("toYuyv: the image must be CV_8UC3 with an even width");
    cv::Mat out(bgr.rows, bgr.cols, CV_8UC2);
    auto clamp = [](double v) { return cv::saturate_cast<uchar>(std::lround(v)); };
    for (int y = 0; y < bgr.rows; ++y) {
        const auto* in = bgr.ptr<cv::Vec3b>(y);
        auto* o = out.ptr<cv::Vec2b>(y);
        for (int x = 0; x < bgr.cols; x += 2) {
            double u = 0, v = 0;
            for (int k = 0; k < 2; ++k) {
                const double b = in[x + k][0], g = in[x + k][1], r = in[x + k][2];
                o[x + k][0] = clamp(16 + 0.257 * r + 0.504 * g + 0.098 * b);
                u += 128 - 0.148 * r - 0.291 * g + 0.439 * b;
                v += 128 + 0.439 * r - 0.368 * g - 0.071 * b;
            }
            o[x][1] = clamp(u / 2);
            o[x + 1][1] = clamp(v / 2);
        }
    }
    return out;
}

} // namespace rangefinder::drivers
