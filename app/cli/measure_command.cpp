// `rangefinder measure`: one stereo pair of images, or every pair of a dataset folder.
#include <memory>
#include <sstream>
#include <vector>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/ranging/area_cubic_model.h"
#include "drivers/camera/dataset.h"

namespace rangefinder::cli {
namespace {

struct MeasureOptions {
    std::string left, right, dataset, config;
    bool json = false;
    bool table = false;
};

// Loads both images of a pair and checks they can be compared.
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

ranging::PairReading measureImages(const cv::Mat& left, const cv::Mat& right,
                                   vision::TargetDetector& detectLeft,
                                   vision::TargetDetector& detectRight,
                                   const ranging::DistanceModel& model) {
    return ranging::measurePair(detectLeft.detect(left), detectRight.detect(right), model);
}

int measureOne(const MeasureOptions& opt, Streams io, const config::Config& settings,
               const ranging::DistanceModel& model) {
    auto images = loadPair(opt.left, opt.right);
    if (!images) {
        io.err << "rangefinder measure: " << images.error() << "\n";
        return kBadInput;
    }
    vision::TargetDetector left(settings.vision), right(settings.vision);
    const ranging::PairReading pair =
        measureImages(images->first, images->second, left, right, model);
    if (opt.json)
        io.out << pairJson(pair, std::nullopt).dump() << "\n";
    else
        io.out << pairText(pair, std::nullopt) << "\n";
    return pair.status == ranging::Status::Ok ? kMeasured : kNotOk;
}

int measureDataset(const MeasureOptions& opt, Streams io, const config::Config& settings,
                   const ranging::DistanceModel& model) {
    auto dataset = drivers::readManifest(opt.dataset);
    if (!dataset) {
        io.err << "rangefinder measure: " << dataset.error() << "\n";
        return kBadInput;
    }
    // Everything is measured before anything is printed: a bad row stops the run with
    // nothing half-written on stdout.
    std::vector<Row> rows;
    rows.reserve(dataset->rows.size());
    vision::TargetDetector left(settings.vision), right(settings.vision);
    for (const drivers::DatasetRow& row : dataset->rows) {
        auto images = loadPair(dataset->leftPath(row), dataset->rightPath(row));
        if (!images) {
            io.err << "rangefinder measure: " << dataset->manifest.string() << ":" << row.line
                   << ": " << images.error() << "\n";
            return kBadInput;
        }
        rows.push_back(
            {row.actualCm, measureImages(images->first, images->second, left, right, model)});
    }
    bool allOk = true;
    for (const Row& r : rows)
        allOk = allOk && r.pair.status == ranging::Status::Ok;
    if (opt.table) {
        writeTable(io.out, rows, model);
    } else if (opt.json) {
        for (const Row& r : rows)
            io.out << pairJson(r.pair, r.actualCm).dump() << "\n";
        io.out << summaryJson(rows).dump() << "\n";
    } else {
        for (std::size_t i = 0; i < rows.size(); ++i)
            io.out << dataset->rows[i].left << "  " << pairText(rows[i].pair, rows[i].actualCm)
                   << "\n";
        const Json s = summaryJson(rows)["summary"];
        io.out << s["ok"] << "/" << s["count"] << " ok";
        if (!s["max_error_pct"].is_null())
            io.out << ", max error " << s["max_error_pct"] << " %, mean error "
                   << s["mean_error_pct"] << " %";
        io.out << "\n";
    }
    return allOk ? kMeasured : kNotOk;
}

} // namespace

void addMeasureCommand(CLI::App& app, Action& action) {
    auto opt = std::make_shared<MeasureOptions>();
    CLI::App* cmd = app.add_subcommand(
        "measure", "Measure the red target in a stereo pair of images, or in a dataset");
    auto* left = cmd->add_option("--left", opt->left, "Left camera image (PNG or JPEG)");
    auto* right = cmd->add_option("--right", opt->right, "Right camera image (PNG or JPEG)");
    auto* dataset = cmd->add_option("--dataset", opt->dataset,
                                    "Dataset folder with manifest.csv (left,right[,actual_cm])");
    left->needs(right);
    right->needs(left);
    dataset->excludes(left)->excludes(right);
    auto* json = cmd->add_flag("--json", opt->json, "One JSON object per pair (JSON Lines)");
    auto* table = cmd->add_flag("--table", opt->table,
                                "With --dataset: the thesis' table, grouped by actual distance");
    json->excludes(table);
    cmd->add_option("--config", opt->config,
                    "Settings file (TOML): the same thresholds and model as the device");
    table->needs(dataset);
    cmd->footer(
        "Exit codes: 0 every pair ok, 1 some pair not ok, 2 usage or bad input, 78 bad settings.");
    cmd->callback([opt, &action] {
        if (opt->dataset.empty() && opt->left.empty())
            throw CLI::RequiredError("--left and --right, or --dataset");
        action = [opt](Streams io) {
            auto settings = loadConfigOption(opt->config);
            if (!settings) {
                io.err << "rangefinder measure: " << settings.error() << "\n";
                return int(kBadConfig);
            }
            const ranging::AreaCubicModel model(ranging::Cubic{settings->ranging.cubic},
                                                settings->ranging.span);
            return opt->dataset.empty() ? measureOne(*opt, io, *settings, model)
                                        : measureDataset(*opt, io, *settings, model);
        };
    });
}

} // namespace rangefinder::cli
