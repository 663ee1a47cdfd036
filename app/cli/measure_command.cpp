// SPDX-License-Identifier: Apache-2.0
// `rangefinder measure`: one stereo pair of images, or every pair of a dataset folder.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/cli/measure_dataset.h"
#include "app/cli/output.h"
#include "app/config/profile.h"
#include "app/ranging/pair_meter.h"
#include "drivers/camera/image_file.h"

namespace rangefinder::cli {
namespace {

struct MeasureOptions {
    std::string left, right, dataset, config, profile;
    std::optional<ranging::Methods> methods;
    std::optional<ranging::AreaFit> areaFit;
    bool json = false;
    bool table = false;
    bool sizeTable = false;
    bool anyShape = false;
};

// The model the settings and the options ask for; the exit code and message when there is
// none (2 when an option named the profile or the methods, 78 when the settings file did).
tl::expected<std::unique_ptr<ranging::DistanceModel>, std::pair<int, std::string>>
chooseModel(const MeasureOptions& opt, config::Config& settings) {
    const bool fromOptions = !opt.profile.empty() || opt.methods || opt.areaFit;
    if (!opt.profile.empty())
        settings.ranging.profile = std::filesystem::absolute(opt.profile).string();
    if (opt.methods)
        settings.ranging.methods = *opt.methods;
    if (opt.areaFit)
        settings.ranging.areaFit = *opt.areaFit;
    auto model = config::makeModel(settings);
    if (!model)
        return tl::unexpected(
            std::pair{fromOptions ? int(kBadInput) : int(kBadConfig), model.error()});
    return std::move(*model);
}

int measureOne(const MeasureOptions& opt, Streams io, const config::Config& settings,
               const ranging::DistanceModel& model) {
    auto images = drivers::loadImagePair(opt.left, opt.right);
    if (!images) {
        io.err << "rangefinder measure: " << images.error() << "\n";
        return kBadInput;
    }
    if (auto wrongSize = model.frameSizeError(images->first.size())) {
        io.err << "rangefinder measure: " << opt.left << ": " << *wrongSize << "\n";
        return kBadInput;
    }
    ranging::PairMeter meter(model, settings.vision);
    const ranging::PairReading pair = meter.measure(images->first, images->second);
    if (opt.json)
        io.out << pairJson(pair, std::nullopt).dump() << "\n";
    else
        io.out << pairText(pair, std::nullopt) << "\n";
    return pair.status == ranging::Status::Ok ? kMeasured : kNotOk;
}

int runDataset(const MeasureOptions& opt, Streams io, const config::Config& settings,
               const ranging::DistanceModel& model) {
    auto measured = measureDataset(opt.dataset, model, settings.vision);
    if (!measured) {
        io.err << "rangefinder measure: " << measured.error() << "\n";
        return kBadInput;
    }
    const std::vector<Row>& rows = measured->rows;
    const drivers::Dataset& dataset = measured->dataset;
    bool allOk = true;
    for (const Row& r : rows)
        allOk = allOk && r.pair.status == ranging::Status::Ok;
    if (opt.sizeTable) {
        writeSizeTable(io.out, rows);
    } else if (opt.table) {
        writeTable(io.out, rows, model);
    } else if (opt.json) {
        for (const Row& r : rows)
            io.out << pairJson(r.pair, r.actualCm).dump() << "\n";
        io.out << summaryJson(rows).dump() << "\n";
    } else {
        for (std::size_t i = 0; i < rows.size(); ++i)
            io.out << dataset.rows[i].left << "  " << pairText(rows[i].pair, rows[i].actualCm)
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
    auto* sizeTable = cmd->add_flag(
        "--size-table", opt->sizeTable,
        "With --dataset: the robot paper's Table I of the objects' width by distance (any red "
        "shape is measured; needs a profile with a stereo calibration)");
    json->excludes(table);
    sizeTable->excludes(table)->excludes(json)->needs(dataset);
    cmd->add_flag("--any-shape", opt->anyShape,
                  "Measure the largest red object whatever its shape (vision.target_shape = any)");
    cmd->add_option("--profile", opt->profile,
                    "Calibration profile (TOML, from calibrate / calibrate-stereo); overrides the "
                    "settings' ranging.profile");
    cmd->add_option("--methods", opt->methods, "With a profile: all, area or stereo")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, ranging::Methods>{{"all", ranging::Methods::All},
                                                    {"area", ranging::Methods::Area},
                                                    {"stereo", ranging::Methods::Stereo}}));
    cmd->add_option("--area-fit", opt->areaFit, "With a profile: pinhole, cubic or centre_cubic")
        ->transform(CLI::CheckedTransformer(std::map<std::string, ranging::AreaFit>{
            {"pinhole", ranging::AreaFit::Pinhole},
            {"cubic", ranging::AreaFit::Cubic},
            {"centre_cubic", ranging::AreaFit::CentreCubic}}));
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
            if (opt->sizeTable || opt->anyShape)
                settings->vision.targetShape = vision::TargetShape::Any;
            auto model = chooseModel(*opt, *settings);
            if (!model) {
                io.err << "rangefinder measure: " << model.error().second << "\n";
                return model.error().first;
            }
            if (opt->sizeTable && !(*model)->intrinsics(core::Side::Left)) {
                io.err
                    << "rangefinder measure: --size-table needs the cameras' intrinsics: a "
                       "profile with a stereo calibration (--profile P, from calibrate-stereo)\n";
                return int(kBadInput);
            }
            return opt->dataset.empty() ? measureOne(*opt, io, *settings, **model)
                                        : runDataset(*opt, io, *settings, **model);
        };
    });
}

} // namespace rangefinder::cli
