// SPDX-License-Identifier: Apache-2.0
// Synthetic frames for the unit tests.
#include "tests/unit/support/synth.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace rangefinder::test {

cv::Mat paper(cv::Size size) {
    return cv::Mat(size, CV_8UC3, kPaper);
}

void drawDisc(cv::Mat& frame, cv::Point2d centre, double radius, const cv::Scalar& bgr) {
    constexpr int kShift = 4; // 1/16 pixel
    const double scale = 1 << kShift;
    cv::circle(frame, {int(std::lround(centre.x * scale)), int(std::lround(centre.y * scale))},
               int(std::lround(radius * scale)), bgr, cv::FILLED, cv::LINE_AA, kShift);
}

cv::Mat toYuyv(const cv::Mat& bgr) {
    CV_Assert(bgr.type() == CV_8UC3 && bgr.cols % 2 == 0);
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

} // namespace rangefinder::test
