// SPDX-License-Identifier: Apache-2.0
// HSV conversion, two-band red threshold and erosion, each writing into a caller's buffer.
#include "app/vision/red_mask.h"

#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace rangefinder::vision {

void toHsv(const cv::Mat& frame, core::PixelFormat format, cv::Mat& hsv, cv::Mat& scratch) {
    if (frame.empty())
        throw std::invalid_argument("toHsv: empty frame");
    switch (format) {
    case core::PixelFormat::Bgr:
        if (frame.type() != CV_8UC3)
            throw std::invalid_argument("toHsv: a BGR frame must be CV_8UC3");
        cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
        return;
    case core::PixelFormat::Yuyv:
        if (frame.type() != CV_8UC2 || frame.cols % 2 != 0)
            throw std::invalid_argument("toHsv: a YUYV frame must be CV_8UC2 with an even width");
        cv::cvtColor(frame, scratch, cv::COLOR_YUV2BGR_YUYV);
        cv::cvtColor(scratch, hsv, cv::COLOR_BGR2HSV);
        return;
    }
    throw std::invalid_argument("toHsv: unknown pixel format");
}

void redMask(const cv::Mat& hsv, const RedThreshold& red, cv::Mat& mask, cv::Mat& scratch) {
    cv::inRange(hsv, cv::Scalar(red.hueLowMin, red.satMin, red.valMin),
                cv::Scalar(red.hueLowMax, red.satMax, red.valMax), mask);
    cv::inRange(hsv, cv::Scalar(red.hueHighMin, red.satMin, red.valMin),
                cv::Scalar(red.hueHighMax, red.satMax, red.valMax), scratch);
    cv::bitwise_or(mask, scratch, mask);
}

void erodeMask(const cv::Mat& mask, int iterations, int kernelSize, cv::Mat& eroded) {
    if (iterations <= 0) {
        mask.copyTo(eroded);
        return;
    }
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {kernelSize, kernelSize});
    // The default border value of erode is "+infinity": the outside never erodes a blob.
    cv::erode(mask, eroded, kernel, {-1, -1}, iterations);
}

} // namespace rangefinder::vision
