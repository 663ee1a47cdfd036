// SPDX-License-Identifier: Apache-2.0
// Tests of the daemon's Store on the history: the row a reading becomes, saving, and what
// happens without a usable database.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/daemon/history_store.h"
#include "app/ranging/area_cubic_model.h"
#include "tests/unit/support/detections.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::daemon {
namespace {

using test::seen;

using namespace std::chrono_literals;

appliance::Completed reading() {
    const ranging::AreaCubicModel model;
    appliance::Completed done;
    for (int i = 0; i < 4; ++i) {
        appliance::Sample s;
        s.pair = ranging::measurePair(seen(13466.3 + i, {330, 240}), seen(13466.3 - i, {310, 240}),
                                      model);
        s.skew = std::chrono::milliseconds(i);
        done.samples.push_back(s);
    }
    std::vector<ranging::PairReading> pairs;
    for (const auto& s : done.samples)
        pairs.push_back(s.pair);
    done.reading = ranging::combine(pairs, model);
    done.method = "thesis_cubic";
    return done;
}

TEST(AHistoryRow, CarriesTheReadingsFigures) {
    const history::HistoryRecord r = toRecord(reading(), 1765700000000, 12.5, "[vision]\n");
    EXPECT_EQ(r.unixMs, 1765700000000);
    EXPECT_EQ(r.status, "ok");
    ASSERT_TRUE(r.distanceCm);
    EXPECT_NEAR(*r.distanceCm, 32.58, 0.01);
    EXPECT_EQ(r.pairs, 4);
    EXPECT_EQ(r.measured, 4);
    EXPECT_NEAR(*r.left.area, 13467.8, 1e-9);
    EXPECT_NEAR(*r.left.cx, 330, 1e-9);
    EXPECT_NEAR(*r.right.cx, 310, 1e-9);
    EXPECT_NEAR(*r.skewMs, 3, 1e-9);
    EXPECT_EQ(*r.latencyMs, 12.5);
    EXPECT_EQ(r.model, "thesis_cubic");
    EXPECT_EQ(r.config, "[vision]\n");
}

TEST(AHistoryRow, OfAFailedReadingHasNoDistance) {
    appliance::Completed done;
    done.reading.status = ranging::Status::NoTarget;
    done.reading.pairs = 10;
    const history::HistoryRecord r = toRecord(done, 1, std::nullopt, "");
    EXPECT_EQ(r.status, "no_target");
    EXPECT_FALSE(r.distanceCm);
    EXPECT_FALSE(r.left.area);
}

TEST(TheHistoryStore, SavesAndNumbersReadings) {
    test::TempDir dir;
    HistoryStore store("cfg");
    ASSERT_TRUE(store.open(dir / "state/history.db")); // creates the folder
    EXPECT_EQ(*store.save(reading()), 1);
    EXPECT_EQ(*store.save(reading()), 2);
    auto h = history::History::openReadOnly(dir / "state/history.db");
    ASSERT_TRUE(h);
    EXPECT_EQ(*h->count(), 2);
}

TEST(TheHistoryStore, MovesADamagedDatabaseAsideAndStartsAfresh) {
    test::TempDir dir;
    dir.write("history.db", "this is not an SQLite database, it is a shopping list\n");
    HistoryStore store("cfg");
    ASSERT_TRUE(store.open(dir / "history.db"));
    EXPECT_EQ(*store.save(reading()), 1);
    bool aside = false;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
        aside = aside || entry.path().filename().string().rfind("history.db.corrupt-", 0) == 0;
    EXPECT_TRUE(aside);
}

TEST(TheHistoryStore, WithoutADatabaseSaysWhyEachReadingIsNotSaved) {
    HistoryStore store("cfg");
    EXPECT_FALSE(store.open("/proc/no/such/dir/history.db"));
    auto saved = store.save(reading());
    ASSERT_FALSE(saved);
    EXPECT_EQ(saved.error().kind, appliance::SaveFailure::Other);
    EXPECT_FALSE(saved.error().message.empty());
}

// Issue 14, defect 9: readings waiting for a full disk were dropped at SIGTERM without a word;
// the daemon now tries a last save and logs how many are lost.
TEST(TheHistoryStore, AtShutdownTriesALastSaveAndCountsWhatIsLost) {
    test::TempDir dir;
    HistoryStore store("cfg");
    history::HistoryOptions small;
    small.maxBytes = 48 * 1024; // fills up like a full disk
    ASSERT_TRUE(store.open(dir / "history.db", small));
    for (int i = 0; i < 100000 && store.save(reading()); ++i) {
    }
    ASSERT_EQ(store.waiting(), 1u);
    EXPECT_FALSE(store.save(reading()));
    EXPECT_EQ(store.waiting(), 2u);
    EXPECT_EQ(store.lastSave(), 2u);

    HistoryStore roomy("cfg");
    ASSERT_TRUE(roomy.open(dir / "other.db"));
    EXPECT_EQ(roomy.lastSave(), 0u);
}

} // namespace
} // namespace rangefinder::daemon
