// Every setting of rangefinder in one struct, read from a TOML file with file:line errors.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "app/appliance/settings.h"
#include "app/ranging/area_cubic_model.h"
#include "app/ranging/fused_model.h"
#include "app/vision/settings.h"

namespace rangefinder::config {

inline constexpr const char* kDefaultPath = "/etc/rangefinder/rangefinder.toml";

struct RangingSettings {
    ranging::Span span;                                    // the calibrated range, cm
    std::array<double, 4> cubic = ranging::kThesisCubic.c; // area(x) = c0 + c1 x + c2 x^2 + c3 x^3
    std::string profile; // a calibration profile (TOML); empty: the cubic above
    ranging::AreaFit areaFit = ranging::AreaFit::Pinhole; // with a profile: which area fit
    ranging::Methods methods = ranging::Methods::All;     // with a profile: which methods
};

struct HistorySettings {
    std::string path; // empty: $STATE_DIRECTORY/history.db, else /var/lib/rangefinder/history.db
};

struct RecordSettings {
    std::string dir; // empty: $STATE_DIRECTORY/recordings
};

struct LogSettings {
    std::string levels = "info"; // spdlog syntax: "info" or "warn,Camera=debug"
};

struct Config {
    vision::VisionSettings vision;
    RangingSettings ranging;
    appliance::ApplianceSettings appliance;
    HistorySettings history;
    RecordSettings record;
    LogSettings log;

    std::filesystem::path source; // the file it came from (empty: defaults)
    std::string text;             // the file's text, stored with each reading
};

// Parses `text` (named `source` in messages). Errors are one line each:
// "SOURCE:LINE: KEY: what is wrong" — a TOML syntax error, an unknown key (with the
// nearest known one), a wrong type or a value out of range.
tl::expected<Config, std::string> parse(std::string_view text, const std::string& source);

// A whole file's bytes; the error names the file and says why (strerror).
tl::expected<std::string, std::string> readText(const std::filesystem::path& path);

// Reads and parses a file; a missing or unreadable file is an error naming it.
tl::expected<Config, std::string> load(const std::filesystem::path& path);

// The documented example: every key, its meaning and its default. The installed
// rangefinder.toml is exactly this text (a test checks it).
std::string example();

} // namespace rangefinder::config
