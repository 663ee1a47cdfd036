// SPDX-License-Identifier: Apache-2.0
// Measuring the pairs of a recorded-frame dataset with the vision pipeline and a model.
#include "app/cli/measure_dataset.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "app/ranging/pair_meter.h"
#include "drivers/camera/image_file.h"

namespace rangefinder::cli {
namespace {

std::optional<double> parsePositive(const std::string& text) {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v <= 0)
        return std::nullopt;
    return v;
}

} // namespace

tl::expected<MeasuredDataset, std::string> measureDataset(const std::filesystem::path& dir,
                                                          const ranging::DistanceModel& model,
                                                          const vision::VisionSettings& settings) {
    auto dataset = drivers::readManifest(dir);
    if (!dataset)
        return tl::unexpected(dataset.error());
    MeasuredDataset measured{std::move(*dataset), {}, {}};
    measured.rows.reserve(measured.dataset.rows.size());
    ranging::PairMeter meter(model, settings);
    for (const drivers::DatasetRow& row : measured.dataset.rows) {
        auto images =
            drivers::loadImagePair(measured.dataset.leftPath(row), measured.dataset.rightPath(row));
        if (!images)
            return tl::unexpected(measured.dataset.manifest.string() + ":" +
                                  std::to_string(row.line) + ": " + images.error());
        const std::string where =
            measured.dataset.manifest.string() + ":" + std::to_string(row.line) + ": ";
        if (measured.rows.empty())
            measured.frameSize = images->first.size();
        else if (images->first.size() != measured.frameSize)
            return tl::unexpected(where + "the frames are " + std::to_string(images->first.cols) +
                                  "x" + std::to_string(images->first.rows) + ", the first pair's " +
                                  std::to_string(measured.frameSize.width) + "x" +
                                  std::to_string(measured.frameSize.height));
        if (auto wrongSize = model.frameSizeError(images->first.size()))
            return tl::unexpected(where + *wrongSize);
        std::optional<double> width;
        if (const auto it = row.extra.find("width_cm");
            it != row.extra.end() && !it->second.empty()) {
            width = parsePositive(it->second);
            if (!width)
                return tl::unexpected(where + "width_cm '" + it->second +
                                      "' is not a positive number");
        }
        measured.rows.push_back(
            {row.actualCm, meter.measure(images->first, images->second), width});
    }
    return measured;
}

} // namespace rangefinder::cli
