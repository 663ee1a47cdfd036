// SPDX-License-Identifier: Apache-2.0
// The OpenCV reference detector: whole-frame Mats at every stage, as the product did before.
#include "tests/unit/support/reference_detector.h"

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

// The edge's zones from the chessboard distance transform of the region.
void openCvZones(const cv::Mat& target, int erosionRadiusPx, vision::EdgeBuffers& b) {
    const vision::EdgeReach reach = vision::edgeReach(erosionRadiusPx);
    cv::Mat outside, distance;
    cv::compare(target, 0, outside, cv::CMP_EQ);
    cv::distanceTransform(outside, distance, cv::DIST_C, 3, CV_32F);
    b.inside = vision::BitMask::fromMat(distance == 0);
    b.near = vision::BitMask::fromMat(distance <= reach.nearPx);
    b.reach = vision::BitMask::fromMat(distance <= reach.ringPx);
}

// The ring as a 0/1 image and the values on it, each summed over the window by boxFilter.
void openCvRingSums(const cv::Mat& value, int window, vision::EdgeBuffers& b) {
    cv::Mat ring, ringValue;
    b.ring.toMat().convertTo(ring, CV_32F, 1.0 / 255);
    cv::multiply(ring, value, ringValue);
    cv::boxFilter(ringValue, b.sum, CV_32F, {window, window}, {-1, -1}, false, cv::BORDER_CONSTANT);
    cv::boxFilter(ring, b.count, CV_32F, {window, window}, {-1, -1}, false, cv::BORDER_CONSTANT);
}

const vision::EdgePrimitives kOpenCvEdge{openCvZones, openCvRingSums};

} // namespace

ReferenceDetector::ReferenceDetector(vision::VisionSettings settings) : settings_(settings) {}

void ReferenceDetector::Labels::draw(int index, cv::Rect roi, cv::Mat& mask) const {
    cv::compare(labels(roi), index + 1, mask, cv::CMP_EQ);
}

vision::Detection ReferenceDetector::detect(const cv::Mat& frame, core::PixelFormat format) {
    vision::toHsv(frame, format, hsv_, bgr_);
    vision::redMask(hsv_, settings_.red, mask_, scratch_);
    erodeMask(mask_, settings_.erodeIterations, settings_.erodeKernelSize, eroded_);
    const int count = cv::connectedComponentsWithStats(eroded_, labels_.labels, stats_, centroids_,
                                                       8, CV_32S, cv::CCL_DEFAULT);
    components_.clear();
    for (int label = 1; label < count; ++label)
        components_.push_back(
            {stats_.at<int>(label, cv::CC_STAT_AREA),
             {centroids_.at<double>(label, 0), centroids_.at<double>(label, 1)},
             {stats_.at<int>(label, cv::CC_STAT_LEFT), stats_.at<int>(label, cv::CC_STAT_TOP),
              stats_.at<int>(label, cv::CC_STAT_WIDTH),
              stats_.at<int>(label, cv::CC_STAT_HEIGHT)}});
    vision::Choice choice =
        vision::chooseTarget(components_, labels_, frame.size(), settings_, choiceBuffers_);
    if (settings_.subpixelEdge && choice.detection.status == vision::TargetStatus::Ok) {
        const cv::Mat& bgr = format == core::PixelFormat::Bgr ? frame : bgr_;
        const cv::Rect region = vision::edgeRegion(
            choice.detection.blob->box,
            vision::erosionRadius(settings_.erodeIterations, settings_.erodeKernelSize),
            frame.size());
        vision::addEdge(*choice.detection.blob, bgr(region), region, labels_, choice.target,
                        settings_, edgeBuffers_, kOpenCvEdge);
    }
    return std::move(choice.detection);
}

} // namespace rangefinder::test
