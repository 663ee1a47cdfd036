// SPDX-License-Identifier: Apache-2.0
// One stereo pair of frames -> its pair reading: the capture thread's and `measure`'s one step.
#pragma once

#include <opencv2/core/mat.hpp>

#include "app/ranging/model.h"
#include "app/ranging/reading.h"
#include "app/vision/settings.h"
#include "app/vision/target.h"
#include "base/core/pixel_format.h"

namespace rangefinder::ranging {

// Finds the target in both frames of a pair and asks the model for the distance. It keeps
// each camera's intermediate images between pairs, so a stream is measured without
// allocating; one meter is used from one thread. Each pair is logged (Ranging, debug).
class PairMeter {
public:
    explicit PairMeter(const DistanceModel& model, const vision::VisionSettings& settings = {});

    // `left` and `right` are one stereo pair, each BGR or YUYV as its format says.
    PairReading measure(const cv::Mat& left, core::PixelFormat leftFormat, const cv::Mat& right,
                        core::PixelFormat rightFormat);
    PairReading measure(const cv::Mat& left, const cv::Mat& right) {
        return measure(left, core::PixelFormat::Bgr, right, core::PixelFormat::Bgr);
    }

    const DistanceModel& model() const { return model_; }

private:
    const DistanceModel& model_;
    vision::TargetDetector left_, right_;
};

} // namespace rangefinder::ranging
