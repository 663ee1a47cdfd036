// SPDX-License-Identifier: Apache-2.0
// Tests of the outbox pump on a real history and a scripted sender: order, window, rate,
// marking only on PUBACK, refusals, and a restart resending what was in flight.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/telemetry/outbox_pump.h"
#include "tests/unit/history/sample_record.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::telemetry {
namespace {

using namespace std::chrono_literals;

class AnOutboxPump : public ::testing::Test {
protected:
    void SetUp() override {
        for (int i = 0; i < 10; ++i)
            ASSERT_TRUE(history_.append(history::test::sampleRecord(1797242400000 + i)));
    }
    // The sender records reading ids in send order and hands out message ids 1, 2, ...
    Send sender() {
        return [this](const std::string& topic, const std::string& payload) {
            EXPECT_EQ(topic, "rf/d/reading");
            sentIds_.push_back(nlohmann::json::parse(payload)["id"].get<std::int64_t>());
            return tl::expected<int, std::string>(++mid_);
        };
    }
    OutboxPump pump(int rate = 1000, int window = 4) {
        return OutboxPump(history_, PumpSettings{"d", "rf/d/reading", rate, window, 64, 100ms});
    }

    test::TempDir dir_;
    history::History history_ = history::History::open(dir_ / "h.db").value();
    std::vector<std::int64_t> sentIds_;
    int mid_ = 0;
    Clock::time_point t0_ = Clock::now();
};

TEST_F(AnOutboxPump, SendsOldestFirstWithinItsWindow) {
    OutboxPump p = pump();
    p.restart(t0_);
    ASSERT_TRUE(p.pump(t0_ + 1s, sender()));
    EXPECT_EQ(sentIds_, (std::vector<std::int64_t>{1, 2, 3, 4}));
    EXPECT_EQ(p.inFlight(), 4u);
    EXPECT_TRUE(p.acknowledged(1, 0, t0_ + 1s));
    EXPECT_TRUE(p.acknowledged(2, 0x10, t0_ + 1s)); // "no matching subscribers" is a success
    ASSERT_TRUE(p.pump(t0_ + 1s, sender()));
    EXPECT_EQ(sentIds_, (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6}));
}

TEST_F(AnOutboxPump, MarksReadingsSentOnlyOnceTheBrokerAcknowledgedThem) {
    OutboxPump p = pump();
    p.restart(t0_);
    ASSERT_TRUE(p.pump(t0_ + 1s, sender()));
    EXPECT_EQ(p.commitMarks(t0_ + 2s, true).value(), 0) << "sent is not acknowledged";
    EXPECT_EQ(history_.unpublishedCount().value(), 10);
    p.acknowledged(1, 0, t0_ + 2s);
    p.acknowledged(3, 0, t0_ + 2s);
    EXPECT_EQ(p.commitMarks(t0_ + 2s + 50ms, false).value(), 0) << "waits for its batch";
    EXPECT_EQ(p.commitMarks(t0_ + 2s + 100ms, false).value(), 2);
    EXPECT_FALSE(history_.find(1).value()->publishedUnixMs == std::nullopt);
    EXPECT_TRUE(history_.find(2).value()->publishedUnixMs == std::nullopt);
    EXPECT_EQ(history_.unpublishedCount().value(), 8);
}

TEST_F(AnOutboxPump, KeepsAReadingTheBrokerRefusedAndStopsSending) {
    OutboxPump p = pump();
    p.restart(t0_);
    ASSERT_TRUE(p.pump(t0_ + 1s, sender()));
    EXPECT_TRUE(p.acknowledged(1, 0x87, t0_ + 1s)); // not authorized
    ASSERT_TRUE(p.refused());
    EXPECT_EQ(p.refused()->first, 1);
    EXPECT_EQ(p.refused()->second, 0x87);
    ASSERT_TRUE(p.pump(t0_ + 2s, sender()));
    EXPECT_EQ(sentIds_.size(), 4u);
    p.commitMarks(t0_ + 3s, true);
    EXPECT_EQ(history_.unpublishedCount().value(), 10);
}

TEST_F(AnOutboxPump, SendsWhatWasInFlightAgainAfterARestart) {
    OutboxPump p = pump();
    p.restart(t0_);
    ASSERT_TRUE(p.pump(t0_ + 1s, sender()));
    p.acknowledged(1, 0, t0_ + 1s); // acknowledged, mark not committed yet
    p.restart(t0_ + 2s);            // the connection dropped
    ASSERT_TRUE(p.pump(t0_ + 3s, sender()));
    EXPECT_EQ(sentIds_, (std::vector<std::int64_t>{1, 2, 3, 4, 2, 3, 4, 5}));
    EXPECT_EQ(p.commitMarks(t0_ + 3s, true).value(), 1);
}

TEST_F(AnOutboxPump, KeepsToItsRate) {
    OutboxPump p = pump(/*rate=*/2, /*window=*/100);
    p.restart(t0_);
    ASSERT_TRUE(p.pump(t0_, sender()));
    EXPECT_EQ(sentIds_.size(), 1u);
    ASSERT_TRUE(p.pump(t0_ + 400ms, sender()));
    EXPECT_EQ(sentIds_.size(), 1u);
    ASSERT_TRUE(p.nextDeadline());
    EXPECT_LE(*p.nextDeadline(), t0_ + 500ms);
    ASSERT_TRUE(p.pump(t0_ + 500ms, sender()));
    EXPECT_EQ(sentIds_.size(), 2u);
    ASSERT_TRUE(p.pump(t0_ + 10s, sender())); // at most a second's worth at once
    EXPECT_EQ(sentIds_.size(), 4u);
}

TEST_F(AnOutboxPump, FindsAReadingCommittedAfterItRanDry) {
    OutboxPump p = pump(1000, 100);
    p.restart(t0_);
    ASSERT_TRUE(p.pump(t0_ + 1s, sender()));
    EXPECT_EQ(sentIds_.size(), 10u);
    ASSERT_TRUE(history_.append(history::test::sampleRecord(1797242500000)));
    ASSERT_TRUE(p.pump(t0_ + 2s, sender()));
    EXPECT_EQ(sentIds_.size(), 10u) << "dry until poked";
    p.poke();
    ASSERT_TRUE(p.pump(t0_ + 2s, sender()));
    EXPECT_EQ(sentIds_.back(), 11);
}

} // namespace
} // namespace rangefinder::telemetry
