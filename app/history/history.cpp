// SPDX-License-Identifier: Apache-2.0
// The SQLite history store: connection setup, schema migrations, append and queries.
#include "app/history/history.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <system_error>

#include <sqlite3.h>

#include "app/history/sha256.h"
#include "app/history/timestamp.h"
#include "base/core/errno_text.h"
#include "base/core/regular_file.h"

namespace rangefinder::history {
namespace {

// "RFH1" in PRAGMA application_id marks the file as a rangefinder history, so the store
// never migrates someone else's database it was pointed at by mistake.
constexpr int kApplicationId = 0x52464831;

// Migration i takes the schema from version i to i + 1; each runs in one transaction with
// the user_version bump, so a crash leaves either the old or the new schema.
constexpr std::array<const char*, kSchemaVersion> kMigrations = {
    R"sql(
CREATE TABLE configs (
    id INTEGER PRIMARY KEY,
    sha256 TEXT NOT NULL UNIQUE CHECK (length(sha256) = 64),
    text TEXT NOT NULL
);
CREATE TABLE readings (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    time_utc TEXT NOT NULL,
    unix_ms INTEGER NOT NULL,
    status TEXT NOT NULL CHECK (status <> ''),
    distance_cm REAL,
    stddev_cm REAL,
    stderr_cm REAL,
    pairs INTEGER NOT NULL CHECK (pairs >= 0),
    measured INTEGER NOT NULL CHECK (measured >= 0 AND measured <= pairs),
    left_area REAL,
    left_cx REAL,
    left_cy REAL,
    right_area REAL,
    right_cx REAL,
    right_cy REAL,
    model TEXT NOT NULL,
    latency_ms REAL,
    skew_ms REAL,
    config_id INTEGER NOT NULL REFERENCES configs(id)
);
CREATE INDEX readings_by_time ON readings(unix_ms);
)sql",
    // The outbox: NULL until the broker acknowledged the reading (telemetry). Readings stored
    // before this version are not sent yet either. The partial index keeps the outbox query
    // and its count cheap however long the history grows.
    R"sql(
ALTER TABLE readings ADD COLUMN published_unix_ms INTEGER;
CREATE INDEX readings_unpublished ON readings(id) WHERE published_unix_ms IS NULL;
)sql",
    // The consistency rule (ranging/consistency.h): each camera's own distance, kept for an
    // inconsistent reading, and the methods a reading left out. NULL and '' before.
    R"sql(
ALTER TABLE readings ADD COLUMN left_distance_cm REAL;
ALTER TABLE readings ADD COLUMN right_distance_cm REAL;
ALTER TABLE readings ADD COLUMN dropped TEXT NOT NULL DEFAULT '';
)sql",
    // The disc's tilt (ranging/disc_pose.h), degrees from facing the rig: NULL before, and for a
    // reading whose model does not see it.
    R"sql(
ALTER TABLE readings ADD COLUMN tilt_deg REAL;
)sql",
};

// Followed by the published column (or NULL before schema version 2) and kSelectFrom.
constexpr const char* kSelectEntry =
    "SELECT r.id, r.time_utc, c.sha256, r.unix_ms, r.status, r.distance_cm, r.stddev_cm,"
    " r.stderr_cm, r.pairs, r.measured, r.left_area, r.left_cx, r.left_cy, r.right_area,"
    " r.right_cx, r.right_cy, r.model, r.latency_ms, r.skew_ms, c.text, ";
// Followed by kSelectFrom: the columns of schema version 3, or NULLs before.
constexpr const char* kSelectConsistency = ", r.left_distance_cm, r.right_distance_cm, r.dropped";
constexpr const char* kNoConsistency = ", NULL, NULL, ''";
// Followed by kSelectFrom: the column of schema version 4, or NULL before.
constexpr const char* kSelectTilt = ", r.tilt_deg";
constexpr const char* kNoTilt = ", NULL";
constexpr const char* kSelectFrom = " FROM readings r JOIN configs c ON c.id = r.config_id ";

