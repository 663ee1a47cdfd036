// SPDX-License-Identifier: Apache-2.0
// Category loggers (Camera, Button, Lcd, Ranging, Appliance, History, Telemetry) shared by every
// part.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <spdlog/logger.h>

namespace rangefinder::log {

// The categories of messages, as `[log] levels` names them; there are no others, so a
// misspelt category does not compile (and is refused in the settings).
enum class Category { Camera, Button, Lcd, Ranging, Appliance, History, Telemetry };

inline constexpr std::array kCategories{Category::Camera,   Category::Button,    Category::Lcd,
                                        Category::Ranging,  Category::Appliance, Category::History,
                                        Category::Telemetry};

std::string_view name(Category category);

enum class Sink {
    Stderr,  // a terminal or a test
    Journal, // the daemon under systemd: priority and category become journal fields
};

// The logger of one category, created on first use with the configured sink and level.
std::shared_ptr<spdlog::logger> get(Category category);

// Routes every category to `sink` and applies `levels`, written as spdlog's SPDLOG_LEVEL:
// "info", or "warn,Camera=debug,Lcd=trace". An empty string keeps the levels as they are.
// Returns false (and changes nothing) on a spec levelsError refuses.
bool configure(Sink sink, std::string_view levels);

// What is wrong with a level spec (a word that is not a level, a category that does not
// exist), or nullopt when it is valid; the config loader and the daemon use this.
std::optional<std::string> levelsError(std::string_view levels);

// The environment variable that overrides the configured levels.
inline constexpr const char* kLevelEnv = "RANGEFINDER_LOG";

} // namespace rangefinder::log
