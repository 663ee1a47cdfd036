// SPDX-License-Identifier: Apache-2.0
// HSV conversion and the two-band red threshold, each writing into a caller's buffer.
#include "app/vision/red_mask.h"

#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace rangefinder::vision {

void requireFrame(const cv::Mat& frame, core::PixelFormat format) {
    if (frame.empty())
        throw std::invalid_argument("empty frame");
    switch (format) {
    case core::PixelFormat::Bgr:
        if (frame.type() != CV_8UC3)
            throw std::invalid_argument("a BGR frame must be CV_8UC3");
        return;
    case core::PixelFormat::Yuyv:
        if (frame.type() != CV_8UC2 || frame.cols % 2 != 0)
            throw std::invalid_argument("a YUYV frame must be CV_8UC2 with an even width");
        return;
    }
    throw std::invalid_argument("unknown pixel format");
}

void toHsv(const cv::Mat& frame, core::PixelFormat format, cv::Mat& hsv, cv::Mat& scratch) {
    requireFrame(frame, format);
    if (format == core::PixelFormat::Bgr) {
        cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
        return;
    }
    cv::cvtColor(frame, scratch, cv::COLOR_YUV2BGR_YUYV);
    cv::cvtColor(scratch, hsv, cv::COLOR_BGR2HSV);
}

void redMask(const cv::Mat& hsv, const RedThreshold& red, cv::Mat& mask, cv::Mat& scratch) {
    cv::inRange(hsv, cv::Scalar(red.hueLowMin, red.satMin, red.valMin),
                cv::Scalar(red.hueLowMax, red.satMax, red.valMax), mask);
    cv::inRange(hsv, cv::Scalar(red.hueHighMin, red.satMin, red.valMin),
                cv::Scalar(red.hueHighMax, red.satMax, red.valMax), scratch);
    cv::bitwise_or(mask, scratch, mask);
}

} // namespace rangefinder::vision