const char* codeName(int code) {
    switch (code & 0xff) {
    case SQLITE_FULL:
        return "SQLITE_FULL";
    case SQLITE_IOERR:
        return "SQLITE_IOERR";
    case SQLITE_READONLY:
        return "SQLITE_READONLY";
    case SQLITE_CORRUPT:
        return "SQLITE_CORRUPT";
    case SQLITE_NOTADB:
        return "SQLITE_NOTADB";
    case SQLITE_CANTOPEN:
        return "SQLITE_CANTOPEN";
    case SQLITE_BUSY:
        return "SQLITE_BUSY";
    case SQLITE_LOCKED:
        return "SQLITE_LOCKED";
    case SQLITE_CONSTRAINT:
        return "SQLITE_CONSTRAINT";
    case SQLITE_PERM:
        return "SQLITE_PERM";
    default:
        return "SQLITE_ERROR";
    }
}

HistoryError makeError(HistoryError::Kind kind, const std::filesystem::path& path,
                       const std::string& what, int code = 0) {
    return {kind, "history " + path.string() + ": " + what, code};
}

// An error of `db` (or of the code alone, before there is a connection).
HistoryError sqliteError(sqlite3* db, const std::filesystem::path& path, int code,
                         const std::string& what) {
    std::string detail = db ? sqlite3_errmsg(db) : sqlite3_errstr(code);
    if (detail.empty() || detail == "not an error")
        detail = sqlite3_errstr(code);
    std::string message =
        what + ": " + detail + " (" + codeName(code) + ", code " + std::to_string(code) + ")";
    if (const int sysErrno = db ? sqlite3_system_errno(db) : 0; sysErrno != 0)
        message += ", " + std::string(core::errnoText(sysErrno));
    return makeError(kindOfSqliteCode(code), path, message, code);
}

void bindText(sqlite3_stmt* stmt, int index, const std::string& text) {
    sqlite3_bind_text(stmt, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
}

void bindReal(sqlite3_stmt* stmt, int index, const std::optional<double>& value) {
    if (value && std::isfinite(*value))
        sqlite3_bind_double(stmt, index, *value);
    else
        sqlite3_bind_null(stmt, index);
}

std::optional<double> columnReal(sqlite3_stmt* stmt, int index) {
    if (sqlite3_column_type(stmt, index) == SQLITE_NULL)
        return std::nullopt;
    return sqlite3_column_double(stmt, index);
}

std::string columnText(sqlite3_stmt* stmt, int index) {
    const auto* text = sqlite3_column_text(stmt, index);
    return text ? std::string(reinterpret_cast<const char*>(text),
                              static_cast<std::size_t>(sqlite3_column_bytes(stmt, index)))
                : std::string();
}

HistoryEntry entryOfRow(sqlite3_stmt* s) {
    HistoryEntry e;
    e.id = sqlite3_column_int64(s, 0);
    e.timeUtc = columnText(s, 1);
    e.configSha256 = columnText(s, 2);
    HistoryRecord& r = e.record;
    r.unixMs = sqlite3_column_int64(s, 3);
    r.status = columnText(s, 4);
    r.distanceCm = columnReal(s, 5);
    r.stddevCm = columnReal(s, 6);
    r.stderrCm = columnReal(s, 7);
    r.pairs = sqlite3_column_int64(s, 8);
    r.measured = sqlite3_column_int64(s, 9);
    r.left = {columnReal(s, 10), columnReal(s, 11), columnReal(s, 12), columnReal(s, 21)};
    r.right = {columnReal(s, 13), columnReal(s, 14), columnReal(s, 15), columnReal(s, 22)};
    r.model = columnText(s, 16);
    r.latencyMs = columnReal(s, 17);
    r.skewMs = columnReal(s, 18);
    r.config = columnText(s, 19);
    if (sqlite3_column_type(s, 20) != SQLITE_NULL)
        e.publishedUnixMs = sqlite3_column_int64(s, 20);
    r.dropped = columnText(s, 23);
    r.tiltDeg = columnReal(s, 24);
    return e;
}

// SQLite would open (and on close checkpoint and delete) a -wal beside a file whose header
// it cannot read; a file that does not start as a database is refused before SQLite sees it,
// so it and its WAL stay as they were for moveAside.
tl::expected<void, HistoryError> checkHeader(const std::filesystem::path& path) {
    static constexpr char kMagic[16] = {'S', 'Q', 'L', 'i', 't', 'e', ' ', 'f',
                                        'o', 'r', 'm', 'a', 't', ' ', '3', '\0'};
    if (auto why = core::notRegularFile(path)) // not Corrupt: it is not moved aside
        return tl::unexpected(makeError(HistoryError::Kind::Other, path, *why, 0));
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return {}; // missing or unreadable: SQLite's open says which
    char head[sizeof kMagic] = {};
    in.read(head, sizeof head);
    if (in.gcount() == 0)
        return {}; // an empty file is an empty database
    if (in.gcount() != sizeof head || std::memcmp(head, kMagic, sizeof head) != 0)
        return tl::unexpected(makeError(HistoryError::Kind::Corrupt, path,
                                        "not an SQLite database (its header is wrong)",
                                        SQLITE_NOTADB));
    return {};
}

tl::expected<DbHandle, HistoryError> openWith(const std::filesystem::path& path, int flags) {
    if (auto ok = checkHeader(path); !ok)
        return tl::unexpected(ok.error());
    sqlite3* raw = nullptr;
    const int rc = sqlite3_open_v2(path.c_str(), &raw, flags | SQLITE_OPEN_EXRESCODE, nullptr);
    DbHandle db(raw);
    if (rc != SQLITE_OK)
        return tl::unexpected(sqliteError(db.get(), path, rc, "cannot open"));
    return db;
}

} // namespace

