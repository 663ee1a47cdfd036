// SPDX-License-Identifier: Apache-2.0
// The subcommands of `rangefinder`, each registering its options and its action.
#pragma once

#include <functional>
#include <ostream>

#include <CLI/App.hpp>
#include <tl/expected.hpp>

#include "app/config/config.h"

namespace rangefinder::cli {

struct Streams {
    std::ostream& out;
    std::ostream& err;
};

// What a subcommand does once its options are parsed; returns the exit code.
using Action = std::function<int(Streams)>;

// Each adds its subcommand to `app` and sets `action` when that subcommand is chosen.
void addSolveCommand(CLI::App& app, Action& action);
void addMeasureCommand(CLI::App& app, Action& action);
void addConfigCommand(CLI::App& app, Action& action);
void addHistoryCommand(CLI::App& app, Action& action);
void addReportCommand(CLI::App& app, Action& action);
void addCalibrateCommand(CLI::App& app, Action& action);
void addCalibrateStereoCommand(CLI::App& app, Action& action);
void addRecordCommand(CLI::App& app, Action& action);

// The settings named by a --config option: the file, or the defaults when none is given.
tl::expected<config::Config, std::string> loadConfigOption(const std::string& path);
void addPressCommand(CLI::App& app, Action& action);
void addListCamerasCommand(CLI::App& app, Action& action);

} // namespace rangefinder::cli
