// SPDX-License-Identifier: Apache-2.0
// Synthetic frames for the unit tests.
#include "tests/unit/support/synth.h"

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

} // namespace rangefinder::test
