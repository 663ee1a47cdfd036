// SPDX-License-Identifier: Apache-2.0
// The shape stage: the red components of a frame -> the measured target blob; the detector.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "app/vision/bit_mask.h"
#include "app/vision/components.h"
#include "app/vision/edge.h"
#include "app/vision/red_mask.h"
#include "app/vision/red_table.h"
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
    float edgeClippedShare = 0;           // Edge::clippedShare: how far to trust the edge's area
};

struct Detection {
    TargetStatus status = TargetStatus::NoTarget;
    // The measured target when status is Ok; otherwise the largest candidate that failed
    // (cut off or not round), or nothing when there is no red at all.
    std::optional<Blob> blob;
    int candidates = 0; // components of at least the minimum area
};

// The buffers of chooseTarget, kept between frames.
struct ChoiceBuffers {
    std::vector<int> candidates;
    cv::Mat component;
};

struct Choice {
    Detection detection;
    int target = -1; // the index of the measured target in the components, -1 for none
};

// Finds the target among the connected components (8-connected, in OpenCV's label order) of
// the eroded mask of a frame of size `frame`: the largest component that is big enough, round
// enough and inside the frame, so a small red distractor elsewhere does not add to its area.
// Roundness is measured, on the component's own pixels inside its box, only for the
// candidates looked at until the target is found.
Choice chooseTarget(std::span<const ComponentStats> components, const ComponentImage& image,
                    cv::Size frame, const VisionSettings& settings, ChoiceBuffers& buffers);

// The sub-pixel edge of the chosen target, fitted in the region edgeRegion gives: `bgr` is the
// frame's BGR pixels there, and the target is drawn from `image`.
void addEdge(Blob& blob, const cv::Mat& bgr, cv::Rect region, const ComponentImage& image,
             int target, const VisionSettings& settings, EdgeBuffers& buffers,
             const EdgePrimitives& primitives = kFastEdgePrimitives);

// The whole pipeline for one camera, fused: one pass over the camera's own pixels (YUYV or
// BGR) through a RedTable, the erosion on bit rows, run-length labelling, then chooseTarget.
// It gives exactly what the method's OpenCV reference gives (tests/unit/support/
// reference_detector.h, written from docs/method.md; the property test holds it to that),
// keeps its buffers between frames and allocates nothing per frame but the found blob's
// outline and edge.
class TargetDetector {
public:
    explicit TargetDetector(VisionSettings settings = {});

    // Throws std::invalid_argument when the frame does not match `format` (requireFrame).
    Detection detect(const cv::Mat& frame, core::PixelFormat format = core::PixelFormat::Bgr);

    const VisionSettings& settings() const { return settings_; }
    // New settings; the red tables are made again when the thresholds change.
    void setSettings(const VisionSettings& settings);
    // Uses `table` for frames of its format (its thresholds are not checked): for tests.
    void useTable(std::shared_ptr<const RedTable> table);

    // The last frame's masks, drawn as CV_8U images (for tests and debugging, not per frame).
    cv::Mat redMask() const { return mask_.toMat(); }      // before erosion
    cv::Mat erodedMask() const { return eroded_.toMat(); } // what chooseTarget measured

private:
    const RedTable& table(core::PixelFormat format);
    void classify(const cv::Mat& frame, const RedTable& table);
    void fitEdge(Blob& blob, const cv::Mat& frame, core::PixelFormat format, int target);

    VisionSettings settings_;
    std::shared_ptr<const RedTable> tables_[2]; // BGR, YUYV: made at the first frame of each
    BitMask mask_, eroded_, scratch_;
    ComponentLabeller labeller_;
    ChoiceBuffers choiceBuffers_;
    cv::Mat bgr_; // the edge region of a YUYV frame, converted
    EdgeBuffers edgeBuffers_;
};

} // namespace rangefinder::vision
