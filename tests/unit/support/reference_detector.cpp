// SPDX-License-Identifier: Apache-2.0
// The reference detector: each rule of docs/method.md 1 as whole-frame OpenCV steps.
#include "tests/unit/support/reference_detector.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace rangefinder::test {

void erodeMask(const cv::Mat& mask, int iterations, int kernelSize, cv::Mat& eroded) {
    if (iterations <= 0) {
        mask.copyTo(eroded);
        return;
    }
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {kernelSize, kernelSize});
    // The default border value of erode is "+infinity": the outside never erodes a blob.
    cv::erode(mask, eroded, kernel, {-1, -1}, iterations);
}

namespace {

// How far the erosion moved the mask's edge in, in chessboard distance: r = n (k - 1) / 2.
int erosionDepth(const vision::VisionSettings& s) {
    return std::max(s.erodeIterations, 0) * ((s.erodeKernelSize - 1) / 2);
}

// docs/method.md 1.5: the box's first or last row or column within the margin of the frame's.
bool touchesBorder(cv::Rect box, cv::Size frame, int margin) {
    const int right = box.x + box.width - 1, bottom = box.y + box.height - 1;
    return box.x <= margin || box.y <= margin || right >= frame.width - 1 - margin ||
           bottom >= frame.height - 1 - margin;
}

// docs/method.md 1.6: 4 pi A / P^2 with A the area the outline encloses and P the perimeter of
// its convex hull, at most 1.
double roundness(const std::vector<cv::Point>& outline) {
    std::vector<cv::Point> hull;
    cv::convexHull(outline, hull);
    const double perimeter = cv::arcLength(hull, true);
    const double area = std::abs(cv::moments(outline).m00);
    if (perimeter <= 0)
        return 0;
    return std::min(1.0, 4 * std::numbers::pi * area / (perimeter * perimeter));
}

// The edge (docs/method.md 1, "the sub-pixel edge"), on a region of the frame that holds every
// pixel the rule reads: the target's box grown by r + 7.
struct EdgeInput {
    cv::Mat bgr;    // the frame's pixels
    cv::Mat target; // 255 on the eroded target
    cv::Point origin;
    int depth = 0; // r
};

constexpr float kMinContrast = 0.05f;

// sRGB code -> linear light (IEC 61966-2-1), one float per code.
const cv::Mat& linearLight() {
    static const cv::Mat lut = [] {
        cv::Mat t(1, 256, CV_32F);
        for (int i = 0; i < 256; ++i) {
            const double c = i / 255.0;
            t.at<float>(i) =
                static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
        }
        return t;
    }();
    return lut;
}

cv::Mat greenPlusBlue(const cv::Mat& bgr) {
    cv::Mat linear;
    cv::LUT(bgr, linearLight(), linear);
    cv::Mat channels[3];
    cv::split(linear, channels);
    return channels[0] + channels[1];
}

// The sum of `value` over the set pixels of `mask` divided by their count; false for none.
bool meanOver(const cv::Mat& value, const cv::Mat& mask, float& mean) {
    const int count = cv::countNonZero(mask);
    if (count == 0)
        return false;
    cv::Mat masked = cv::Mat::zeros(value.size(), CV_32F);
    value.copyTo(masked, mask);
    mean = static_cast<float>(cv::sum(masked)[0] / double(count));
    return true;
}

struct Zones {
    cv::Mat near, ring; // 255/0: d <= r + 3; r + 3 < d <= r + 6
};

Zones zones(const cv::Mat& target, int depth) {
    cv::Mat distance;
    cv::distanceTransform(target == 0, distance, cv::DIST_C, 3, CV_32F);
    const auto nearPx = static_cast<float>(depth + 3), ringPx = static_cast<float>(depth + 6);
    return {distance <= nearPx, (distance > nearPx) & (distance <= ringPx)};
}

float clippedShare(const cv::Mat& bgr, const cv::Mat& ring) {
    cv::Mat channels[3];
    cv::split(bgr, channels);
    const cv::Mat clipped = ((channels[0] == 255) | (channels[1] == 255)) & ring;
    return static_cast<float>(double(cv::countNonZero(clipped)) / double(cv::countNonZero(ring)));
}

// Coverage less one half: (out - v) / (out (1 - inside / around)) - 1/2, with out the mean of
// the ring's pixels within the (2 (r + 7) + 1)^2 window, or `around` where it holds none.
cv::Mat coverage(const cv::Mat& value, const cv::Mat& ring, int depth, float inside, float around) {
    cv::Mat ring01, ringValue, sum, count;
    ring.convertTo(ring01, CV_32F, 1.0 / 255);
    cv::multiply(ring01, value, ringValue);
    const int window = 2 * (depth + 7) + 1;
    cv::boxFilter(ringValue, sum, CV_32F, {window, window}, {-1, -1}, false, cv::BORDER_CONSTANT);
    cv::boxFilter(ring01, count, CV_32F, {window, window}, {-1, -1}, false, cv::BORDER_CONSTANT);
    const float scale = 1 - inside / around;
    cv::Mat out(value.size(), CV_32F);
    for (int y = 0; y < value.rows; ++y)
        for (int x = 0; x < value.cols; ++x) {
            const float n = count.at<float>(y, x);
            const float level = n > 0.5f ? sum.at<float>(y, x) / n : around;
            out.at<float>(y, x) = (level - value.at<float>(y, x)) / (level * scale) - 0.5f;
        }
    return out;
}

// The crossings of coverage one half between near pixels side by side, then one above the
// other, row by row; each with the coverage's gradient (central differences within the
// frame), interpolated to it, made unit and turned out of the target.
void crossings(const cv::Mat& c, const cv::Mat& near, cv::Point origin, vision::Blob& blob) {
    auto at = [&](int x, int y) {
        return c.at<float>(std::clamp(y, 0, c.rows - 1), std::clamp(x, 0, c.cols - 1));
    };
    auto gradient = [&](int x, int y) {
        return cv::Point2f(at(x + 1, y) - at(x - 1, y), at(x, y + 1) - at(x, y - 1));
    };
    auto add = [&](int x, int y, int dx, int dy) {
        const float a = at(x, y), b = at(x + dx, y + dy);
        if (!near.at<uchar>(y + dy, x + dx) || (a >= 0) == (b >= 0))
            return;
        const float t = a / (a - b);
        blob.edge.emplace_back(float(origin.x + x) + t * float(dx),
                               float(origin.y + y) + t * float(dy));
        const cv::Point2f g = (1 - t) * gradient(x, y) + t * gradient(x + dx, y + dy);
        const float norm = std::hypot(g.x, g.y);
        blob.edgeNormals.push_back(norm > 0 ? -g / norm : cv::Point2f(0, 0));
    };
    for (int y = 0; y < c.rows; ++y)
        for (int x = 0; x < c.cols; ++x) {
            if (!near.at<uchar>(y, x))
                continue;
            if (x + 1 < c.cols)
                add(x, y, 1, 0);
            if (y + 1 < c.rows)
                add(x, y, 0, 1);
        }
}

void subpixelEdge(const EdgeInput& in, vision::Blob& blob) {
    const Zones z = zones(in.target, in.depth);
    const cv::Mat value = greenPlusBlue(in.bgr);
    float inside = 0, around = 0;
    if (!meanOver(value, in.target, inside) || !meanOver(value, z.ring, around) ||
        std::abs(around - inside) < kMinContrast)
        return;
    blob.edgeClippedShare = clippedShare(in.bgr, z.ring);
    crossings(coverage(value, z.ring, in.depth, inside, around), z.near, in.origin, blob);
}

} // namespace

