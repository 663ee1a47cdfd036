// SPDX-License-Identifier: Apache-2.0
// Drawing a figure with gnuplot from a generated script (report and calibrate share it).
#pragma once

#include <optional>
#include <string>

namespace rangefinder::cli::gnuplot {

// A gnuplot single-quoted string: only ' itself needs escaping, as ''.
std::string quoted(const std::string& s);

// The first lines of a script that draws a PNG of width x height pixels into `output`.
std::string pngTerminal(const std::string& output, int width, int height);

// Runs `program` on `script` (written to a temporary file) and checks that `output` was
// written. nullopt on success, else why not in a sentence (gnuplot missing, with the package
// to install; its own error message; nothing written), and `output` is removed.
std::optional<std::string> draw(const std::string& program, const std::string& script,
                                const std::string& output);

} // namespace rangefinder::cli::gnuplot