std::filesystem::path defaultPath() {
    // systemd sets STATE_DIRECTORY to the StateDirectory= folders, colon-separated.
    // NOLINTNEXTLINE(concurrency-mt-unsafe): a start-up read; the one setenv (libcamera) runs once
    if (const char* dirs = std::getenv("STATE_DIRECTORY"); dirs && *dirs) {
        std::string first(dirs);
        first = first.substr(0, first.find(':'));
        return std::filesystem::path(first) / "history.db";
    }
    return kDefaultPath;
}

History::History(std::filesystem::path path, DbHandle db)
    : path_(std::move(path)), db_(std::move(db)) {}

HistoryError History::error(int code, const std::string& what) const {
    return sqliteError(db_.get(), path_, code, what);
}

tl::expected<void, HistoryError> History::exec(const char* sql, const char* what) const {
    const int rc = sqlite3_exec(db_.get(), sql, nullptr, nullptr, nullptr);
    if (rc != SQLITE_OK)
        return tl::unexpected(error(rc, what));
    return {};
}

tl::expected<StmtHandle, HistoryError> History::prepare(const char* sql) const {
    sqlite3_stmt* raw = nullptr;
    const int rc = sqlite3_prepare_v3(db_.get(), sql, -1, SQLITE_PREPARE_PERSISTENT, &raw, nullptr);
    StmtHandle stmt(raw);
    if (rc != SQLITE_OK)
        return tl::unexpected(error(rc, "cannot prepare a query"));
    return stmt;
}

tl::expected<History, HistoryError> History::open(const std::filesystem::path& path,
                                                  const HistoryOptions& options) {
    auto db = openWith(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    if (!db)
        return tl::unexpected(db.error());
    History history(path, std::move(*db));
    // SQLite silently falls back to read-only when the file is write-protected; a store
    // that cannot save must say so at once, not at the first reading.
    if (sqlite3_db_readonly(history.db_.get(), "main") == 1)
        return tl::unexpected(makeError(HistoryError::Kind::ReadOnly, path,
                                        "the file is not writable", SQLITE_READONLY));
    if (auto ok = history.configure(options, false); !ok)
        return tl::unexpected(ok.error());
    if (auto ok = history.migrate(); !ok)
        return tl::unexpected(ok.error());
    return history;
}

tl::expected<History, HistoryError> History::openReadOnly(const std::filesystem::path& path,
                                                          const HistoryOptions& options) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return tl::unexpected(makeError(HistoryError::Kind::Missing, path,
                                        "no such file (the daemon creates it when it starts)",
                                        SQLITE_CANTOPEN));
    auto db = openWith(path, SQLITE_OPEN_READONLY);
    if (!db)
        return tl::unexpected(db.error());
    History history(path, std::move(*db));
    if (auto ok = history.configure(options, true); !ok)
        return tl::unexpected(ok.error());
    return history;
}

