// Measuring the pairs of a recorded-frame dataset with the vision pipeline and a model.
#include "app/cli/measure_dataset.h"

#include <sstream>

#include "app/ranging/reading.h"
#include "app/vision/target.h"

namespace rangefinder::cli {

tl::expected<std::pair<cv::Mat, cv::Mat>, std::string>
loadPair(const std::filesystem::path& left, const std::filesystem::path& right) {
    auto l = drivers::loadImage(left);
    if (!l)
        return tl::unexpected(l.error());
    auto r = drivers::loadImage(right);
    if (!r)
        return tl::unexpected(r.error());
    if (l->size() != r->size()) {
        std::ostringstream msg;
        msg << left.string() << " is " << l->cols << "x" << l->rows << " but " << right.string()
            << " is " << r->cols << "x" << r->rows << ": a stereo pair must have one size";
        return tl::unexpected(msg.str());
    }
    return std::pair{std::move(*l), std::move(*r)};
}

tl::expected<MeasuredDataset, std::string> measureDataset(const std::filesystem::path& dir,
                                                          const ranging::DistanceModel& model,
                                                          const vision::VisionSettings& settings) {
    auto dataset = drivers::readManifest(dir);
    if (!dataset)
        return tl::unexpected(dataset.error());
    MeasuredDataset measured{std::move(*dataset), {}};
    measured.rows.reserve(measured.dataset.rows.size());
    vision::TargetDetector left(settings), right(settings);
    for (const drivers::DatasetRow& row : measured.dataset.rows) {
        auto images = loadPair(measured.dataset.leftPath(row), measured.dataset.rightPath(row));
        if (!images)
            return tl::unexpected(measured.dataset.manifest.string() + ":" +
                                  std::to_string(row.line) + ": " + images.error());
        measured.rows.push_back(
            {row.actualCm, ranging::measurePair(left.detect(images->first),
                                                right.detect(images->second), model)});
    }
    return measured;
}

} // namespace rangefinder::cli
