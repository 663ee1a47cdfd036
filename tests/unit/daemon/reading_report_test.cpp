// SPDX-License-Identifier: Apache-2.0
// Tests of what a reading leaves behind: its journal fields and message, and the two latencies
// (press -> LCD in the journal, press -> result in the history row).
#include <algorithm>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/daemon/history_store.h"
#include "app/daemon/service.h"
#include "app/ranging/area_cubic_model.h"
#include "app/ranging/statistics.h"
#include "tests/unit/support/detections.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::daemon {
namespace {

using test::seen;

using namespace std::chrono_literals;
using ::testing::Contains;
using ::testing::EndsWith;
using ::testing::Not;
using ::testing::StartsWith;

// Four pairs of a disc at 32.6 cm, skews 0-3 ms, pressed at 10 s, made 50 ms and shown 120 ms
// after the press.
appliance::Completed reading() {
    const ranging::AreaCubicModel model;
    appliance::Completed done;
    for (int i = 0; i < 4; ++i) {
        appliance::Sample s;
        s.pair = ranging::measurePair(seen(13466.3), seen(13466.3), model);
        s.skew = std::chrono::milliseconds(i);
        done.samples.push_back(s);
    }
    std::vector<ranging::PairReading> pairs;
    for (const auto& s : done.samples)
        pairs.push_back(s.pair);
    done.reading = ranging::combine(pairs, model);
    done.method = "thesis_cubic";
    done.pressedAt = 10s;
    done.resultAt = 10s + 50ms;
    done.shownAt = 10s + 120ms;
    return done;
}

TEST(AReadingsJournalEntry, CarriesEveryFieldOfTheReading) {
    const auto fields = journalFields(reading(), appliance::Saved(7));
    EXPECT_THAT(fields, Contains("RANGEFINDER_EVENT=reading"));
    EXPECT_THAT(fields, Contains("PRIORITY=6"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_STATUS=ok"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_DISTANCE_CM=32.580"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_STDDEV_CM=0.0000"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_PAIRS=4"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_MEASURED=4"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_LEFT_AREA=13466.3"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_RIGHT_AREA=13466.3"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_SKEW_MS=3.00")); // the largest of the pairs
    EXPECT_THAT(fields, Contains("RANGEFINDER_METHOD=thesis_cubic"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_CONTINUOUS=0"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_HISTORY_ID=7"));
    EXPECT_THAT(fields,
                Contains(StartsWith("MESSAGE=reading ok 32.58 cm +-0.00 (s/sqrt(n)) n=4/4")));
}

TEST(AReadingsJournalEntry, SaysTheDiscsTiltWhenTheReadingHasOne) {
    appliance::Completed done = reading();
    done.reading.tiltDeg = ranging::summarize(std::vector<double>{31.2, 31.4, 31.6, 31.8});
    EXPECT_THAT(journalFields(done, appliance::Saved(7)), Contains("RANGEFINDER_TILT_DEG=31.5"));
}

TEST(AReadingsJournalEntry, HasNoTiltWhenTheModelSeesNone) {
    // The thesis' cubic knows no intrinsics, so it cannot see a tilt.
    EXPECT_THAT(journalFields(reading(), appliance::Saved(7)),
                Not(Contains(StartsWith("RANGEFINDER_TILT_DEG="))));
}

TEST(AReadingsJournalEntry, SaysPressToLcdAsItsLatency) {
    EXPECT_THAT(journalFields(reading(), appliance::Saved(7)),
                Contains("RANGEFINDER_LATENCY_MS=120.00"));
    EXPECT_THAT(readingMessage(reading(), appliance::Saved(7)), EndsWith("latency 120.0 ms"));
}

TEST(AReadingsJournalEntry, OfAnUnsavedReadingIsAWarningWithoutAnId) {
    const appliance::Saved lost = tl::unexpected(appliance::SaveError{});
    const auto fields = journalFields(reading(), lost);
    EXPECT_THAT(fields, Contains("PRIORITY=4"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_HISTORY_ID=-1"));
    EXPECT_THAT(fields, Contains(EndsWith(" NOT SAVED")));
}

TEST(AReadingsJournalEntry, OfAFrozenLiveReadingSaysContinuous) {
    appliance::Completed done = reading();
    done.kind = appliance::ReadingKind::Freeze;
    EXPECT_THAT(journalFields(done, appliance::Saved(1)), Contains("RANGEFINDER_CONTINUOUS=1"));
}

TEST(AReadingsJournalEntry, OfNoTargetHasNoDistance) {
    appliance::Completed done;
    done.reading.status = ranging::Status::NoTarget;
    done.reading.pairs = 10;
    const auto fields = journalFields(done, appliance::Saved(2));
    EXPECT_THAT(fields, Contains("RANGEFINDER_STATUS=no_target"));
    EXPECT_THAT(fields, Contains("RANGEFINDER_DISTANCE_CM=-1.000"));
    EXPECT_THAT(fields, Contains("MESSAGE=reading no_target n=10 latency 0.0 ms"));
}

TEST(AReadingsHistoryRow, SaysPressToResultAsItsLatency) {
    test::TempDir dir;
    HistoryStore store("cfg");
    ASSERT_TRUE(store.open(dir / "history.db"));
    auto id = store.save(reading());
    ASSERT_TRUE(id);
    auto h = history::History::openReadOnly(dir / "history.db");
    ASSERT_TRUE(h);
    auto entry = h->find(*id);
    ASSERT_TRUE(entry && *entry);
    EXPECT_DOUBLE_EQ(*(*entry)->record.latencyMs, 50.0);
    EXPECT_DOUBLE_EQ(*(*entry)->record.skewMs, 3.0);
}

} // namespace
} // namespace rangefinder::daemon
