// SPDX-License-Identifier: Apache-2.0
// Category loggers ("Camera", "Button", "Lcd", "Ranging", ...) shared by every part of rangefinder.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include <spdlog/logger.h>

namespace rangefinder::log {

enum class Sink {
    Stderr,  // a terminal or a test
    Journal, // the daemon under systemd: priority and category become journal fields
};

// The logger of one category, created on first use with the configured sink and level.
std::shared_ptr<spdlog::logger> get(const std::string& category);

// Routes every category (existing and future) to `sink` and applies `levels`, written as
// spdlog's SPDLOG_LEVEL: "info", or "warn,Camera=debug,Lcd=trace". An empty string keeps
// the levels as they are. Returns false (and changes nothing) on a malformed spec.
bool configure(Sink sink, std::string_view levels);

// Checks a level spec without applying it; the config loader uses this.
bool validLevels(std::string_view levels);

// The environment variable that overrides the configured levels.
inline constexpr const char* kLevelEnv = "RANGEFINDER_LOG";

} // namespace rangefinder::log
