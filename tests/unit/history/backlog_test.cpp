// SPDX-License-Identifier: Apache-2.0
// Tests of the retry queue: readings wait while the disk is full and are saved in order after.
#include <gtest/gtest.h>

#include "app/history/backlog.h"
#include "tests/unit/history/sample_record.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::history {
namespace {

constexpr std::int64_t k10am = 1797242400000;

class ABacklog : public ::testing::Test {
protected:
    void SetUp() override {
        auto h = History::open(dir_ / "history.db");
        ASSERT_TRUE(h) << h.error().message;
        history_.emplace(std::move(*h));
    }
    // Fills the store up to a small size limit.
    void fill() {
        ASSERT_TRUE(history_->setMaxBytes(48 * 1024));
        for (int i = 0; i < 100000; ++i)
            if (!history_->append(test::sampleRecord(k10am - 100000 + i)))
                return;
        FAIL() << "never filled up";
    }

    rangefinder::test::TempDir dir_;
    std::optional<History> history_;
};

TEST_F(ABacklog, SavesAtOnceWhenTheStoreTakesIt) {
    Backlog backlog;
    const auto id = backlog.append(*history_, test::sampleRecord(k10am));
    ASSERT_TRUE(id);
    EXPECT_TRUE(history_->find(*id).value());
    EXPECT_EQ(backlog.waiting(), 0u);
}

TEST_F(ABacklog, KeepsReadingsWhileFullAndSavesThemInOrderOnceThereIsSpace) {
    fill();
    const std::int64_t before = history_->count().value();
    Backlog backlog;
    for (int i = 0; i < 3; ++i) {
        const auto id = backlog.append(*history_, test::sampleRecord(k10am + i));
        ASSERT_FALSE(id);
        EXPECT_EQ(id.error().kind, HistoryError::Kind::Full);
    }
    EXPECT_EQ(backlog.waiting(), 3u);
    EXPECT_EQ(history_->count().value(), before);

    ASSERT_TRUE(history_->setMaxBytes(std::nullopt));
    const auto id = backlog.append(*history_, test::sampleRecord(k10am + 3));
    ASSERT_TRUE(id) << id.error().message;
    EXPECT_EQ(backlog.waiting(), 0u);
    const auto newest = history_->list(k10am, 10).value();
    ASSERT_EQ(newest.size(), 4u);
    EXPECT_EQ(newest[0].id, *id);
    for (std::size_t i = 0; i + 1 < newest.size(); ++i)
        EXPECT_GT(newest[i].id, newest[i + 1].id) << "saved in the order they were measured";
}

TEST_F(ABacklog, DropsTheOldestPastItsCapacityAndCountsThem) {
    fill();
    Backlog backlog(2);
    for (int i = 0; i < 5; ++i)
        EXPECT_FALSE(backlog.append(*history_, test::sampleRecord(k10am + i)));
    EXPECT_EQ(backlog.waiting(), 2u);
    EXPECT_EQ(backlog.dropped(), 3u);
    ASSERT_TRUE(history_->setMaxBytes(std::nullopt));
    EXPECT_EQ(backlog.flush(*history_).value(), 2u);
    const auto saved = history_->list(k10am, 10).value();
    ASSERT_EQ(saved.size(), 2u);
    EXPECT_EQ(saved[0].record.unixMs, k10am + 4);
    EXPECT_EQ(saved[1].record.unixMs, k10am + 3);
}

TEST_F(ABacklog, DropsAReadingTheStoreRefusesSoItDoesNotBlockTheOthers) {
    Backlog backlog;
    HistoryRecord bad = test::sampleRecord(k10am);
    bad.measured = bad.pairs + 1;
    const auto refused = backlog.append(*history_, bad);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().kind, HistoryError::Kind::Invalid);
    EXPECT_EQ(backlog.waiting(), 0u);
    EXPECT_EQ(backlog.dropped(), 1u);
    EXPECT_TRUE(backlog.append(*history_, test::sampleRecord(k10am + 1)));
}

} // namespace
} // namespace rangefinder::history
