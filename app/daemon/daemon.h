// SPDX-License-Identifier: Apache-2.0
// rangefinderd: the settings, devices, capture thread, appliance and systemd glue in one
// event loop.
#pragma once

#include <filesystem>
#include <string>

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

// With $RANGEFINDER_COMMITTED_FD set, the id of every reading is written to that fd as a line
// once it is committed (tests/durability's kill -9 loop checks none is ever lost).
//
// Exit codes: 0 stopped by SIGTERM/SIGINT (or the one press done), 1 a fatal runtime error,
// 78 bad settings (file:line: key: what), which systemd does not restart.
int runDaemon(const DaemonOptions& options);

} // namespace rangefinder::daemon
