// SPDX-License-Identifier: Apache-2.0
// rangefinderd: parses its few options and runs the daemon.
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/daemon/daemon.h"
#include "app/version/version.h"

namespace {

int parseAndRun(int argc, char** argv) {
    rangefinder::daemon::DaemonOptions options;
    CLI::App app{"rangefinderd: the handheld stereo rangefinder's daemon"};
    app.name("rangefinderd");
    app.set_version_flag("--version", "rangefinderd " + std::string(rangefinder::version()));
    std::string config, demo, state;
    app.add_option("--config", config,
                   "Settings file (default /etc/rangefinder/rangefinder.toml when it exists)");
    app.add_option("--demo", demo,
                   "Desktop demo: replay this dataset as the cameras, draw the LCD here, "
                   "space/Enter is the trigger");
    app.add_option("--state-dir", state, "Where the history and recordings go");
    app.add_flag("--press-once", options.pressOnce,
                 "Press once when a reading can be taken, print the result, exit");
    app.add_option("--soak-ms", options.soakMs,
                   "Burn-in: press every N ms (soak and power-cut tests)")
        ->check(CLI::Range(0, 3600000));
    app.footer("Exit codes: 0 stopped, 1 runtime failure, 2 usage, 78 bad settings.");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion&) {
        std::cout << "rangefinderd " << rangefinder::version() << "\n";
        return 0;
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2;
    }
    options.config = config;
    options.demo = demo;
    options.stateDir = state;
    return rangefinder::daemon::runDaemon(options);
}

} // namespace

int main(int argc, char** argv) {
    try { // what the daemon or the option parser's set-up throws ends it with 1, not abort()
        return parseAndRun(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "rangefinderd: fatal: " << e.what() << "\n";
        return 1;
    }
}
