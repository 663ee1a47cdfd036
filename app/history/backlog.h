// SPDX-License-Identifier: Apache-2.0
// Readings the store could not save yet (disk full, I/O error), kept in memory to retry.
#pragma once

#include <cstddef>
#include <deque>

#include <tl/expected.hpp>

#include "app/history/history.h"

namespace rangefinder::history {

// The daemon appends through this: a reading that fails to save waits here, measuring goes
// on, and each later save first retries the waiting ones in order. Bounded: past `capacity`
// the oldest waiting reading is dropped (and counted), so a disk that stays full cannot eat
// the memory of a device that runs for months.
class Backlog {
public:
    explicit Backlog(std::size_t capacity = 1000) : capacity_(capacity) {}

    // Queues `record` behind the waiting ones and saves as many as the store takes, oldest
    // first. Returns the id of `record` when it was saved, else the error that stopped the
    // flush (the record then waits here).
    tl::expected<std::int64_t, HistoryError> append(History& history, HistoryRecord record);

    // Retries the waiting readings, oldest first; how many were saved, or the first error.
    // A reading the store refuses as Kind::Invalid is dropped (and counted), not retried.
    tl::expected<std::size_t, HistoryError> flush(History& history);

    std::size_t waiting() const { return waiting_.size(); }
    std::size_t dropped() const { return dropped_; }

private:
    std::size_t capacity_;
    std::deque<HistoryRecord> waiting_;
    std::size_t dropped_ = 0;
    tl::expected<std::int64_t, HistoryError> last_ = 0; // of the last reading handled
};

} // namespace rangefinder::history