tl::expected<void, HistoryError> History::configure(const HistoryOptions& options, bool readOnly) {
    sqlite3* db = db_.get();
    sqlite3_busy_timeout(db, options.busyTimeoutMs);
    if (!readOnly) {
        // The first statement that reads the file: a non-database fails here (NOTADB).
        auto mode = prepare("PRAGMA journal_mode=WAL");
        if (!mode)
            return tl::unexpected(mode.error());
        const int rc = sqlite3_step(mode->get());
        if (rc != SQLITE_ROW)
            return tl::unexpected(error(rc, "cannot switch to WAL"));
        if (columnText(mode->get(), 0) != "wal")
            return tl::unexpected(makeError(HistoryError::Kind::Other, path_,
                                            "cannot switch to WAL (journal mode stays " +
                                                columnText(mode->get(), 0) + ")"));
        // FULL: the WAL is fsync'd at every commit, so a reading the LCD calls saved
        // survives a power cut, not only a crash of the process.
        if (auto ok = exec("PRAGMA synchronous=FULL", "cannot set synchronous=FULL"); !ok)
            return ok;
        if (auto ok = exec("PRAGMA foreign_keys=ON", "cannot enable foreign keys"); !ok)
            return ok;
        if (options.maxBytes)
            if (auto ok = setMaxBytes(options.maxBytes); !ok)
                return ok;
        return {};
    }
    auto version = prepare("PRAGMA user_version");
    if (!version)
        return tl::unexpected(version.error());
    const int rc = sqlite3_step(version->get());
    if (rc != SQLITE_ROW)
        return tl::unexpected(error(rc, "cannot read the schema version"));
    schemaVersion_ = sqlite3_column_int(version->get(), 0);
    if (schemaVersion_ == 0)
        return tl::unexpected(makeError(HistoryError::Kind::Schema, path_,
                                        "not a rangefinder history (no schema yet)"));
    if (schemaVersion_ < kOldestReadableVersion || schemaVersion_ > kSchemaVersion)
        return tl::unexpected(makeError(
            HistoryError::Kind::Schema, path_,
            "schema version " + std::to_string(schemaVersion_) + ", this build reads " +
                std::to_string(kOldestReadableVersion) + " to " + std::to_string(kSchemaVersion)));
    return {};
}

tl::expected<void, HistoryError> History::migrate() {
    if (auto ok = exec("BEGIN IMMEDIATE", "cannot start the schema transaction"); !ok)
        return ok;
    auto step = [&]() -> tl::expected<void, HistoryError> {
        auto query = prepare("SELECT (SELECT user_version FROM pragma_user_version),"
                             " (SELECT application_id FROM pragma_application_id),"
                             " (SELECT count(*) FROM sqlite_schema)");
        if (!query)
            return tl::unexpected(query.error());
        const int rc = sqlite3_step(query->get());
        if (rc != SQLITE_ROW)
            return tl::unexpected(error(rc, "cannot read the schema version"));
        const int version = sqlite3_column_int(query->get(), 0);
        const int appId = sqlite3_column_int(query->get(), 1);
        const int objects = sqlite3_column_int(query->get(), 2);
        if (appId != kApplicationId && (appId != 0 || objects != 0))
            return tl::unexpected(makeError(HistoryError::Kind::Schema, path_,
                                            "a database of something else, not a rangefinder "
                                            "history (application_id " +
                                                std::to_string(appId) + ")"));
        if (version > kSchemaVersion)
            return tl::unexpected(makeError(HistoryError::Kind::Schema, path_,
                                            "schema version " + std::to_string(version) +
                                                " is newer than this build's " +
                                                std::to_string(kSchemaVersion)));
        for (int v = version; v < kSchemaVersion; ++v)
            if (auto ok = exec(kMigrations[static_cast<std::size_t>(v)], "cannot migrate"); !ok)
                return ok;
        if (version < kSchemaVersion) {
            const std::string bump = "PRAGMA user_version=" + std::to_string(kSchemaVersion) +
                                     "; PRAGMA application_id=" + std::to_string(kApplicationId);
            if (auto ok = exec(bump.c_str(), "cannot set the schema version"); !ok)
                return ok;
        }
        schemaVersion_ = kSchemaVersion;
        return {};
    };
    auto ok = step();
    if (ok)
        ok = exec("COMMIT", "cannot commit the schema");
    if (!ok && !sqlite3_get_autocommit(db_.get()))
        sqlite3_exec(db_.get(), "ROLLBACK", nullptr, nullptr, nullptr);
    return ok;
}

