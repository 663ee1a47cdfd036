// SPDX-License-Identifier: Apache-2.0
// The history as the outbox: unsent readings go out oldest first, within a window and a rate,
// and are marked sent (in SQLite) only when the broker's PUBACK for them arrived.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "app/history/history.h"

namespace rangefinder::telemetry {

using Clock = std::chrono::steady_clock;

// Sends one QoS 1 message; its message id, or why not.
using Send = std::function<tl::expected<int, std::string>(const std::string& topic,
                                                          const std::string& payload)>;

struct PumpSettings {
    std::string device;
    std::string topic;          // the reading topic
    int rate = 20;              // readings per second at most (a second's worth may go at once)
    int window = 20;            // sent and not yet acknowledged, at most
    std::size_t markBatch = 64; // marks committed together, at most
    std::chrono::milliseconds markDelay{100}; // an acknowledged reading waits this long
};

class OutboxPump {
public:
    OutboxPump(history::History& history, PumpSettings settings);

    // A new connection: nothing is in flight; sending starts again at the oldest unsent
    // reading (the ones in flight on the old connection may arrive twice: at least once).
    void restart(Clock::time_point now);
    // Sends what the window and the rate allow. The error is the history's or the send's.
    tl::expected<void, std::string> pump(Clock::time_point now, const Send& send);
    // A PUBACK. True when it was one of the readings; a reason code >= 0x80 (refused) leaves
    // the reading unsent and is kept in refused().
    bool acknowledged(int mid, int reasonCode, Clock::time_point now);
    // Commits the acknowledged readings' marks when a batch is full or has waited its delay
    // (or now, with `force`); how many were marked.
    tl::expected<std::int64_t, history::HistoryError> commitMarks(Clock::time_point now,
                                                                  bool force);

    // When pump() or commitMarks() next has work (nullopt: nothing to do until an event).
    std::optional<Clock::time_point> nextDeadline() const;
    std::size_t inFlight() const { return inFlight_.size(); }
    std::size_t acknowledgedNotMarked() const { return acked_.size(); }
    // The first refusal since restart(): the topic's reading id and the reason code.
    const std::optional<std::pair<std::int64_t, int>>& refused() const { return refused_; }
    std::uint64_t sent() const { return sent_; }

private:
    tl::expected<void, std::string> refill();
    void addTokens(Clock::time_point now);

    history::History& history_;
    PumpSettings settings_;
    std::deque<history::HistoryEntry> queued_; // read from the outbox, not sent yet
    std::int64_t lastRead_ = 0;                // the highest id read into queued_
    bool drained_ = false;                     // the outbox had nothing after lastRead_
    std::map<int, std::int64_t> inFlight_;     // message id -> reading id
    std::vector<std::int64_t> acked_;
    std::optional<Clock::time_point> firstAck_;
    double tokens_ = 0;
    Clock::time_point tokensAt_{};
    std::optional<std::pair<std::int64_t, int>> refused_;
    std::uint64_t sent_ = 0;

public:
    // A reading was committed: look in the outbox again.
    void poke() { drained_ = false; }
};

} // namespace rangefinder::telemetry