ReferenceDetector::ReferenceDetector(vision::VisionSettings settings) : settings_(settings) {}

vision::Detection ReferenceDetector::detect(const cv::Mat& frame, core::PixelFormat format) {
    classify(frame, format);
    erodeMask(mask_, settings_.erodeIterations, settings_.erodeKernelSize, eroded_);
    findComponents();
    vision::Detection detection;
    detection.candidates = int(components_.size());
    for (const Component& c : components_) {
        vision::Blob blob = measure(c, frame.size());
        const bool shapeOk = blob.round || settings_.targetShape == vision::TargetShape::Any;
        if (!blob.touchesBorder && shapeOk) {
            if (settings_.subpixelEdge)
                fitEdge(blob, c.label);
            detection.status = vision::TargetStatus::Ok;
            detection.blob = std::move(blob);
            return detection;
        }
        if (!detection.blob) { // the largest candidate says why there is no target
            detection.status =
                blob.touchesBorder ? vision::TargetStatus::CutOff : vision::TargetStatus::NotRound;
            detection.blob = std::move(blob);
        }
    }
    return detection;
}

// docs/method.md 1.1-1.2: HSV of the BGR pixels; red is either hue band within S and V.
void ReferenceDetector::classify(const cv::Mat& frame, core::PixelFormat format) {
    CV_Assert(!frame.empty());
    if (format == core::PixelFormat::Yuyv) {
        CV_Assert(frame.type() == CV_8UC2 && frame.cols % 2 == 0);
        cv::cvtColor(frame, bgr_, cv::COLOR_YUV2BGR_YUYV);
    } else {
        CV_Assert(frame.type() == CV_8UC3);
        bgr_ = frame;
    }
    cv::cvtColor(bgr_, hsv_, cv::COLOR_BGR2HSV);
    const vision::RedThreshold& r = settings_.red;
    cv::inRange(hsv_, cv::Scalar(r.hueLowMin, r.satMin, r.valMin),
                cv::Scalar(r.hueLowMax, r.satMax, r.valMax), mask_);
    cv::inRange(hsv_, cv::Scalar(r.hueHighMin, r.satMin, r.valMin),
                cv::Scalar(r.hueHighMax, r.satMax, r.valMax), band_);
    mask_ |= band_;
}

