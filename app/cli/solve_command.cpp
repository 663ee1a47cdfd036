// SPDX-License-Identifier: Apache-2.0
// `rangefinder solve --area A`: the distance the model gives for one virtual-camera area.
#include <charconv>
#include <cmath>
#include <memory>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/ranging/area_cubic_model.h"

namespace rangefinder::cli {
namespace {

struct SolveOptions {
    std::string area;
    std::string config;
    bool json = false;
};

int solveArea(const SolveOptions& opt, Streams io) {
    double area = 0;
    const char* end = opt.area.data() + opt.area.size();
    auto [ptr, ec] = std::from_chars(opt.area.data(), end, area);
    if (ec != std::errc() || ptr != end) {
        io.err << "rangefinder solve: --area '" << opt.area << "' is not a number\n";
        return kBadInput;
    }
    if (!std::isfinite(area) || area <= 0) {
        io.err << "rangefinder solve: --area " << opt.area
               << " must be a finite, positive area in pixels\n";
        return kBadInput;
    }
    auto settings = loadConfigOption(opt.config);
    if (!settings) {
        io.err << "rangefinder solve: " << settings.error() << "\n";
        return kBadConfig;
    }
    const ranging::AreaCubicModel model(ranging::Cubic{settings->ranging.cubic},
                                        settings->ranging.span);
    const std::optional<double> distance = model.distanceForArea(area);
    const ranging::Status status = distance && model.span().contains(*distance)
                                       ? ranging::Status::Ok
                                       : ranging::Status::OutOfRange;
    if (opt.json) {
        Json j;
        j["area"] = area;
        j["distance_cm"] = distance ? Json(rounded(*distance, 3)) : Json(nullptr);
        j["status"] = toString(status);
        io.out << j.dump() << "\n";
    } else if (distance) {
        char line[128];
        std::snprintf(line, sizeof line, "%.2f cm  %s", *distance,
                      std::string(toString(status)).c_str());
        io.out << line << "\n";
    } else {
        io.out << "-  " << toString(status) << "\n";
    }
    return status == ranging::Status::Ok ? kMeasured : kNotOk;
}

} // namespace

void addSolveCommand(CLI::App& app, Action& action) {
    auto opt = std::make_shared<SolveOptions>();
    CLI::App* cmd = app.add_subcommand("solve", "Distance for a blob area (the thesis' eq. 3.2)");
    cmd->add_option("--area", opt->area, "Mean blob area of the two cameras, in pixels")
        ->required();
    cmd->add_flag("--json", opt->json, R"(Print {"area","distance_cm","status"})");
    cmd->add_option("--config", opt->config, "Settings file (TOML) for the model and its span");
    cmd->footer(
        "Exit codes: 0 in range, 1 out of the calibrated range, 2 bad input, 78 bad settings.");
    cmd->callback([opt, &action] { action = [opt](Streams io) { return solveArea(*opt, io); }; });
}

} // namespace rangefinder::cli
