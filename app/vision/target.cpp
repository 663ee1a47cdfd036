// SPDX-License-Identifier: Apache-2.0
// Connected components of the red mask, their roundness and border contact, and the choice
// of the target among them.
#include "app/vision/target.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace rangefinder::vision {

std::string_view toString(TargetStatus status) {
    switch (status) {
    case TargetStatus::Ok:
        return "ok";
    case TargetStatus::NoTarget:
        return "no_target";
    case TargetStatus::CutOff:
        return "target_cut_off";
    case TargetStatus::NotRound:
        return "not_round";
    }
    return "unknown";
}

TargetDetector::TargetDetector(VisionSettings settings) : settings_(settings) {}

Detection TargetDetector::detect(const cv::Mat& frame, core::PixelFormat format) {
    toHsv(frame, format, hsv_, bgr_);
    vision::redMask(hsv_, settings_.red, mask_, scratch_);
    erodeMask(mask_, settings_.erodeIterations, settings_.erodeKernelSize, eroded_);
    Detection detection = measure(eroded_);
    if (settings_.subpixelEdge && detection.status == TargetStatus::Ok) {
        Edge edge =
            subpixelEdge(format == core::PixelFormat::Bgr ? frame : bgr_, labels_, targetLabel_,
                         detection.blob->box,
                         settings_.erodeIterations * (settings_.erodeKernelSize / 2), edgeBuffers_);
        detection.blob->edge = std::move(edge.points);
        detection.blob->edgeNormals = std::move(edge.normals);
    }
    return detection;
}

Detection findTarget(const cv::Mat& mask, const VisionSettings& settings) {
    TargetDetector detector(settings);
    return detector.measure(mask);
}

Detection TargetDetector::measure(const cv::Mat& mask) {
    const int count = cv::connectedComponentsWithStats(mask, labels_, stats_, centroids_, 8, CV_32S,
                                                       cv::CCL_DEFAULT);
    std::vector<int> candidates;
    for (int label = 1; label < count; ++label)
        if (stats_.at<int>(label, cv::CC_STAT_AREA) >= settings_.minAreaPx)
            candidates.push_back(label);
    std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
        return stats_.at<int>(a, cv::CC_STAT_AREA) > stats_.at<int>(b, cv::CC_STAT_AREA);
    });

    Detection detection;
    detection.candidates = static_cast<int>(candidates.size());
    const cv::Rect frame(0, 0, mask.cols, mask.rows);
    const int margin = settings_.borderMarginPx;

    auto describe = [&](int label) {
        Blob blob;
        blob.area = stats_.at<int>(label, cv::CC_STAT_AREA);
        blob.centroid = {centroids_.at<double>(label, 0), centroids_.at<double>(label, 1)};
        blob.box = {stats_.at<int>(label, cv::CC_STAT_LEFT), stats_.at<int>(label, cv::CC_STAT_TOP),
                    stats_.at<int>(label, cv::CC_STAT_WIDTH),
                    stats_.at<int>(label, cv::CC_STAT_HEIGHT)};
        blob.touchesBorder = blob.box.x <= margin || blob.box.y <= margin ||
                             blob.box.br().x >= frame.width - margin ||
                             blob.box.br().y >= frame.height - margin;
        // The component alone, with a one-pixel frame so its contour closes.
        const cv::Rect roi = (blob.box + cv::Size(2, 2) - cv::Point(1, 1)) & frame;
        cv::compare(labels_(roi), label, component_, cv::CMP_EQ);
        std::vector<std::vector<cv::Point>> contours;
        cv::findContours(component_, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, roi.tl());
        if (!contours.empty()) {
            blob.outline = std::move(*std::max_element(
                contours.begin(), contours.end(),
                [](const auto& a, const auto& b) { return a.size() < b.size(); }));
            std::vector<cv::Point> hull;
            cv::convexHull(blob.outline, hull);
            // Contour area (not hull area) so a concave blob scores low as well; hull
            // perimeter so the staircase of a digitised edge does not.
            const double perimeter = cv::arcLength(hull, true);
            const double area = cv::contourArea(blob.outline);
            if (perimeter > 0)
                blob.roundness =
                    std::clamp(4 * std::numbers::pi * area / (perimeter * perimeter), 0.0, 1.0);
        }
        return blob;
    };

    targetLabel_ = 0;
    for (const int label : candidates) {
        Blob blob = describe(label);
        blob.round = blob.roundness >= settings_.minRoundness;
        if (!blob.touchesBorder && (blob.round || settings_.targetShape == TargetShape::Any)) {
            detection.status = TargetStatus::Ok;
            detection.blob = std::move(blob);
            targetLabel_ = label;
            return detection;
        }
        if (!detection.blob) { // the largest candidate explains a failure
            detection.status = blob.touchesBorder ? TargetStatus::CutOff : TargetStatus::NotRound;
            detection.blob = std::move(blob);
        }
    }
    return detection;
}

} // namespace rangefinder::vision