// docs/method.md 1.4: the 8-connected components of at least the minimum area, largest first,
// those of equal area in the order OpenCV labels them.
void ReferenceDetector::findComponents() {
    const int count = cv::connectedComponentsWithStats(eroded_, labels_, stats_, centroids_, 8,
                                                       CV_32S, cv::CCL_DEFAULT);
    components_.clear();
    for (int label = 1; label < count; ++label) {
        const int area = stats_.at<int>(label, cv::CC_STAT_AREA);
        if (area < settings_.minAreaPx)
            continue;
        components_.push_back(
            {label,
             area,
             {centroids_.at<double>(label, 0), centroids_.at<double>(label, 1)},
             {stats_.at<int>(label, cv::CC_STAT_LEFT), stats_.at<int>(label, cv::CC_STAT_TOP),
              stats_.at<int>(label, cv::CC_STAT_WIDTH),
              stats_.at<int>(label, cv::CC_STAT_HEIGHT)}});
    }
    std::stable_sort(components_.begin(), components_.end(),
                     [](const Component& a, const Component& b) { return a.area > b.area; });
}

// docs/method.md 1.4-1.6: moments, border contact, the outline and its roundness.
vision::Blob ReferenceDetector::measure(const Component& c, cv::Size frame) {
    vision::Blob blob;
    blob.area = c.area;
    blob.centroid = c.centroid;
    blob.box = c.box;
    blob.touchesBorder = touchesBorder(c.box, frame, settings_.borderMarginPx);
    // The component's own pixels with a frame of background around them, so the contour of a
    // blob on the border is traced as well.
    const cv::Rect roi = cv::Rect(c.box.x - 1, c.box.y - 1, c.box.width + 2, c.box.height + 2) &
                         cv::Rect({0, 0}, frame);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(labels_(roi) == c.label, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE,
                     roi.tl());
    CV_Assert(contours.size() == 1); // one 8-connected component, one outer contour
    blob.outline = std::move(contours.front());
    blob.roundness = roundness(blob.outline);
    blob.round = blob.roundness >= settings_.minRoundness;
    return blob;
}

void ReferenceDetector::fitEdge(vision::Blob& blob, int label) {
    const int depth = erosionDepth(settings_);
    const int grow = depth + 7;
    const cv::Rect region = cv::Rect(blob.box.x - grow, blob.box.y - grow,
                                     blob.box.width + 2 * grow, blob.box.height + 2 * grow) &
                            cv::Rect({0, 0}, labels_.size());
    subpixelEdge({bgr_(region), labels_(region) == label, region.tl(), depth}, blob);
}

} // namespace rangefinder::test
