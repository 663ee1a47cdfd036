// SPDX-License-Identifier: Apache-2.0
// Builds the CLI11 parser of `rangefinder`, runs the chosen subcommand, maps errors to codes.
#include "app/cli/cli.h"

#include <exception>

#include <CLI/CLI.hpp>

#include "app/cli/commands.h"
#include "app/version/version.h"

namespace rangefinder::cli {

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    CLI::App app{"rangefinder: stereo distance to a red disc, from two camera frames"};
    app.name("rangefinder");
    app.set_version_flag("--version", "rangefinder " + std::string(version()));
    app.require_subcommand(1);
    app.footer(
        "Exit codes: 0 measured ok, 1 ran but not ok, 2 usage or bad input, 78 bad settings.");

    Action action;
    addSolveCommand(app, action);
    addMeasureCommand(app, action);
    addConfigCommand(app, action);
    addPressCommand(app, action);
    addListCamerasCommand(app, action);
    addHistoryCommand(app, action);
    addReportCommand(app, action);
    addCalibrateCommand(app, action);
    addCalibrateStereoCommand(app, action);
    addRecordCommand(app, action);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e, out, err);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e, out, err);
    } catch (const CLI::CallForVersion&) {
        out << "rangefinder " << version() << "\n";
        return kMeasured;
    } catch (const CLI::ParseError& e) {
        app.exit(e, out, err);
        return kBadInput;
    }
    try {
        return action ? action(Streams{out, err}) : kBadInput;
    } catch (const std::exception& e) {
        err << "rangefinder: error: " << e.what() << "\n";
        return kBadInput;
    }
}

} // namespace rangefinder::cli