tl::expected<std::int64_t, HistoryError> History::insert(const HistoryRecord& r) {
    if (!insertReading_) {
        for (auto [stmt, sql] : {
                 std::pair{&insertConfig_, "INSERT OR IGNORE INTO configs(sha256, text)"
                                           " VALUES(?1, ?2)"},
                 std::pair{&selectConfig_, "SELECT id FROM configs WHERE sha256 = ?1"},
                 std::pair{&insertReading_,
                           "INSERT INTO readings(time_utc, unix_ms, status, distance_cm,"
                           " stddev_cm, stderr_cm, pairs, measured, left_area, left_cx,"
                           " left_cy, right_area, right_cx, right_cy, model, latency_ms,"
                           " skew_ms, config_id, left_distance_cm, right_distance_cm,"
                           " dropped, tilt_deg) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9,"
                           " ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22)"},
             }) {
            auto prepared = prepare(sql);
            if (!prepared)
                return tl::unexpected(prepared.error());
            *stmt = std::move(*prepared);
        }
    }
    const std::string sha = sha256Hex(r.config);
    {
        StmtReset reset(insertConfig_.get());
        bindText(insertConfig_.get(), 1, sha);
        bindText(insertConfig_.get(), 2, r.config);
        if (const int rc = sqlite3_step(insertConfig_.get()); rc != SQLITE_DONE)
            return tl::unexpected(error(rc, "cannot store the config"));
    }
    std::int64_t configId = 0;
    {
        StmtReset reset(selectConfig_.get());
        bindText(selectConfig_.get(), 1, sha);
        if (const int rc = sqlite3_step(selectConfig_.get()); rc != SQLITE_ROW)
            return tl::unexpected(error(rc, "cannot find the stored config"));
        configId = sqlite3_column_int64(selectConfig_.get(), 0);
    }
    sqlite3_stmt* s = insertReading_.get();
    StmtReset reset(s);
    bindText(s, 1, formatUtc(r.unixMs));
    sqlite3_bind_int64(s, 2, r.unixMs);
    bindText(s, 3, r.status);
    bindReal(s, 4, r.distanceCm);
    bindReal(s, 5, r.stddevCm);
    bindReal(s, 6, r.stderrCm);
    sqlite3_bind_int64(s, 7, r.pairs);
    sqlite3_bind_int64(s, 8, r.measured);
    bindReal(s, 9, r.left.area);
    bindReal(s, 10, r.left.cx);
    bindReal(s, 11, r.left.cy);
    bindReal(s, 12, r.right.area);
    bindReal(s, 13, r.right.cx);
    bindReal(s, 14, r.right.cy);
    bindText(s, 15, r.model);
    bindReal(s, 16, r.latencyMs);
    bindReal(s, 17, r.skewMs);
    sqlite3_bind_int64(s, 18, configId);
    bindReal(s, 19, r.left.distanceCm);
    bindReal(s, 20, r.right.distanceCm);
    bindText(s, 21, r.dropped);
    bindReal(s, 22, r.tiltDeg);
    if (const int rc = sqlite3_step(s); rc != SQLITE_DONE)
        return tl::unexpected(error(rc, "cannot store the reading"));
    return sqlite3_last_insert_rowid(db_.get());
}

tl::expected<std::int64_t, HistoryError> History::append(const HistoryRecord& record) {
    if (auto begun = exec("BEGIN IMMEDIATE", "cannot start an append"); !begun)
        return tl::unexpected(begun.error());
    auto id = insert(record);
    if (id) {
        const int rc = sqlite3_exec(db_.get(), "COMMIT", nullptr, nullptr, nullptr);
        if (rc == SQLITE_OK)
            return id;
        id = tl::unexpected(error(rc, "cannot commit the reading"));
    }
    // SQLite may already have rolled back (it does after some FULL and IOERR cases); if
    // not, undo here so the next append starts from a clean connection.
    if (!sqlite3_get_autocommit(db_.get()))
        sqlite3_exec(db_.get(), "ROLLBACK", nullptr, nullptr, nullptr);
    return id;
}

tl::expected<std::vector<HistoryEntry>, HistoryError> History::select(sqlite3_stmt* stmt) const {
    std::vector<HistoryEntry> entries;
    for (;;) {
        const int rc = sqlite3_step(stmt);
        if (rc == SQLITE_DONE)
            return entries;
        if (rc != SQLITE_ROW)
            return tl::unexpected(error(rc, "cannot read the readings"));
        entries.push_back(entryOfRow(stmt));
    }
}

std::string History::selectEntry() const {
    // A version 1 history (read-only, not migrated) has no outbox column: nothing was sent.
    // Nor the consistency columns before version 3.
    return std::string(kSelectEntry) + (schemaVersion_ >= 2 ? "r.published_unix_ms" : "NULL") +
           (schemaVersion_ >= 3 ? kSelectConsistency : kNoConsistency) +
           (schemaVersion_ >= 4 ? kSelectTilt : kNoTilt) + kSelectFrom;
}

