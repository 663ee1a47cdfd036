// SPDX-License-Identifier: Apache-2.0
// Tests of history times: ISO 8601 UTC output and every accepted and refused --since form.
#include <gtest/gtest.h>

#include "app/history/timestamp.h"

namespace rangefinder::history {
namespace {

constexpr std::int64_t k10am = 1797242400000; // 2026-12-14T10:00:00Z
constexpr std::int64_t kHour = 3600 * 1000;

TEST(FormatUtc, WritesIso8601WithMillisecondsAndZ) {
    EXPECT_EQ(formatUtc(k10am + 123), "2026-12-14T10:00:00.123Z");
    EXPECT_EQ(formatUtc(0), "1970-01-01T00:00:00.000Z");
}

TEST(FormatUtc, HandlesTimesBeforeTheEpoch) {
    // A Pi without a real-time clock can stamp readings before NTP sets the time.
    EXPECT_EQ(formatUtc(-1), "1969-12-31T23:59:59.999Z");
}

TEST(CompactUtc, IsSafeInAFileName) {
    EXPECT_EQ(compactUtc(k10am + 999), "20261214T100000Z");
}

TEST(ParseTime, ReadsADateAsMidnightUtc) {
    EXPECT_EQ(parseTime("2026-12-14", 0), k10am - 10 * kHour);
}

TEST(ParseTime, ReadsDateAndTimeWithoutAZoneAsUtc) {
    EXPECT_EQ(parseTime("2026-12-14T10:00", 0), k10am);
    EXPECT_EQ(parseTime("2026-12-14 10:00", 0), k10am);
    EXPECT_EQ(parseTime("2026-12-14T10:00:30", 0), k10am + 30000);
    EXPECT_EQ(parseTime("2026-12-14T10:00:30.25", 0), k10am + 30250);
}

TEST(ParseTime, ReadsZAndOffsets) {
    EXPECT_EQ(parseTime("2026-12-14T10:00Z", 0), k10am);
    EXPECT_EQ(parseTime("2026-12-14T11:00+01:00", 0), k10am);
    EXPECT_EQ(parseTime("2026-12-14T04:30-0530", 0), k10am);
    EXPECT_EQ(parseTime("2026-12-14T10:00:00.123Z", 0), k10am + 123);
}

TEST(ParseTime, ReadsAFormattedTimeBackExactly) {
    EXPECT_EQ(parseTime(formatUtc(k10am + 7), 0), k10am + 7);
}

TEST(ParseTime, CountsRelativeTimesBackFromNow) {
    EXPECT_EQ(parseTime("1h", k10am), k10am - kHour);
    EXPECT_EQ(parseTime("2d", k10am), k10am - 48 * kHour);
    EXPECT_EQ(parseTime("15m", k10am), k10am - 15 * 60000);
    EXPECT_EQ(parseTime("90s", k10am), k10am - 90000);
    EXPECT_EQ(parseTime("1w", k10am), k10am - 7 * 24 * kHour);
}

TEST(ParseTime, TakesTheTimesOfFourDigitYearsOnly) {
    EXPECT_EQ(formatUtc(kEarliestUnixMs), "0000-01-01T00:00:00.000Z");
    EXPECT_EQ(formatUtc(kLatestUnixMs), "9999-12-31T23:59:59.999Z");
    EXPECT_EQ(parseTime("0000-01-01", k10am), kEarliestUnixMs);
    EXPECT_EQ(parseTime("9999-12-31T23:59:59.999", k10am), kLatestUnixMs);
    EXPECT_FALSE(parseTime("0000-01-01T00:00+00:01", k10am));
    EXPECT_FALSE(parseTime("9999-12-31T23:59-00:01", k10am));
}

// Found by tests/fuzz (history_time): "20151352w" ago is about 384 000 years BC, which
// formatUtc printed as 9035-04-05 ("no readings since 9035-04-05...").
TEST(ParseTime, RefusesARelativeTimeBeforeTheYearZero) {
    EXPECT_FALSE(parseTime("20151352w", k10am));
    EXPECT_FALSE(parseTime("999999999w", k10am));
    EXPECT_TRUE(parseTime("100000w", k10am)); // 1 900 years ago
}

TEST(ParseTime, RefusesWhatIsNotATime) {
    for (const char* bad : {"",
                            "h",
                            "1",
                            "1y",
                            "-1h",
                            "1.5h",
                            "yesterday",
                            "2026-13-01",
                            "2026-02-30",
                            "2026-12-1",
                            "2026-12-14T25:00",
                            "2026-12-14T10",
                            "2026-12-14T10:60",
                            "2026-12-14T10:00:61",
                            "2026-12-14T10:00Zx",
                            "2026-12-14T10:00+1",
                            "2026-12-14T10:00:00.",
                            "2026-12-14Z",
                            "2026/12/14",
                            "99999999999h"})
        EXPECT_FALSE(parseTime(bad, k10am)) << bad;
}

} // namespace
} // namespace rangefinder::history
