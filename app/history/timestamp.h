// SPDX-License-Identifier: Apache-2.0
// Times of the history as text: ISO 8601 UTC with milliseconds, and the --since forms.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rangefinder::history {

// Now, in ms since the epoch, from the wall clock.
std::int64_t nowUnixMs();

// 1797242400123 -> "2026-12-14T10:00:00.123Z".
std::string formatUtc(std::int64_t unixMs);

// 1797242400123 -> "20261214T100000Z", for file names.
std::string compactUtc(std::int64_t unixMs);

// A point in time as a person types it, in ms since the epoch:
//  - ISO 8601: "2026-12-14", "2026-12-14T10:00", "2026-12-14T10:00:30.5", each optionally
//    with "Z" or an offset "+01:00" / "-0530" after the time; without one it is UTC, as the
//    history prints it; a space may stand for the "T";
//  - relative to `nowUnixMs`: a whole number and a unit, "90s", "15m", "1h", "2d", "1w".
// nullopt for anything else, including impossible dates like 2026-02-30 and times before
// kEarliestUnixMs or after kLatestUnixMs ("99999999w" ago), which formatUtc cannot print.
std::optional<std::int64_t> parseTime(std::string_view text, std::int64_t nowUnixMs);

// The times of four-digit years: 0000-01-01T00:00:00.000Z to 9999-12-31T23:59:59.999Z.
inline constexpr std::int64_t kEarliestUnixMs = -62'167'219'200'000;
inline constexpr std::int64_t kLatestUnixMs = 253'402'300'799'999;

} // namespace rangefinder::history
