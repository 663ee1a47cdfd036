// SPDX-License-Identifier: Apache-2.0
// rangefinderd's options, and the settings and log they make: the file, the demo's devices,
// the state folder, the log levels.
#pragma once

#include <filesystem>
#include <string>

#include <tl/expected.hpp>

#include "app/config/config.h"

namespace rangefinder::daemon {

struct DaemonOptions {
    std::filesystem::path config; // empty: /etc/rangefinder/rangefinder.toml if it exists
    // The desktop demo: replay this dataset as the cameras, draw the LCD on the terminal,
    // take the keyboard and the control socket as the trigger, keep state in a temporary
    // folder (or stateDir).
    std::filesystem::path demo;
    std::filesystem::path stateDir;
    // Press once as soon as a reading can be taken, print the result screen and exit 0
    // (1 when no result came). The demo does this when stdin is not a terminal.
    bool pressOnce = false;
    // Burn-in: a press every this many ms (0: off), for soak and power-cut tests.
    int soakMs = 0;
};

// The settings file the options name (or the default one, or none), with the demo's devices
// (replayed cameras, terminal LCD, keyboard, a temporary state folder) when it runs and the
// state folder's paths for what the settings leave empty. The error is the file's
// "FILE:LINE: key: what".
tl::expected<config::Config, std::string> daemonSettings(const DaemonOptions& options);

// Sends the log to the journal when stderr is connected to it, else to stderr, at the levels
// of $RANGEFINDER_LOG or else the settings' [log] levels (a bad $RANGEFINDER_LOG is said and
// ignored).
void configureLog(const config::Config& settings);

} // namespace rangefinder::daemon
