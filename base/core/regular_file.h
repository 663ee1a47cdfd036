// SPDX-License-Identifier: Apache-2.0
// Whether a path the programs read or replace is a regular file (not a FIFO, device or folder).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace rangefinder::core {

// Why `path` cannot be read or replaced as a file: "is a directory", "is a FIFO, not a regular
// file", "is a device, not a regular file", "is a socket, not a regular file". nullopt when
// it is a regular file (through symbolic links) or does not exist. Checked before opening: a
// FIFO blocks an open for reading, a device reads without end or does something when opened.
std::optional<std::string> notRegularFile(const std::filesystem::path& path);

} // namespace rangefinder::core
