// SPDX-License-Identifier: Apache-2.0
// Entry point of the `rangefinder` command line, usable in-process by tests.
#pragma once

#include <ostream>

namespace rangefinder::cli {

// Exit codes of the command-line contract (CONTRIBUTING.md).
enum ExitCode : int {
    kMeasured = 0, // the measurement is ok (or the command did what it was asked)
    kNotOk = 1,    // it ran, but the measurement is not ok
    kBadInput = 2, // usage error or bad input; the message names the file and line
    kBadConfig = 78,
};

// Parses argv, runs the subcommand and returns its exit code. Results go to `out`,
// messages to `err`; nothing escapes as an exception.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

} // namespace rangefinder::cli
