// SPDX-License-Identifier: Apache-2.0
// The fused detector: classify through the red table, erode bit rows, label runs, choose.
#include <opencv2/imgproc.hpp>

#include "app/vision/target.h"

namespace rangefinder::vision {
namespace {

int formatIndex(core::PixelFormat format) {
    return format == core::PixelFormat::Bgr ? 0 : 1;
}

} // namespace

TargetDetector::TargetDetector(VisionSettings settings) : settings_(settings) {}

void TargetDetector::setSettings(const VisionSettings& settings) {
    if (!(settings.red == settings_.red))
        tables_[0] = tables_[1] = nullptr;
    settings_ = settings;
}

void TargetDetector::useTable(std::shared_ptr<const RedTable> table) {
    tables_[formatIndex(table->format())] = std::move(table);
}

const RedTable& TargetDetector::table(core::PixelFormat format) {
    std::shared_ptr<const RedTable>& table = tables_[formatIndex(format)];
    if (!table)
        table = RedTable::shared(format, settings_.red);
    return *table;
}

Detection TargetDetector::detect(const cv::Mat& frame, core::PixelFormat format) {
    requireFrame(frame, format);
    classify(frame, table(format));
    erode(mask_, erosionRadius(settings_.erodeIterations, settings_.erodeKernelSize), eroded_,
          scratch_);
    labeller_.label(eroded_);
    Choice choice =
        chooseTarget(labeller_.components(), labeller_, frame.size(), settings_, choiceBuffers_);
    if (settings_.subpixelEdge && choice.detection.status == TargetStatus::Ok)
        fitEdge(*choice.detection.blob, frame, format, choice.target);
    return std::move(choice.detection);
}

void TargetDetector::classify(const cv::Mat& frame, const RedTable& table) {
    mask_.resize(frame.cols, frame.rows);
    for (int y = 0; y < frame.rows; ++y)
        table.classifyRow(frame.ptr<std::uint8_t>(y), frame.cols, mask_.row(y));
}

void TargetDetector::fitEdge(Blob& blob, const cv::Mat& frame, core::PixelFormat format,
                             int target) {
    const cv::Rect region =
        edgeRegion(blob.box, erosionRadius(settings_.erodeIterations, settings_.erodeKernelSize),
                   frame.size());
    if (format == core::PixelFormat::Bgr) {
        addEdge(blob, frame(region), region, labeller_, target, settings_, edgeBuffers_);
        return;
    }
    // Whole YUYV pairs: a pixel's colour needs its pair's U and V.
    const int x0 = region.x & ~1, x1 = (region.br().x + 1) & ~1;
    cv::cvtColor(frame(cv::Rect(x0, region.y, x1 - x0, region.height)), bgr_,
                 cv::COLOR_YUV2BGR_YUYV);
    addEdge(blob, bgr_(cv::Rect(region.x - x0, 0, region.width, region.height)), region, labeller_,
            target, settings_, edgeBuffers_);
}

} // namespace rangefinder::vision
