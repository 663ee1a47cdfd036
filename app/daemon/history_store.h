// SPDX-License-Identifier: Apache-2.0
// The appliance's Store on the SQLite history: each reading becomes a HistoryRecord, a reading
// that cannot be saved waits in the backlog and is saved first next time.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "app/appliance/ports.h"
#include "app/history/backlog.h"
#include "app/history/history.h"

namespace rangefinder::daemon {

// The history row of a finished reading (pure: tested on its own).
history::HistoryRecord toRecord(const appliance::Completed& done, std::int64_t unixMs,
                                std::optional<double> latencyMs, const std::string& config);

class HistoryStore final : public appliance::Store {
public:
    // `config` is the settings text stored with every reading.
    explicit HistoryStore(std::string config) : config_(std::move(config)) {}

    // Opens (or creates) the database; a damaged one is moved aside and a fresh one started.
    // Without a usable database the daemon still measures; save() then says why not.
    [[nodiscard]] tl::expected<void, std::string> open(const std::filesystem::path& path,
                                                       const history::HistoryOptions& options = {});

    tl::expected<std::int64_t, appliance::SaveError>
    save(const appliance::Completed& done) override;

    // Retries the readings waiting after a failure (disk full); call it from a timer.
    void retry();
    std::size_t waiting() const { return backlog_.waiting(); }
    // At shutdown: one last save of the waiting readings; how many are still waiting (lost).
    std::size_t lastSave();

private:
    std::string config_;
    std::optional<history::History> history_;
    std::string unavailable_ = "history not opened";
    history::Backlog backlog_;
};

} // namespace rangefinder::daemon
