// SPDX-License-Identifier: Apache-2.0
// The tests' reference detector: docs/method.md section 1 written again with OpenCV alone.
#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>

#include "app/vision/settings.h"
#include "app/vision/target.h"
#include "base/core/pixel_format.h"

namespace rangefinder::test {

// `iterations` erosions with a kernelSize x kernelSize rectangle (cv::erode). Pixels outside
// the image count as set, so a blob cut by the border keeps touching it.
void erodeMask(const cv::Mat& mask, int iterations, int kernelSize, cv::Mat& eroded);

// The method's text (docs/method.md 1: colour, erosion, components, choice, status, edge)
// implemented from the page, not from app/vision: it shares only the settings and the result
// types (vision::Detection, vision::Blob) with the product and calls none of its functions,
// so a fault in the product's target choice, roundness, status words or edge shows up as a
// difference. Whole-frame OpenCV steps: cvtColor (YUYV through BGR), inRange on both hue
// bands, cv::erode, connectedComponentsWithStats, findContours, convexHull, moments,
// distanceTransform, LUT and boxFilter.
class ReferenceDetector {
public:
    explicit ReferenceDetector(vision::VisionSettings settings = {});

    vision::Detection detect(const cv::Mat& frame,
                             core::PixelFormat format = core::PixelFormat::Bgr);

    const cv::Mat& redMask() const { return mask_; }
    const cv::Mat& erodedMask() const { return eroded_; }

private:
    struct Component {
        int label = 0;
        int area = 0;
        cv::Point2d centroid;
        cv::Rect box;
    };

    void classify(const cv::Mat& frame, core::PixelFormat format);
    void findComponents();
    vision::Blob measure(const Component& c, cv::Size frame);
    void fitEdge(vision::Blob& blob, int label);

    vision::VisionSettings settings_;
    cv::Mat bgr_, hsv_, mask_, band_, eroded_, labels_, stats_, centroids_;
    std::vector<Component> components_; // of at least the minimum area, largest first
};

} // namespace rangefinder::test
