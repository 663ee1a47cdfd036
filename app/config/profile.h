// SPDX-License-Identifier: Apache-2.0
// Calibration profiles: the TOML file `rangefinder calibrate` and `calibrate-stereo` write and
// the device reads, and the model the settings ask for.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "app/config/config.h"
#include "app/ranging/area_fit.h"
#include "app/ranging/model.h"
#include "app/ranging/stereo_calibration.h"

namespace rangefinder::config {

// The [area] tables (from `calibrate`) and the [stereo] tables (from `calibrate-stereo`).
struct Profile {
    std::optional<ranging::AreaCalibration> area;
    std::optional<ranging::StereoCalibration> stereo;
};

// Parses a profile (named `source` in messages). Every key is required and checked; errors
// are one line, "SOURCE:LINE: KEY: what is wrong". A profile whose [area] and [stereo] parts
// are for different frame sizes is refused.
tl::expected<Profile, std::string> parseProfile(std::string_view text, const std::string& source);
tl::expected<Profile, std::string> readProfile(const std::filesystem::path& path);

// The profile as TOML, every number written so that it reads back exactly.
std::string profileText(const Profile& profile);

// Writes `part` into the profile at `path`: a new file, or, when the file exists and is a
// valid profile, that profile with only its [area] (or [stereo]) tables replaced. The file is
// replaced atomically (written beside it, then renamed).
tl::expected<Profile, std::string> updateProfile(const std::filesystem::path& path,
                                                 const ranging::AreaCalibration& part);
tl::expected<Profile, std::string> updateProfile(const std::filesystem::path& path,
                                                 const ranging::StereoCalibration& part);

// The distance model the settings ask for: without [ranging] profile, the configured cubic
// (the thesis' by default); with one, the profile's models fused (ranging.methods and
// ranging.area_fit choose which). A relative profile path is relative to the settings file's
// folder. The error names the settings file and key.
[[nodiscard]] tl::expected<std::unique_ptr<ranging::DistanceModel>, std::string>
makeModel(const Config& config);

} // namespace rangefinder::config