tl::expected<std::vector<HistoryEntry>, HistoryError>
History::list(std::optional<std::int64_t> sinceUnixMs, std::size_t limit) const {
    const std::string sql =
        selectEntry() + "WHERE r.unix_ms >= ?1 ORDER BY r.unix_ms DESC, r.id DESC LIMIT ?2";
    auto stmt = prepare(sql.c_str());
    if (!stmt)
        return tl::unexpected(stmt.error());
    sqlite3_bind_int64(stmt->get(), 1,
                       sinceUnixMs.value_or(std::numeric_limits<std::int64_t>::min()));
    // A negative LIMIT is SQLite's "no limit".
    constexpr auto kMax = static_cast<std::size_t>(std::numeric_limits<std::int64_t>::max());
    sqlite3_bind_int64(stmt->get(), 2, limit > kMax ? -1 : static_cast<std::int64_t>(limit));
    return select(stmt->get());
}

tl::expected<std::optional<HistoryEntry>, HistoryError> History::find(std::int64_t id) const {
    const std::string sql = selectEntry() + "WHERE r.id = ?1";
    auto stmt = prepare(sql.c_str());
    if (!stmt)
        return tl::unexpected(stmt.error());
    sqlite3_bind_int64(stmt->get(), 1, id);
    auto rows = select(stmt->get());
    if (!rows)
        return tl::unexpected(rows.error());
    if (rows->empty())
        return std::optional<HistoryEntry>();
    return std::optional(std::move(rows->front()));
}

tl::expected<std::int64_t, HistoryError> History::count() const {
    auto stmt = prepare("SELECT count(*) FROM readings");
    if (!stmt)
        return tl::unexpected(stmt.error());
    const int rc = sqlite3_step(stmt->get());
    if (rc != SQLITE_ROW)
        return tl::unexpected(error(rc, "cannot count the readings"));
    return sqlite3_column_int64(stmt->get(), 0);
}

tl::expected<std::vector<HistoryEntry>, HistoryError>
History::unpublished(std::int64_t afterId, std::size_t limit) const {
    const std::string sql =
        selectEntry() + "WHERE r.published_unix_ms IS NULL AND r.id > ?1 ORDER BY r.id LIMIT ?2";
    auto stmt = prepare(sql.c_str());
    if (!stmt)
        return tl::unexpected(stmt.error());
    sqlite3_bind_int64(stmt->get(), 1, afterId);
    sqlite3_bind_int64(stmt->get(), 2,
                       static_cast<std::int64_t>(
                           std::min<std::size_t>(limit, std::numeric_limits<std::int32_t>::max())));
    return select(stmt->get());
}

tl::expected<std::int64_t, HistoryError> History::unpublishedCount() const {
    auto stmt = prepare("SELECT count(*) FROM readings WHERE published_unix_ms IS NULL");
    if (!stmt)
        return tl::unexpected(stmt.error());
    const int rc = sqlite3_step(stmt->get());
    if (rc != SQLITE_ROW)
        return tl::unexpected(error(rc, "cannot count the unsent readings"));
    return sqlite3_column_int64(stmt->get(), 0);
}

tl::expected<std::int64_t, HistoryError>
History::markPublished(const std::vector<std::int64_t>& ids, std::int64_t unixMs) {
    if (ids.empty())
        return 0;
    auto stmt = prepare("UPDATE readings SET published_unix_ms = ?2"
                        " WHERE id = ?1 AND published_unix_ms IS NULL");
    if (!stmt)
        return tl::unexpected(stmt.error());
    if (auto begun = exec("BEGIN IMMEDIATE", "cannot start marking readings sent"); !begun)
        return tl::unexpected(begun.error());
    std::int64_t marked = 0;
    tl::expected<std::int64_t, HistoryError> result = 0;
    for (const std::int64_t id : ids) {
        StmtReset reset(stmt->get());
        sqlite3_bind_int64(stmt->get(), 1, id);
        sqlite3_bind_int64(stmt->get(), 2, unixMs);
        if (const int rc = sqlite3_step(stmt->get()); rc != SQLITE_DONE) {
            result = tl::unexpected(error(rc, "cannot mark a reading sent"));
            break;
        }
        marked += sqlite3_changes(db_.get());
    }
    if (result) {
        const int rc = sqlite3_exec(db_.get(), "COMMIT", nullptr, nullptr, nullptr);
        if (rc == SQLITE_OK)
            return marked;
        result = tl::unexpected(error(rc, "cannot commit the sent marks"));
    }
    if (!sqlite3_get_autocommit(db_.get()))
        sqlite3_exec(db_.get(), "ROLLBACK", nullptr, nullptr, nullptr);
    return result;
}

