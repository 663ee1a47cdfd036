// SPDX-License-Identifier: Apache-2.0
// The choice of the target among the red components (roundness, border contact), its edge.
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

namespace {

// A component's box, border contact and roundness (from the contour of its own pixels).
Blob describe(const ComponentStats& c, int index, const ComponentImage& image, cv::Size size,
              const VisionSettings& settings, cv::Mat& component) {
    Blob blob;
    blob.area = c.area;
    blob.centroid = c.centroid;
    blob.box = c.box;
    const int margin = settings.borderMarginPx;
    blob.touchesBorder = blob.box.x <= margin || blob.box.y <= margin ||
                         blob.box.br().x >= size.width - margin ||
                         blob.box.br().y >= size.height - margin;
    // The component alone, with a one-pixel frame so its contour closes.
    const cv::Rect roi = (blob.box + cv::Size(2, 2) - cv::Point(1, 1)) & cv::Rect({0, 0}, size);
    image.draw(index, roi, component);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(component, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, roi.tl());
    if (contours.empty())
        return blob;
    blob.outline = std::move(
        *std::max_element(contours.begin(), contours.end(),
                          [](const auto& a, const auto& b) { return a.size() < b.size(); }));
    std::vector<cv::Point> hull;
    cv::convexHull(blob.outline, hull);
    // Contour area (not hull area) so a concave blob scores low as well; hull perimeter so
    // the staircase of a digitised edge does not.
    const double perimeter = cv::arcLength(hull, true);
    const double area = cv::contourArea(blob.outline);
    if (perimeter > 0)
        blob.roundness =
            std::clamp(4 * std::numbers::pi * area / (perimeter * perimeter), 0.0, 1.0);
    return blob;
}

} // namespace

Choice chooseTarget(std::span<const ComponentStats> components, const ComponentImage& image,
                    cv::Size frame, const VisionSettings& settings, ChoiceBuffers& buffers) {
    std::vector<int>& candidates = buffers.candidates;
    candidates.clear();
    for (int i = 0; i < int(components.size()); ++i)
        if (components[i].area >= settings.minAreaPx)
            candidates.push_back(i);
    std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
        return components[a].area != components[b].area
                   ? components[a].area > components[b].area
                   : a < b; // equal areas in label order (docs/method.md 1.4)
    });

    Choice choice;
    Detection& detection = choice.detection;
    detection.candidates = static_cast<int>(candidates.size());
    for (const int i : candidates) {
        Blob blob = describe(components[i], i, image, frame, settings, buffers.component);
        blob.round = blob.roundness >= settings.minRoundness;
        if (!blob.touchesBorder && (blob.round || settings.targetShape == TargetShape::Any)) {
            detection.status = TargetStatus::Ok;
            detection.blob = std::move(blob);
            choice.target = i;
            return choice;
        }
        if (!detection.blob) { // the largest candidate explains a failure
            detection.status = blob.touchesBorder ? TargetStatus::CutOff : TargetStatus::NotRound;
            detection.blob = std::move(blob);
        }
    }
    return choice;
}

void addEdge(Blob& blob, const cv::Mat& bgr, cv::Rect region, const ComponentImage& image,
             int target, const VisionSettings& settings, EdgeBuffers& buffers,
             const EdgePrimitives& primitives) {
    image.draw(target, region, buffers.target);
    Edge edge = subpixelEdge(bgr, buffers.target, region.tl(),
                             erosionRadius(settings.erodeIterations, settings.erodeKernelSize),
                             buffers, primitives);
    blob.edge = std::move(edge.points);
    blob.edgeNormals = std::move(edge.normals);
    blob.edgeClippedShare = edge.clippedShare;
}

} // namespace rangefinder::vision
