// SPDX-License-Identifier: Apache-2.0
// Drawing a figure with gnuplot from a generated script (report and calibrate share it).
#pragma once

#include <functional>
#include <optional>
#include <string>

namespace rangefinder::cli::gnuplot {

// A gnuplot single-quoted string: only ' itself needs escaping, as ''.
std::string quoted(const std::string& s);

// The first lines of a script that draws a PNG of width x height pixels into `output`.
std::string pngTerminal(const std::string& output, int width, int height);

// Why `output` cannot be written: it exists and is not a regular file, or its folder is not
// writable ("cannot write OUTPUT: ..."). nullopt when it can be.
std::optional<std::string> targetError(const std::string& output);

// The script that draws into the PNG file it is given.
using Script = std::function<std::string(const std::string& png)>;

// Runs `program` on `script` (written to a temporary file), drawing into a temporary file
// beside `output` that replaces `output` only once it is written. nullopt on success, else
// why not in a sentence (the target a FIFO, device or folder; gnuplot missing, with the
// package to install; its own error message; nothing written), and `output` is untouched.
std::optional<std::string> draw(const std::string& program, const Script& script,
                                const std::string& output);

} // namespace rangefinder::cli::gnuplot
