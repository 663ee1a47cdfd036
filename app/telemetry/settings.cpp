// SPDX-License-Identifier: Apache-2.0
// Which device names and topic prefixes can stand in a topic.
#include "app/telemetry/settings.h"

#include <algorithm>

namespace rangefinder::telemetry {

std::string badDevice(std::string_view device) {
    if (device.empty() || device.size() > 64)
        return "must be 1 to 64 characters";
    const bool ok = std::all_of(device.begin(), device.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-';
    });
    return ok ? std::string() : "may hold only letters, digits, _ and - (it is a topic level)";
}

std::string badPrefix(std::string_view prefix) {
    if (prefix.empty())
        return "must not be empty";
    if (prefix.find_first_of("+#") != std::string_view::npos)
        return "must not hold the wildcards + or #";
    if (prefix.front() == '/' || prefix.back() == '/' || prefix.find("//") != std::string::npos)
        return "must not start or end with / or have an empty level";
    return {};
}

} // namespace rangefinder::telemetry
