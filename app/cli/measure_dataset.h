// SPDX-License-Identifier: Apache-2.0
// Measuring every pair of a dataset folder (measure and report).
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <tl/expected.hpp>

#include "app/cli/output.h"
#include "app/ranging/model.h"
#include "app/vision/settings.h"
#include "drivers/camera/dataset.h"

namespace rangefinder::cli {

struct MeasuredDataset {
    drivers::Dataset dataset;
    std::vector<Row> rows; // one per manifest row, in order
    cv::Size frameSize;    // of every frame (a pair of another size is an error)
};

// Reads the manifest and measures every pair with the vision settings and `model`.
// Everything is measured before anything is returned: a bad row (an image that does not load,
// a frame size other than the first pair's or than the model's calibration, a width_cm that is
// not a number) is an error naming the manifest line, and the caller has printed nothing yet.
tl::expected<MeasuredDataset, std::string>
measureDataset(const std::filesystem::path& dir, const ranging::DistanceModel& model,
               const vision::VisionSettings& settings = {});

} // namespace rangefinder::cli
