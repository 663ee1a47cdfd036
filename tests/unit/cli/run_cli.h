// SPDX-License-Identifier: Apache-2.0
// Runs `rangefinder` in-process for a test, capturing exit code, stdout and stderr; JSON Lines.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/cli.h"

namespace rangefinder::cli {

struct Outcome {
    int code;
    std::string out, err;
};

inline Outcome rangefinder(std::vector<std::string> args) {
    args.insert(args.begin(), "rangefinder");
    std::vector<const char*> argv;
    for (const auto& a : args)
        argv.push_back(a.c_str());
    std::ostringstream out, err;
    const int code = run(static_cast<int>(argv.size()), argv.data(), out, err);
    return {code, out.str(), err.str()};
}

// The lines of `text`, without their newlines.
inline std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        lines.push_back(line);
    return lines;
}

// One JSON value per line of `text` (JSON Lines).
inline std::vector<nlohmann::ordered_json> jsonLines(const std::string& text) {
    std::vector<nlohmann::ordered_json> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        lines.push_back(nlohmann::ordered_json::parse(line));
    return lines;
}

} // namespace rangefinder::cli
