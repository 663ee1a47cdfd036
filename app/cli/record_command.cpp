// SPDX-License-Identifier: Apache-2.0
// `rangefinder record`: captures stereo pairs from the configured cameras into a dataset
// (manifest.csv + PNGs), e.g. at a measured distance for calibration.
#include <chrono>
#include <cmath>
#include <memory>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/devices/devices.h"
#include "base/core/clock.h"
#include "drivers/camera/dataset.h"
#include "drivers/camera/frame_convert.h"

namespace rangefinder::cli {
namespace {

struct RecordOptions {
    std::string config, out;
    int pairs = 0;
    double actualCm = 0;
    int timeoutS = 10;
};

int runRecord(const RecordOptions& opt, Streams io) {
    auto settings = loadConfigOption(opt.config);
    if (!settings) {
        io.err << "rangefinder record: " << settings.error() << "\n";
        return kBadConfig;
    }
    if (opt.actualCm < 0 || !std::isfinite(opt.actualCm)) {
        io.err << "rangefinder record: --actual-cm must be a positive distance\n";
        return kBadInput;
    }
    auto writer = drivers::DatasetWriter::open(opt.out);
    if (!writer) {
        io.err << "rangefinder record: " << writer.error() << "\n";
        return kBadInput;
    }
    auto stereo = devices::makeStereo(*settings);
    if (!stereo) {
        io.err << "rangefinder record: " << stereo.error() << "\n";
        return kBadConfig;
    }
    if (auto started = (*stereo)->start(); !started) {
        io.err << "rangefinder record: " << started.error().message
               << " (is rangefinderd running? it holds the cameras: set [measure] record = "
                  "true there instead)\n";
        (*stereo)->stop();
        return kNotOk;
    }
    const int wanted = opt.pairs > 0 ? opt.pairs : int(settings->appliance.pairsPerReading);
    const core::Time deadline = core::monotonicNow() + std::chrono::seconds(opt.timeoutS);
    const std::optional<double> actual =
        opt.actualCm > 0 ? std::optional<double>(opt.actualCm) : std::nullopt;
    int recorded = 0;
    std::string problem;
    while (recorded < wanted && core::monotonicNow() < deadline) {
        auto pair = (*stereo)->next(std::chrono::milliseconds(500));
        if (!pair) {
            problem = pair.error().message;
            continue;
        }
        auto added = writer->add(drivers::toBgr(pair->left), drivers::toBgr(pair->right), actual);
        if (!added) {
            (*stereo)->stop();
            io.err << "rangefinder record: " << added.error() << "\n";
            return kBadInput;
        }
        ++recorded;
    }
    (*stereo)->stop();
    io.out << "recorded " << recorded << " pair(s) in " << writer->dir().string() << " ("
           << writer->rows() << " in all)\n";
    if (recorded < wanted) {
        io.err << "rangefinder record: only " << recorded << " of " << wanted << " pairs in "
               << opt.timeoutS << " s" << (problem.empty() ? "" : ": " + problem) << "\n";
        return kNotOk;
    }
    return kMeasured;
}

} // namespace

void addRecordCommand(CLI::App& app, Action& action) {
    auto opt = std::make_shared<RecordOptions>();
    CLI::App* cmd = app.add_subcommand(
        "record", "Capture stereo pairs from the cameras into a dataset (for tests, calibration)");
    cmd->add_option("--out", opt->out, "Dataset folder (created, or added to)")->required();
    cmd->add_option("--config", opt->config, "Settings file (TOML): which cameras, what format");
    cmd->add_option("--pairs", opt->pairs,
                    "How many pairs (default: the settings' pairs per reading)")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--actual-cm", opt->actualCm,
                    "The measured distance to the target, written as actual_cm");
    cmd->add_option("--timeout-s", opt->timeoutS, "Give up after this long")
        ->check(CLI::Range(1, 3600));
    cmd->footer("Exit codes: 0 recorded, 1 cameras busy or too few pairs, 2 bad input, "
                "78 bad settings. Stop rangefinderd first: it holds the cameras.");
    cmd->callback([opt, &action] { action = [opt](Streams io) { return runRecord(*opt, io); }; });
}

} // namespace rangefinder::cli
