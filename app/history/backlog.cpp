// SPDX-License-Identifier: Apache-2.0
// The bounded retry queue in front of the history store.
#include "app/history/backlog.h"

namespace rangefinder::history {

tl::expected<std::size_t, HistoryError> Backlog::flush(History& history) {
    std::size_t saved = 0;
    while (!waiting_.empty()) {
        auto id = history.append(waiting_.front());
        if (!id && id.error().kind != HistoryError::Kind::Invalid)
            return tl::unexpected(id.error());
        // A reading the store will never take must not hold up the ones behind it.
        waiting_.pop_front();
        if (id)
            ++saved;
        else
            ++dropped_;
        last_ = std::move(id);
    }
    return saved;
}

tl::expected<std::int64_t, HistoryError> Backlog::append(History& history, HistoryRecord record) {
    if (waiting_.size() >= capacity_ && !waiting_.empty()) {
        waiting_.pop_front();
        ++dropped_;
    }
    waiting_.push_back(std::move(record));
    if (auto saved = flush(history); !saved)
        return tl::unexpected(saved.error());
    return last_; // the queue is empty, so the last one handled was `record`
}

} // namespace rangefinder::history
