// SPDX-License-Identifier: Apache-2.0
// The durable measurement history: one SQLite row per reading, committed before append returns.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "app/history/history_error.h"
#include "app/history/history_record.h"
#include "app/history/sqlite_handle.h"

namespace rangefinder::history {

inline constexpr const char* kDefaultPath = "/var/lib/rangefinder/history.db";

// $STATE_DIRECTORY/history.db under systemd (StateDirectory=), else kDefaultPath.
std::filesystem::path defaultPath();

// The schema version this build writes (PRAGMA user_version).
// Version 2 added the outbox marking (readings.published_unix_ms), 3 the consistency columns,
// 4 the disc's tilt (readings.tilt_deg).
inline constexpr int kSchemaVersion = 4;
// The oldest version openReadOnly still reads (its readings show as not sent).
inline constexpr int kOldestReadableVersion = 1;

struct HistoryOptions {
    int busyTimeoutMs = 5000;
    // A cap on the database size (rounded down to whole pages); appends past it fail with
    // Kind::Full like a full disk. nullopt: only the disk limits it.
    std::optional<std::int64_t> maxBytes;
};

class History {
public:
    // Opens (creating it and its schema if needed) for reading and writing: WAL journal,
    // synchronous=FULL, foreign keys on, migrations applied. A file that is not a database
    // or is damaged -> Kind::Corrupt; see openRecovering.
    static tl::expected<History, HistoryError> open(const std::filesystem::path& path,
                                                    const HistoryOptions& options = {});

    // Opens an existing history for reading only; safe while the daemon writes (WAL).
    static tl::expected<History, HistoryError> openReadOnly(const std::filesystem::path& path,
                                                            const HistoryOptions& options = {});

    History(const History&) = delete;
    History& operator=(const History&) = delete;
    History(History&&) noexcept = default;
    History& operator=(History&&) noexcept = default;
    ~History() = default;

    // Stores one reading in its own transaction, durable (fsync'd) when this returns the
    // row id. On any error the transaction is rolled back and the store stays usable: the
    // caller keeps the record and calls append again later (Kind::Full: once space is freed).
    tl::expected<std::int64_t, HistoryError> append(const HistoryRecord& record);

    // Readings at or after `sinceUnixMs` (all when nullopt), newest first, at most `limit`.
    tl::expected<std::vector<HistoryEntry>, HistoryError>
    list(std::optional<std::int64_t> sinceUnixMs, std::size_t limit) const;

    // The reading with this id, or nullopt.
    tl::expected<std::optional<HistoryEntry>, HistoryError> find(std::int64_t id) const;

    tl::expected<std::int64_t, HistoryError> count() const;

    // The outbox: readings the broker has not acknowledged, oldest (lowest id) first, with
    // ids above `afterId`, at most `limit`.
    tl::expected<std::vector<HistoryEntry>, HistoryError> unpublished(std::int64_t afterId,
                                                                      std::size_t limit) const;
    tl::expected<std::int64_t, HistoryError> unpublishedCount() const;
    // Marks these readings published at `unixMs`, in one durable transaction; how many were
    // marked (an id marked already, or unknown, is left as it is).
    tl::expected<std::int64_t, HistoryError> markPublished(const std::vector<std::int64_t>& ids,
                                                           std::int64_t unixMs);

    // PRAGMA integrity_check; Kind::Corrupt with its first findings when it is not "ok".
    tl::expected<void, HistoryError> integrityCheck() const;

    // Changes the size cap of this connection (see HistoryOptions::maxBytes).
    tl::expected<void, HistoryError> setMaxBytes(std::optional<std::int64_t> maxBytes);

    int schemaVersion() const { return schemaVersion_; }
    const std::filesystem::path& path() const { return path_; }

private:
    History(std::filesystem::path path, DbHandle db);

    HistoryError error(int code, const std::string& what) const;
    tl::expected<void, HistoryError> exec(const char* sql, const char* what) const;
    tl::expected<StmtHandle, HistoryError> prepare(const char* sql) const;
    tl::expected<void, HistoryError> configure(const HistoryOptions& options, bool readOnly);
    tl::expected<void, HistoryError> migrate();
    tl::expected<std::int64_t, HistoryError> insert(const HistoryRecord& record);
    tl::expected<std::vector<HistoryEntry>, HistoryError> select(sqlite3_stmt* stmt) const;
    std::string selectEntry() const;

    std::filesystem::path path_;
    DbHandle db_; // declared before the statements: they are finalized first
    StmtHandle insertConfig_, selectConfig_, insertReading_;
    int schemaVersion_ = 0;
};

// What openRecovering did: the open store and, when the old file was unusable, where it went.
struct Recovered {
    History history;
    std::optional<std::filesystem::path> movedAside;
    std::optional<HistoryError> reason; // why it was moved aside
};

// Renames a damaged database (and its -wal and -shm files) to
// "<path>.corrupt-20261214T100000Z" (time of `nowUnixMs`) and returns the new name.
tl::expected<std::filesystem::path, HistoryError> moveAside(const std::filesystem::path& path,
                                                            std::int64_t nowUnixMs);

// open(); if that says Kind::Corrupt (or integrity_check fails, when `check` is set), moves
// the file aside and opens a fresh history in its place.
tl::expected<Recovered, HistoryError> openRecovering(const std::filesystem::path& path,
                                                     std::int64_t nowUnixMs, bool check = false,
                                                     const HistoryOptions& options = {});

} // namespace rangefinder::history
