// SPDX-License-Identifier: Apache-2.0
// The outbox pump: read unsent rows, publish within window and rate, mark on PUBACK.
#include "app/telemetry/outbox_pump.h"

#include <algorithm>

#include "app/history/timestamp.h"
#include "app/telemetry/messages.h"

namespace rangefinder::telemetry {

OutboxPump::OutboxPump(history::History& history, PumpSettings settings)
    : history_(history), settings_(std::move(settings)) {
    settings_.rate = std::max(1, settings_.rate);
    settings_.window = std::max(1, settings_.window);
}

void OutboxPump::restart(Clock::time_point now) {
    queued_.clear();
    inFlight_.clear();
    lastRead_ = 0;
    drained_ = false;
    refused_.reset();
    tokens_ = 1;
    tokensAt_ = now;
}

void OutboxPump::addTokens(Clock::time_point now) {
    const double seconds = std::chrono::duration<double>(now - tokensAt_).count();
    tokens_ = std::min<double>(settings_.rate, tokens_ + seconds * settings_.rate);
    tokensAt_ = now;
}

tl::expected<void, std::string> OutboxPump::refill() {
    if (!queued_.empty() || drained_)
        return {};
    auto rows = history_.unpublished(lastRead_, static_cast<std::size_t>(settings_.window) * 4);
    if (!rows)
        return tl::unexpected(rows.error().message);
    // Acknowledged but not yet marked: already in the broker's hands.
    for (history::HistoryEntry& e : *rows)
        if (std::find(acked_.begin(), acked_.end(), e.id) == acked_.end())
            queued_.push_back(std::move(e));
    if (!rows->empty())
        lastRead_ = rows->back().id;
    drained_ = rows->empty();
    return {};
}

tl::expected<void, std::string> OutboxPump::pump(Clock::time_point now, const Send& send) {
    addTokens(now);
    while (!refused_ && inFlight_.size() < static_cast<std::size_t>(settings_.window) &&
           tokens_ >= 1) {
        if (auto ok = refill(); !ok)
            return ok;
        if (queued_.empty())
            return {};
        const history::HistoryEntry& e = queued_.front();
        auto mid = send(settings_.topic, readingPayload(e, settings_.device));
        if (!mid)
            return tl::unexpected(mid.error());
        inFlight_[*mid] = e.id;
        queued_.pop_front();
        tokens_ -= 1;
        ++sent_;
    }
    return {};
}

bool OutboxPump::acknowledged(int mid, int reasonCode, Clock::time_point now) {
    const auto it = inFlight_.find(mid);
    if (it == inFlight_.end())
        return false;
    const std::int64_t id = it->second;
    inFlight_.erase(it);
    if (reasonCode >= 0x80) { // refused (e.g. 0x87 not authorized): it stays in the outbox
        if (!refused_)
            refused_ = std::pair{id, reasonCode};
        return true;
    }
    if (acked_.empty())
        firstAck_ = now;
    acked_.push_back(id);
    return true;
}

tl::expected<std::int64_t, history::HistoryError> OutboxPump::commitMarks(Clock::time_point now,
                                                                          bool force) {
    if (acked_.empty())
        return 0;
    const bool due = force || acked_.size() >= settings_.markBatch ||
                     (firstAck_ && now - *firstAck_ >= settings_.markDelay);
    if (!due)
        return 0;
    auto marked = history_.markPublished(acked_, history::nowUnixMs());
    if (marked) {
        acked_.clear();
        firstAck_.reset();
    }
    return marked;
}

std::optional<Clock::time_point> OutboxPump::nextDeadline() const {
    std::optional<Clock::time_point> next;
    if (firstAck_)
        next = *firstAck_ + settings_.markDelay;
    const bool canSend = !refused_ && inFlight_.size() < static_cast<std::size_t>(settings_.window);
    if (canSend && (!queued_.empty() || !drained_) && tokens_ < 1) {
        const auto wait = std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>((1 - tokens_) / settings_.rate));
        const auto at = tokensAt_ + wait;
        next = next ? std::min(*next, at) : at;
    }
    return next;
}

} // namespace rangefinder::telemetry
