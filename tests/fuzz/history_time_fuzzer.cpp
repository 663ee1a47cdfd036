// SPDX-License-Identifier: Apache-2.0
// Fuzzes the history's --since parser (parseTime) and the query it feeds (History::list).
#include <filesystem>
#include <string>

#include "app/history/history.h"
#include "app/history/timestamp.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/unit/drivers/gpio/socket_test_support.h"

using namespace rangefinder;

namespace {

constexpr std::int64_t kNow = 1797242400123; // 2026-12-14T10:00:00.123Z

// A history of a reading a day for the week before kNow, for the whole run.
struct Store {
    drivers::testing_support::TempDir dir;
    history::History history = open(dir.file("history.db"));

    static history::History open(const std::filesystem::path& path) {
        auto h = history::History::open(path);
        if (!h)
            fuzz::broken("cannot open the history: " + h.error().message);
        for (int day = 7; day > 0; --day) {
            history::HistoryRecord r;
            r.unixMs = kNow - day * 86'400'000LL;
            r.status = "ok";
            r.distanceCm = 30 + day;
            r.config = "fuzz";
            if (!h->append(r))
                fuzz::broken("cannot append");
        }
        return std::move(*h);
    }
};

void query(std::int64_t since, std::size_t limit) {
    static Store store;
    const auto entries = store.history.list(since, limit);
    fuzz::check(entries.has_value(), "the query failed");
    fuzz::check(entries->size() <= limit, "more readings than the limit");
    for (std::size_t i = 0; i < entries->size(); ++i) {
        fuzz::check((*entries)[i].record.unixMs >= since, "a reading before --since");
        if (i > 0)
            fuzz::check((*entries)[i].id < (*entries)[i - 1].id, "not newest first");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto since = history::parseTime(fuzz::text(data, size), kNow);
    if (!since)
        return 0;
    // What the history prints ("no readings since ..."), it reads back.
    const std::string printed = history::formatUtc(*since);
    fuzz::check(history::parseTime(printed, kNow) == since, printed + " reads back otherwise");
    fuzz::check(history::compactUtc(*since).size() == 16, "a file name time of another length");
    query(*since, size % 10);
    return 0;
}
