// SPDX-License-Identifier: Apache-2.0
// The shape stage: the connected red components of a mask -> the measured target blob.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "app/vision/edge.h"
#include "app/vision/red_mask.h"
#include "app/vision/settings.h"

namespace rangefinder::vision {

enum class TargetStatus {
    Ok,       // a round red blob wholly inside the frame
    NoTarget, // no red component of at least the minimum area
    CutOff,   // the largest red blob touches the image border (thesis scope item 6)
    NotRound, // the largest red blob is inside the frame but is not a disc
};

std::string_view toString(TargetStatus status); // "ok", "no_target", ...

struct Blob {
    double area = 0;      // pixel count of the component: the thesis' m00
    cv::Point2d centroid; // (m10/m00, m01/m00), pixels
    cv::Rect box;
    bool touchesBorder = false;
    double roundness = 0;           // 4*pi*area / (convex hull perimeter)^2, 0..1
    bool round = false;             // roundness passed the settings' check: a disc
    std::vector<cv::Point> outline; // outer contour of the eroded component
    // Sub-pixel points on the edge of the component before erosion, in pixels (see edge.h);
    // empty when the fit is off or failed. Only the target (status ok) gets them.
    std::vector<cv::Point2f> edge;
    std::vector<cv::Point2f> edgeNormals; // for each edge point, out of the target
};

struct Detection {
    TargetStatus status = TargetStatus::NoTarget;
    // The measured target when status is Ok; otherwise the largest candidate that failed
    // (cut off or not round), or nothing when there is no red at all.
    std::optional<Blob> blob;
    int candidates = 0; // components of at least the minimum area
};

// Finds the target among the connected components (8-connected) of a binary mask: the
// largest component that is big enough, round enough and inside the frame, so a small red
// distractor elsewhere does not add to its area.
Detection findTarget(const cv::Mat& mask, const VisionSettings& settings);

// The whole pipeline for one camera, keeping its intermediate images between frames so a
// stream of frames is processed without allocating.
class TargetDetector {
public:
    explicit TargetDetector(VisionSettings settings = {});

    Detection detect(const cv::Mat& frame, core::PixelFormat format = core::PixelFormat::Bgr);

    const VisionSettings& settings() const { return settings_; }
    const cv::Mat& redMask() const { return mask_; }      // before erosion
    const cv::Mat& erodedMask() const { return eroded_; } // what findTarget measured

private:
    friend Detection findTarget(const cv::Mat&, const VisionSettings&);
    Detection measure(const cv::Mat& mask);

    VisionSettings settings_;
    cv::Mat bgr_, hsv_, mask_, scratch_, eroded_;
    cv::Mat labels_, stats_, centroids_, component_;
    int targetLabel_ = 0; // the label of the measured target in labels_, 0 for none
    EdgeBuffers edgeBuffers_;
};

} // namespace rangefinder::vision
