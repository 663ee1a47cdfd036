// SPDX-License-Identifier: Apache-2.0
// Both detections of a pair, then the model.
#include "app/ranging/pair_meter.h"

#include "app/ranging/status.h"
#include "base/log/log.h"

namespace rangefinder::ranging {

PairMeter::PairMeter(const DistanceModel& model, const vision::VisionSettings& settings)
    : model_(model), left_(settings), right_(settings) {}

PairReading PairMeter::measure(const cv::Mat& left, core::PixelFormat leftFormat,
                               const cv::Mat& right, core::PixelFormat rightFormat) {
    PairReading pair =
        measurePair(left_.detect(left, leftFormat), right_.detect(right, rightFormat), model_);
    auto logger = log::get(log::Category::Ranging);
    if (logger->should_log(spdlog::level::debug))
        logger->debug("pair {}: areas {:.1f} / {:.1f} px, {} cm ({})", toString(pair.status),
                      pair.left.blob ? pair.left.blob->area : 0.0,
                      pair.right.blob ? pair.right.blob->area : 0.0,
                      pair.distanceCm ? std::to_string(*pair.distanceCm) : std::string("no"),
                      pair.method.empty() ? std::string(model_.name()) : pair.method);
    return pair;
}

} // namespace rangefinder::ranging