tl::expected<void, HistoryError> History::integrityCheck() const {
    auto stmt = prepare("PRAGMA integrity_check(5)");
    if (!stmt)
        return tl::unexpected(stmt.error());
    std::vector<std::string> findings;
    for (;;) {
        const int rc = sqlite3_step(stmt->get());
        if (rc == SQLITE_DONE)
            break;
        if (rc != SQLITE_ROW)
            return tl::unexpected(error(rc, "integrity check failed to run"));
        findings.push_back(columnText(stmt->get(), 0));
    }
    if (findings.size() == 1 && findings.front() == "ok")
        return {};
    std::string text = "integrity check failed:";
    for (const std::string& f : findings)
        text += " " + f + ";";
    return tl::unexpected(makeError(HistoryError::Kind::Corrupt, path_, text, SQLITE_CORRUPT));
}

tl::expected<void, HistoryError> History::setMaxBytes(std::optional<std::int64_t> maxBytes) {
    auto pageSize = prepare("PRAGMA page_size");
    if (!pageSize)
        return tl::unexpected(pageSize.error());
    if (const int rc = sqlite3_step(pageSize->get()); rc != SQLITE_ROW)
        return tl::unexpected(error(rc, "cannot read the page size"));
    const std::int64_t page = sqlite3_column_int64(pageSize->get(), 0);
    // SQLite's own ceiling when there is no cap (SQLITE_MAX_PAGE_COUNT of Debian's build).
    const std::int64_t pages =
        maxBytes ? std::max<std::int64_t>(1, *maxBytes / page) : std::int64_t{1073741823};
    const std::string sql = "PRAGMA max_page_count=" + std::to_string(pages);
    return exec(sql.c_str(), "cannot set the size limit");
}

tl::expected<std::filesystem::path, HistoryError> moveAside(const std::filesystem::path& path,
                                                            std::int64_t nowUnixMs) {
    const std::string base = path.string() + ".corrupt-" + compactUtc(nowUnixMs);
    std::filesystem::path target = base;
    std::error_code ec;
    for (int n = 1; std::filesystem::exists(target, ec); ++n)
        target = base + "-" + std::to_string(n);
    // The -wal and -shm files go first: a stale WAL left beside a fresh database would be
    // replayed into it.
    for (const char* suffix : {"-wal", "-shm", "-journal"}) {
        const std::filesystem::path side = path.string() + suffix;
        if (!std::filesystem::exists(side, ec))
            continue;
        std::filesystem::rename(side, target.string() + suffix, ec);
        if (ec)
            return tl::unexpected(
                makeError(HistoryError::Kind::Io, side, "cannot move aside: " + ec.message()));
    }
    std::filesystem::rename(path, target, ec);
    if (ec)
        return tl::unexpected(
            makeError(HistoryError::Kind::Io, path,
                      "cannot move aside to " + target.string() + ": " + ec.message()));
    return target;
}

tl::expected<Recovered, HistoryError> openRecovering(const std::filesystem::path& path,
                                                     std::int64_t nowUnixMs, bool check,
                                                     const HistoryOptions& options) {
    std::optional<HistoryError> reason;
    {
        auto history = History::open(path, options);
        if (history && check)
            if (auto ok = history->integrityCheck(); !ok)
                reason = ok.error();
        if (history && !reason)
            return Recovered{std::move(*history), std::nullopt, std::nullopt};
        if (!history && history.error().kind != HistoryError::Kind::Corrupt)
            return tl::unexpected(history.error());
        if (!history)
            reason = history.error();
    } // the damaged file is closed before it is renamed
    auto moved = moveAside(path, nowUnixMs);
    if (!moved)
        return tl::unexpected(moved.error());
    auto fresh = History::open(path, options);
    if (!fresh)
        return tl::unexpected(fresh.error());
    return Recovered{std::move(*fresh), std::move(*moved), std::move(reason)};
}

} // namespace rangefinder::history
