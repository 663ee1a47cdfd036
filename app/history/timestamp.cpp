// SPDX-License-Identifier: Apache-2.0
// ISO 8601 formatting and the parser of --since times, on std::chrono's civil calendar.
#include "app/history/timestamp.h"

#include <cctype>
#include <chrono>
#include <cstdio>

namespace rangefinder::history {
namespace {

using namespace std::chrono;

struct Civil {
    int year;
    unsigned month, day, hour, minute, second, millis;
};

Civil civil(std::int64_t unixMs) {
    const sys_time<milliseconds> t{milliseconds{unixMs}};
    const sys_days day = floor<days>(t);
    const year_month_day ymd{day};
    const hh_mm_ss<milliseconds> hms{t - day};
    return {int(ymd.year()),
            unsigned(ymd.month()),
            unsigned(ymd.day()),
            unsigned(hms.hours().count()),
            unsigned(hms.minutes().count()),
            unsigned(hms.seconds().count()),
            unsigned(hms.subseconds().count())};
}

// Reads exactly `width` digits at `pos`, advancing it.
std::optional<int> digits(std::string_view s, std::size_t& pos, std::size_t width) {
    if (pos + width > s.size())
        return std::nullopt;
    int v = 0;
    for (std::size_t i = 0; i < width; ++i) {
        const char c = s[pos + i];
        if (!std::isdigit(static_cast<unsigned char>(c)))
            return std::nullopt;
        v = v * 10 + (c - '0');
    }
    pos += width;
    return v;
}

bool take(std::string_view s, std::size_t& pos, char c) {
    if (pos < s.size() && s[pos] == c) {
        ++pos;
        return true;
    }
    return false;
}

std::optional<std::int64_t> parseRelative(std::string_view s, std::int64_t now) {
    if (s.size() < 2 || s.size() > 10)
        return std::nullopt;
    std::int64_t n = 0;
    for (char c : s.substr(0, s.size() - 1)) {
        if (!std::isdigit(static_cast<unsigned char>(c)))
            return std::nullopt;
        n = n * 10 + (c - '0');
    }
    std::int64_t unit = 0;
    switch (s.back()) {
    case 's':
        unit = 1000;
        break;
    case 'm':
        unit = 60 * 1000;
        break;
    case 'h':
        unit = 3600 * 1000;
        break;
    case 'd':
        unit = 86400 * 1000;
        break;
    case 'w':
        unit = 7 * 86400 * 1000;
        break;
    default:
        return std::nullopt;
    }
    return now - n * unit;
}

std::optional<std::int64_t> parseIso(std::string_view s) {
    std::size_t pos = 0;
    const auto y = digits(s, pos, 4);
    if (!y || !take(s, pos, '-'))
        return std::nullopt;
    const auto mo = digits(s, pos, 2);
    if (!mo || !take(s, pos, '-'))
        return std::nullopt;
    const auto d = digits(s, pos, 2);
    if (!d)
        return std::nullopt;
    const year_month_day ymd{year{*y}, month{unsigned(*mo)}, day{unsigned(*d)}};
    if (!ymd.ok())
        return std::nullopt;
    std::int64_t ms = duration_cast<milliseconds>(sys_days{ymd}.time_since_epoch()).count();
    if (pos == s.size())
        return ms;

    if (!take(s, pos, 'T') && !take(s, pos, ' '))
        return std::nullopt;
    const auto h = digits(s, pos, 2);
    if (!h || !take(s, pos, ':'))
        return std::nullopt;
    const auto mi = digits(s, pos, 2);
    if (!mi || *h > 23 || *mi > 59)
        return std::nullopt;
    int sec = 0, millis = 0;
    if (take(s, pos, ':')) {
        const auto se = digits(s, pos, 2);
        if (!se || *se > 59)
            return std::nullopt;
        sec = *se;
        if (take(s, pos, '.') || take(s, pos, ',')) {
            int scale = 100, count = 0;
            while (pos < s.size() && std::isdigit(static_cast<unsigned char>(s[pos]))) {
                millis += (s[pos] - '0') * scale;
                scale /= 10;
                ++pos;
                ++count;
            }
            if (count == 0 || count > 9)
                return std::nullopt;
        }
    }
    ms += ((*h * 60 + *mi) * 60 + sec) * 1000LL + millis;
    if (pos == s.size() || take(s, pos, 'Z'))
        return pos == s.size() ? std::optional(ms) : std::nullopt;

    const char sign = s[pos++];
    if (sign != '+' && sign != '-')
        return std::nullopt;
    const auto oh = digits(s, pos, 2);
    take(s, pos, ':');
    const auto om = digits(s, pos, 2);
    if (!oh || !om || *oh > 23 || *om > 59 || pos != s.size())
        return std::nullopt;
    // 10:00+01:00 is 09:00 UTC.
    const std::int64_t offset = (*oh * 60 + *om) * 60 * 1000LL;
    return sign == '+' ? ms - offset : ms + offset;
}

} // namespace

std::int64_t nowUnixMs() {
    return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

std::string formatUtc(std::int64_t unixMs) {
    const Civil c = civil(unixMs);
    char buf[48];
    std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02u:%02u:%02u.%03uZ", c.year, c.month, c.day,
                  c.hour, c.minute, c.second, c.millis);
    return buf;
}

std::string compactUtc(std::int64_t unixMs) {
    const Civil c = civil(unixMs);
    char buf[40];
    std::snprintf(buf, sizeof buf, "%04d%02u%02uT%02u%02u%02uZ", c.year, c.month, c.day, c.hour,
                  c.minute, c.second);
    return buf;
}

std::optional<std::int64_t> parseTime(std::string_view text, std::int64_t now) {
    const auto t = text.size() >= 10 && text[4] == '-' ? parseIso(text) : parseRelative(text, now);
    if (!t || *t < kEarliestUnixMs || *t > kLatestUnixMs)
        return std::nullopt;
    return t;
}

} // namespace rangefinder::history
