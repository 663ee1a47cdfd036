// SPDX-License-Identifier: Apache-2.0
// The detector as it was before the fused one (issue 15), all OpenCV: the tests' reference.
#pragma once

#include <opencv2/core/mat.hpp>

#include "app/vision/target.h"

namespace rangefinder::test {

// `iterations` erosions with a kernelSize x kernelSize rectangle (cv::erode). Pixels outside
// the image count as set, so a blob cut by the border keeps touching it.
void erodeMask(const cv::Mat& mask, int iterations, int kernelSize, cv::Mat& eroded);

// cvtColor to HSV (YUYV through BGR), redMask, erodeMask, connectedComponentsWithStats
// (8-connected, CCL_DEFAULT), vision::chooseTarget and the edge on the full BGR frame with
// distanceTransform and boxFilter. The fused vision::TargetDetector must give exactly what
// this gives.
class ReferenceDetector {
public:
    explicit ReferenceDetector(vision::VisionSettings settings = {});

    vision::Detection detect(const cv::Mat& frame,
                             core::PixelFormat format = core::PixelFormat::Bgr);

    const cv::Mat& redMask() const { return mask_; }
    const cv::Mat& erodedMask() const { return eroded_; }

private:
    // Component i is OpenCV's label i + 1.
    class Labels final : public vision::ComponentImage {
    public:
        void draw(int index, cv::Rect roi, cv::Mat& mask) const override;
        cv::Mat labels;
    };

    vision::VisionSettings settings_;
    cv::Mat bgr_, hsv_, mask_, scratch_, eroded_, stats_, centroids_;
    Labels labels_;
    std::vector<vision::ComponentStats> components_;
    vision::ChoiceBuffers choiceBuffers_;
    vision::EdgeBuffers edgeBuffers_;
};

} // namespace rangefinder::test
