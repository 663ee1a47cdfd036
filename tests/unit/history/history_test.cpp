// SPDX-License-Identifier: Apache-2.0
// Tests of the history store: schema, append and queries, config dedup, concurrent readers,
// a full disk, damaged and foreign files, and moving a corrupt file aside.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "app/history/history.h"
#include "app/history/sha256.h"
#include "tests/unit/history/sample_record.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::history {
namespace {

using ::testing::HasSubstr;
using Kind = HistoryError::Kind;

constexpr std::int64_t k10am = 1797242400000; // 2026-12-14T10:00:00Z
constexpr const char* kConfig = test::kSampleConfig;

HistoryRecord reading(std::int64_t unixMs, std::string config = kConfig) {
    return test::sampleRecord(unixMs, 32.58, std::move(config));
}

// A raw SQLite connection of the test's own, beside the store's.
struct RawDb {
    explicit RawDb(const std::filesystem::path& path, int flags = SQLITE_OPEN_READWRITE) {
        sqlite3* raw = nullptr;
        sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
        db.reset(raw);
        sqlite3_busy_timeout(raw, 2000);
    }
    std::int64_t integer(const char* sql) const {
        sqlite3_stmt* raw = nullptr;
        EXPECT_EQ(sqlite3_prepare_v2(db.get(), sql, -1, &raw, nullptr), SQLITE_OK) << sql;
        StmtHandle stmt(raw);
        EXPECT_EQ(sqlite3_step(raw), SQLITE_ROW) << sqlite3_errmsg(db.get());
        return sqlite3_column_int64(raw, 0);
    }
    std::string text(const char* sql) const {
        sqlite3_stmt* raw = nullptr;
        EXPECT_EQ(sqlite3_prepare_v2(db.get(), sql, -1, &raw, nullptr), SQLITE_OK) << sql;
        StmtHandle stmt(raw);
        EXPECT_EQ(sqlite3_step(raw), SQLITE_ROW) << sqlite3_errmsg(db.get());
        return reinterpret_cast<const char*>(sqlite3_column_text(raw, 0));
    }
    int exec(const char* sql) const {
        return sqlite3_exec(db.get(), sql, nullptr, nullptr, nullptr);
    }
    DbHandle db;
};

std::string readBytes(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Appends under a file size limit until the kernel refuses; exits 0 when the store said so
// with Kind::Full or Kind::Io, named the file and kept every row it had confirmed.
[[noreturn]] void appendUnderAFileSizeLimit(const std::filesystem::path& path) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{256 * 1024, 256 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    auto h = History::open(path);
    if (!h)
        _exit(10);
    tl::expected<std::int64_t, HistoryError> id;
    int saved = 0;
    for (int i = 0; i < 100000 && (id = h->append(reading(k10am + i))); ++i)
        ++saved;
    const Kind kind = id ? Kind::Other : id.error().kind;
    if (id || (kind != Kind::Full && kind != Kind::Io))
        _exit(11);
    if (id.error().message.find(path.string()) == std::string::npos)
        _exit(12);
    if (h->count().value_or(-1) != saved)
        _exit(13);
    std::fprintf(stderr, "%d saved, then %s: %s\n", saved, std::string(toString(kind)).c_str(),
                 id.error().message.c_str());
    _exit(0);
}

class AHistory : public ::testing::Test {
protected:
    History openStore(const HistoryOptions& options = {}) {
        auto h = History::open(path_, options);
        EXPECT_TRUE(h) << h.error().message;
        return std::move(*h);
    }
    std::int64_t append(History& h, const HistoryRecord& r) {
        auto id = h.append(r);
        EXPECT_TRUE(id) << id.error().message;
        return id.value_or(-1);
    }

    // A history with rows whose pages after the first (the header and schema) are junk.
    void writeDamagedDatabase() {
        {
            History h = openStore();
            for (int i = 0; i < 100; ++i)
                append(h, reading(k10am + i));
        } // closed: checkpointed into the main file, the WAL removed
        const auto size = std::filesystem::file_size(path_);
        ASSERT_GT(size, 2 * 4096u);
        std::fstream f(path_, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(4096);
        const std::string junk(size - 4096, '\x5a');
        f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
    }

    rangefinder::test::TempDir dir_;
    std::filesystem::path path_ = dir_ / "history.db";
};

// ---- schema ----------------------------------------------------------------------------

TEST_F(AHistory, CreatesItsSchemaInWalModeOnFirstOpen) {
    History h = openStore();
    EXPECT_EQ(h.schemaVersion(), kSchemaVersion);
    EXPECT_EQ(h.count().value(), 0);
    RawDb raw(path_);
    EXPECT_EQ(raw.integer("PRAGMA user_version"), kSchemaVersion);
    EXPECT_EQ(raw.text("PRAGMA journal_mode"), "wal");
    EXPECT_EQ(raw.integer("SELECT count(*) FROM sqlite_schema WHERE name IN "
                          "('readings', 'configs', 'readings_by_time')"),
              3);
}

TEST_F(AHistory, KeepsItsRowsAndSchemaWhenOpenedAgain) {
    {
        History h = openStore();
        append(h, reading(k10am));
    }
    History again = openStore();
    EXPECT_EQ(again.schemaVersion(), kSchemaVersion);
    EXPECT_EQ(again.count().value(), 1);
}

// ---- append and queries ----------------------------------------------------------------

TEST_F(AHistory, GivesBackEveryFieldOfAnAppendedReading) {
    History h = openStore();
    const HistoryRecord r = reading(k10am + 123);
    const std::int64_t id = append(h, r);
    const auto found = h.find(id);
    ASSERT_TRUE(found && *found);
    const HistoryEntry& e = **found;
    EXPECT_EQ(e.id, id);
    EXPECT_EQ(e.timeUtc, "2026-12-14T10:00:00.123Z");
    EXPECT_EQ(e.configSha256, sha256Hex(kConfig));
    EXPECT_EQ(e.record.unixMs, r.unixMs);
    EXPECT_EQ(e.record.status, "ok");
    EXPECT_EQ(e.record.distanceCm, 32.58);
    EXPECT_EQ(e.record.stddevCm, 0.4);
    EXPECT_EQ(e.record.stderrCm, 0.125);
    EXPECT_EQ(e.record.pairs, 10);
    EXPECT_EQ(e.record.measured, 9);
    EXPECT_EQ(e.record.left.area, 13466.0);
    EXPECT_EQ(e.record.left.cx, 320.5);
    EXPECT_EQ(e.record.left.cy, 240.25);
    EXPECT_EQ(e.record.right.area, 13380.5);
    EXPECT_EQ(e.record.right.cx, 301.0);
    EXPECT_EQ(e.record.right.cy, 241.0);
    EXPECT_EQ(e.record.model, "area_cubic");
    EXPECT_EQ(e.record.latencyMs, 42.5);
    EXPECT_EQ(e.record.skewMs, 3.25);
    EXPECT_EQ(e.record.config, kConfig);
}

TEST_F(AHistory, StoresMissingAndNonFiniteNumbersAsNull) {
    History h = openStore();
    HistoryRecord r = reading(k10am);
    r.status = "no_target";
    r.distanceCm.reset();
    r.stddevCm = std::nan("");
    r.measured = 0;
    r.left = {};
    r.skewMs.reset();
    const auto e = h.find(append(h, r)).value().value();
    EXPECT_EQ(e.record.status, "no_target");
    EXPECT_FALSE(e.record.distanceCm);
    EXPECT_FALSE(e.record.stddevCm);
    EXPECT_FALSE(e.record.left.area);
    EXPECT_FALSE(e.record.left.cx);
    EXPECT_FALSE(e.record.skewMs);
    EXPECT_TRUE(e.record.right.area);
}

TEST_F(AHistory, ListsNewestFirstByTimeNotByInsertion) {
    History h = openStore();
    const auto middle = append(h, reading(k10am));
    const auto newest = append(h, reading(k10am + 5000));
    const auto oldest = append(h, reading(k10am - 5000));
    const auto all = h.list(std::nullopt, 100).value();
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all[0].id, newest);
    EXPECT_EQ(all[1].id, middle);
    EXPECT_EQ(all[2].id, oldest);
}

TEST_F(AHistory, ListsOnlyReadingsAtOrAfterTheSinceTime) {
    History h = openStore();
    append(h, reading(k10am - 1));
    const auto atSince = append(h, reading(k10am));
    const auto after = append(h, reading(k10am + 1));
    const auto since = h.list(k10am, 100).value();
    ASSERT_EQ(since.size(), 2u);
    EXPECT_EQ(since[0].id, after);
    EXPECT_EQ(since[1].id, atSince);
}

TEST_F(AHistory, ListsAtMostTheLimitNewestFirst) {
    History h = openStore();
    for (int i = 0; i < 5; ++i)
        append(h, reading(k10am + i));
    const auto two = h.list(std::nullopt, 2).value();
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[0].record.unixMs, k10am + 4);
    EXPECT_EQ(two[1].record.unixMs, k10am + 3);
    EXPECT_EQ(h.list(std::nullopt, 0).value().size(), 0u);
    EXPECT_EQ(h.list(std::nullopt, SIZE_MAX).value().size(), 5u);
    EXPECT_EQ(h.count().value(), 5);
}

TEST_F(AHistory, FindsNothingForAnUnknownId) {
    History h = openStore();
    EXPECT_FALSE(h.find(42).value());
}

TEST_F(AHistory, StoresEachDistinctConfigTextOnce) {
    History h = openStore();
    const std::string other = "[ranging]\nbaseline_mm = 81\n";
    append(h, reading(k10am, kConfig));
    append(h, reading(k10am + 1, other));
    append(h, reading(k10am + 2, kConfig));
    append(h, reading(k10am + 3, kConfig));
    RawDb raw(path_);
    EXPECT_EQ(raw.integer("SELECT count(*) FROM configs"), 2);
    EXPECT_EQ(raw.integer("SELECT count(DISTINCT config_id) FROM readings"), 2);
    const auto all = h.list(std::nullopt, 10).value();
    EXPECT_EQ(all[0].configSha256, sha256Hex(kConfig));
    EXPECT_EQ(all[2].record.config, other);
    EXPECT_EQ(all[2].configSha256, sha256Hex(other));
}

TEST_F(AHistory, RefusesAReadingThatMeasuredMorePairsThanItLookedAtAndGoesOn) {
    History h = openStore();
    HistoryRecord bad = reading(k10am);
    bad.measured = bad.pairs + 1;
    const auto id = h.append(bad);
    ASSERT_FALSE(id);
    EXPECT_EQ(id.error().kind, Kind::Invalid);
    EXPECT_THAT(id.error().message, HasSubstr(path_.string()));
    EXPECT_EQ(h.count().value(), 0);
    append(h, reading(k10am));
    EXPECT_EQ(h.count().value(), 1);
}

// ---- readers beside the writer ---------------------------------------------------------

TEST_F(AHistory, LetsAReadOnlyConnectionSeeCommittedRowsWhileAWriterHoldsIt) {
    History writer = openStore();
    append(writer, reading(k10am));
    append(writer, reading(k10am + 1));
    auto reader = History::openReadOnly(path_);
    ASSERT_TRUE(reader) << reader.error().message;
    EXPECT_EQ(reader->count().value(), 2);

    // A third connection holds the write lock with an uncommitted row: the reader is not
    // blocked and does not see it.
    RawDb other(path_);
    ASSERT_EQ(other.exec("BEGIN IMMEDIATE; INSERT INTO readings(time_utc, unix_ms, status, "
                         "pairs, measured, model, config_id) SELECT time_utc, unix_ms + 9, "
                         "status, pairs, measured, model, config_id FROM readings LIMIT 1"),
              SQLITE_OK);
    EXPECT_EQ(reader->count().value(), 2);
    EXPECT_EQ(reader->list(std::nullopt, 10).value().size(), 2u);
    ASSERT_EQ(other.exec("COMMIT"), SQLITE_OK);
    EXPECT_EQ(reader->count().value(), 3);

    append(writer, reading(k10am + 2));
    EXPECT_EQ(reader->count().value(), 4);
}

TEST_F(AHistory, RefusesToAppendThroughAReadOnlyConnection) {
    { openStore(); }
    auto reader = History::openReadOnly(path_);
    ASSERT_TRUE(reader);
    const auto id = reader->append(reading(k10am));
    ASSERT_FALSE(id);
    EXPECT_EQ(id.error().kind, Kind::ReadOnly);
}

// ---- a full disk -----------------------------------------------------------------------

TEST_F(AHistory, ReportsFullKeepsCommittedRowsAndAppendsAgainOnceThereIsSpace) {
    History h = openStore({.busyTimeoutMs = 1000, .maxBytes = 64 * 1024});
    std::vector<std::int64_t> saved;
    tl::expected<std::int64_t, HistoryError> id;
    for (int i = 0; i < 100000 && (id = h.append(reading(k10am + i))); ++i)
        saved.push_back(*id);
    ASSERT_FALSE(id) << "never filled up";
    ASSERT_GT(saved.size(), 10u);
    EXPECT_EQ(id.error().kind, Kind::Full);
    EXPECT_THAT(id.error().message, HasSubstr(path_.string()));
    EXPECT_THAT(id.error().message, HasSubstr("SQLITE_FULL"));

    // A new config text needs a row in configs too; that fails as a whole, not half-stored.
    const auto withNewConfig = h.append(reading(k10am, std::string(20000, 'x')));
    ASSERT_FALSE(withNewConfig);
    EXPECT_EQ(withNewConfig.error().kind, Kind::Full);

    EXPECT_EQ(h.count().value(), static_cast<std::int64_t>(saved.size()));
    for (std::int64_t s : {saved.front(), saved[saved.size() / 2], saved.back()})
        EXPECT_TRUE(h.find(s).value()) << s;
    EXPECT_TRUE(h.integrityCheck()) << h.integrityCheck().error().message;
    EXPECT_EQ(RawDb(path_).integer("SELECT count(*) FROM configs"), 1);

    ASSERT_TRUE(h.setMaxBytes(std::nullopt));
    const auto retried = h.append(reading(k10am, std::string(20000, 'x')));
    ASSERT_TRUE(retried) << retried.error().message;
    EXPECT_GT(*retried, saved.back());
    EXPECT_EQ(h.count().value(), static_cast<std::int64_t>(saved.size()) + 1);
    EXPECT_TRUE(h.integrityCheck());
}

TEST_F(AHistory, ReportsAWriteTheKernelRefusesAsFullOrIoAndKeepsWhatWasCommitted) {
    { openStore(); }
    // In a child, a file size limit makes the kernel cut the WAL's writes short (SQLite:
    // FULL) or refuse them with EFBIG (SQLite: IOERR_WRITE), like a failing SD card.
    EXPECT_EXIT(appendUnderAFileSizeLimit(path_), ::testing::ExitedWithCode(0),
                "saved, then (full|io): history ");
    History h = openStore();
    EXPECT_GT(h.count().value(), 10);
    EXPECT_TRUE(h.integrityCheck());
    append(h, reading(k10am));
}

TEST(AnSqliteCode, MapsToTheKindTheDaemonActsOn) {
    EXPECT_EQ(kindOfSqliteCode(SQLITE_FULL), Kind::Full);
    EXPECT_EQ(kindOfSqliteCode(SQLITE_IOERR_WRITE), Kind::Io);
    EXPECT_EQ(kindOfSqliteCode(SQLITE_IOERR_FSYNC), Kind::Io);
    EXPECT_EQ(kindOfSqliteCode(SQLITE_READONLY_DBMOVED), Kind::ReadOnly);
    EXPECT_EQ(kindOfSqliteCode(SQLITE_CORRUPT), Kind::Corrupt);
    EXPECT_EQ(kindOfSqliteCode(SQLITE_NOTADB), Kind::Corrupt);
    EXPECT_EQ(kindOfSqliteCode(SQLITE_CANTOPEN), Kind::Missing);
    EXPECT_EQ(kindOfSqliteCode(SQLITE_BUSY_SNAPSHOT), Kind::Busy);
    EXPECT_EQ(kindOfSqliteCode(SQLITE_CONSTRAINT_CHECK), Kind::Invalid);
    EXPECT_EQ(kindOfSqliteCode(SQLITE_NOMEM), Kind::Other);
    EXPECT_EQ(toString(Kind::Full), "full");
}

// ---- damaged, foreign and missing files ------------------------------------------------

TEST_F(AHistory, SaysAFileThatIsNotADatabaseIsCorruptAndNamesIt) {
    std::string garbage;
    for (int i = 0; i < 200; ++i)
        garbage += "this is not a database ";
    dir_.write("history.db", garbage);
    for (const auto& opened : {History::open(path_), History::openReadOnly(path_)}) {
        ASSERT_FALSE(opened);
        EXPECT_EQ(opened.error().kind, Kind::Corrupt);
        EXPECT_THAT(opened.error().message, HasSubstr(path_.string()));
    }
    EXPECT_EQ(readBytes(path_), garbage) << "a failed open must not touch the file";
}

TEST_F(AHistory, FindsDamagedPagesWithTheIntegrityCheck) {
    writeDamagedDatabase();
    auto h = History::open(path_);
    ASSERT_TRUE(h) << h.error().message;
    const auto check = h->integrityCheck();
    ASSERT_FALSE(check);
    EXPECT_EQ(check.error().kind, Kind::Corrupt);
    EXPECT_THAT(check.error().message, HasSubstr("integrity check failed"));
}

TEST_F(AHistory, MovesACorruptFileAsideWithItsWalAndStartsAFreshOne) {
    const std::string garbage(8192, '\x17');
    dir_.write("history.db", garbage);
    dir_.write("history.db-wal", "stale wal");
    const auto recovered = openRecovering(path_, k10am);
    ASSERT_TRUE(recovered) << recovered.error().message;
    const std::filesystem::path aside = dir_ / "history.db.corrupt-20261214T100000Z";
    EXPECT_EQ(recovered->movedAside, aside);
    ASSERT_TRUE(recovered->reason);
    EXPECT_EQ(recovered->reason->kind, Kind::Corrupt);
    EXPECT_EQ(readBytes(aside), garbage);
    EXPECT_EQ(readBytes(aside.string() + "-wal"), "stale wal");
    EXPECT_EQ(recovered->history.count().value(), 0);
    EXPECT_TRUE(recovered->history.integrityCheck());
}

TEST_F(AHistory, MovesADamagedDatabaseAsideWhenAskedToCheckIt) {
    writeDamagedDatabase();
    auto recovered = openRecovering(path_, k10am, true);
    ASSERT_TRUE(recovered) << recovered.error().message;
    EXPECT_TRUE(recovered->movedAside);
    EXPECT_EQ(recovered->history.count().value(), 0);
    append(recovered->history, reading(k10am));
}

TEST_F(AHistory, OpensAHealthyFileWithoutMovingIt) {
    {
        History h = openStore();
        append(h, reading(k10am));
    }
    auto recovered = openRecovering(path_, k10am, true);
    ASSERT_TRUE(recovered);
    EXPECT_FALSE(recovered->movedAside);
    EXPECT_EQ(recovered->history.count().value(), 1);
}

TEST_F(AHistory, NumbersASecondMoveInTheSameSecond) {
    dir_.write("history.db", std::string(4096, '\x01'));
    const auto first = moveAside(path_, k10am);
    dir_.write("history.db", std::string(4096, '\x02'));
    const auto second = moveAside(path_, k10am);
    ASSERT_TRUE(first && second);
    EXPECT_NE(*first, *second);
    EXPECT_EQ(second->filename(), "history.db.corrupt-20261214T100000Z-1");
}

TEST_F(AHistory, LeavesADatabaseOfSomethingElseAlone) {
    {
        RawDb other(path_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
        ASSERT_EQ(other.exec("CREATE TABLE photos(id INTEGER PRIMARY KEY)"), SQLITE_OK);
    }
    const auto opened = History::open(path_);
    ASSERT_FALSE(opened);
    EXPECT_EQ(opened.error().kind, Kind::Schema);
    EXPECT_EQ(RawDb(path_).integer("PRAGMA user_version"), 0);
}

TEST_F(AHistory, RefusesASchemaNewerThanItKnows) {
    { openStore(); }
    ASSERT_EQ(RawDb(path_).exec("PRAGMA user_version = 99"), SQLITE_OK);
    for (const auto& opened : {History::open(path_), History::openReadOnly(path_)}) {
        ASSERT_FALSE(opened);
        EXPECT_EQ(opened.error().kind, Kind::Schema);
        EXPECT_THAT(opened.error().message, HasSubstr("99"));
    }
}

TEST_F(AHistory, SaysAMissingFileOrFolderIsMissing) {
    const auto reader = History::openReadOnly(path_);
    ASSERT_FALSE(reader);
    EXPECT_EQ(reader.error().kind, Kind::Missing);
    EXPECT_THAT(reader.error().message, HasSubstr(path_.string()));
    EXPECT_FALSE(std::filesystem::exists(path_)) << "a reader must not create the file";

    const auto writer = History::open(dir_ / "no" / "such" / "history.db");
    ASSERT_FALSE(writer);
    EXPECT_EQ(writer.error().kind, Kind::Missing);
}

// ---- the outbox (schema version 2) ----------------------------------------------------

// A history as the build before the outbox wrote it: schema version 1, two readings.
void writeVersion1History(const std::filesystem::path& path) {
    RawDb db(path, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    ASSERT_EQ(db.exec(R"sql(
PRAGMA journal_mode=WAL;
CREATE TABLE configs (id INTEGER PRIMARY KEY, sha256 TEXT NOT NULL UNIQUE
    CHECK (length(sha256) = 64), text TEXT NOT NULL);
CREATE TABLE readings (id INTEGER PRIMARY KEY AUTOINCREMENT, time_utc TEXT NOT NULL,
    unix_ms INTEGER NOT NULL, status TEXT NOT NULL CHECK (status <> ''), distance_cm REAL,
    stddev_cm REAL, stderr_cm REAL, pairs INTEGER NOT NULL CHECK (pairs >= 0),
    measured INTEGER NOT NULL CHECK (measured >= 0 AND measured <= pairs), left_area REAL,
    left_cx REAL, left_cy REAL, right_area REAL, right_cx REAL, right_cy REAL,
    model TEXT NOT NULL, latency_ms REAL, skew_ms REAL,
    config_id INTEGER NOT NULL REFERENCES configs(id));
CREATE INDEX readings_by_time ON readings(unix_ms);
INSERT INTO configs VALUES (1, printf('%064d', 0), 'old');
INSERT INTO readings(time_utc, unix_ms, status, distance_cm, pairs, measured, model, config_id)
    VALUES ('2026-12-14T10:00:00.000Z', 1797242400000, 'ok', 30.5, 10, 10, 'area_cubic', 1),
           ('2026-12-14T10:00:01.000Z', 1797242401000, 'no_target', NULL, 10, 0, 'area_cubic', 1);
PRAGMA user_version=1;
PRAGMA application_id=1380337713;
)sql"),
              SQLITE_OK);
}

TEST_F(AHistory, ReadsAVersion1HistoryReadOnlyWithEveryReadingNotSent) {
    writeVersion1History(path_);
    auto h = History::openReadOnly(path_);
    ASSERT_TRUE(h) << h.error().message;
    EXPECT_EQ(h->schemaVersion(), 1);
    const auto rows = h->list(std::nullopt, 10).value();
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].record.distanceCm, 30.5);
    EXPECT_FALSE(rows[0].publishedUnixMs);
    EXPECT_FALSE(rows[1].publishedUnixMs);
    EXPECT_EQ(RawDb(path_).integer("PRAGMA user_version"), 1) << "a reader must not migrate";
}

TEST_F(AHistory, MigratesAVersion1HistoryKeepingItsReadingsAsTheOutbox) {
    writeVersion1History(path_);
    History h = openStore();
    EXPECT_EQ(h.schemaVersion(), kSchemaVersion);
    EXPECT_EQ(RawDb(path_).integer("PRAGMA user_version"), kSchemaVersion);
    EXPECT_EQ(h.count().value(), 2);
    EXPECT_EQ(h.unpublishedCount().value(), 2);
    const auto waiting = h.unpublished(0, 10).value();
    ASSERT_EQ(waiting.size(), 2u);
    EXPECT_EQ(waiting[0].id, 1);
    EXPECT_EQ(waiting[0].record.distanceCm, 30.5);
    EXPECT_EQ(append(h, reading(k10am + 5000)), 3);
    EXPECT_TRUE(h.integrityCheck());
}

TEST_F(AHistory, MigratesAVersion1HistoryToTheConsistencyColumnsEmpty) {
    writeVersion1History(path_);
    History h = openStore();
    const auto rows = h.list(std::nullopt, 10).value();
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_FALSE(rows[0].record.left.distanceCm);
    EXPECT_FALSE(rows[0].record.right.distanceCm);
    EXPECT_EQ(rows[0].record.dropped, "");
    auto old = History::openReadOnly(path_); // migrated now; the reader sees the same
    ASSERT_TRUE(old) << old.error().message;
    EXPECT_EQ(old->schemaVersion(), kSchemaVersion);
}

TEST_F(AHistory, KeepsAnInconsistentReadingWithEachCamerasDistanceAndTheDroppedMethods) {
    History h = openStore();
    HistoryRecord r = reading(k10am);
    r.status = "inconsistent";
    r.distanceCm.reset();
    r.left.distanceCm = 35.01;
    r.right.distanceCm = 31.87;
    HistoryRecord d = reading(k10am + 1000);
    d.dropped = "pinhole_left";
    append(h, r);
    append(h, d);
    const auto rows = h.list(std::nullopt, 10).value();
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].record.status, "inconsistent");
    EXPECT_FALSE(rows[1].record.distanceCm);
    EXPECT_EQ(rows[1].record.left.distanceCm, 35.01);
    EXPECT_EQ(rows[1].record.right.distanceCm, 31.87);
    EXPECT_EQ(rows[0].record.dropped, "pinhole_left");
}

TEST_F(AHistory, KeepsTheDiscsTiltAndNullWithoutOne) {
    History h = openStore();
    HistoryRecord r = reading(k10am);
    r.status = "too_tilted";
    r.tiltDeg = 63.25;
    append(h, r);
    append(h, reading(k10am + 1000));
    const auto rows = h.list(std::nullopt, 10).value();
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].record.status, "too_tilted");
    EXPECT_EQ(rows[1].record.tiltDeg, 63.25);
    EXPECT_FALSE(rows[0].record.tiltDeg);
}

TEST_F(AHistory, MigratesAVersion1HistoryToNoTilt) {
    writeVersion1History(path_);
    History h = openStore();
    EXPECT_EQ(RawDb(path_).integer("PRAGMA user_version"), 4);
    const auto rows = h.list(std::nullopt, 10).value();
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_FALSE(rows[0].record.tiltDeg);
    EXPECT_FALSE(rows[1].record.tiltDeg);
}

TEST_F(AHistory, GivesTheUnsentReadingsOldestFirstAfterAnId) {
    History h = openStore();
    for (int i = 0; i < 5; ++i)
        append(h, reading(k10am + (5 - i) * 1000)); // ids 1..5, times going backwards
    const auto waiting = h.unpublished(2, 2).value();
    std::vector<std::int64_t> ids;
    for (const HistoryEntry& e : waiting)
        ids.push_back(e.id);
    EXPECT_EQ(ids, (std::vector<std::int64_t>{3, 4}));
    EXPECT_EQ(h.unpublished(5, 10).value().size(), 0u);
}

TEST_F(AHistory, MarksReadingsSentDurablyAndLeavesThemOutOfTheOutbox) {
    {
        History h = openStore();
        for (int i = 0; i < 4; ++i)
            append(h, reading(k10am + i));
        EXPECT_EQ(h.markPublished({1, 3, 99}, k10am + 777).value(), 2);
        EXPECT_EQ(h.markPublished({3}, k10am + 888).value(), 0) << "marked once, kept";
    }
    auto reader = History::openReadOnly(path_);
    ASSERT_TRUE(reader) << reader.error().message;
    EXPECT_EQ(reader->unpublishedCount().value(), 2);
    const auto waiting = reader->unpublished(0, 10).value();
    std::vector<std::int64_t> ids;
    for (const HistoryEntry& e : waiting)
        ids.push_back(e.id);
    EXPECT_EQ(ids, (std::vector<std::int64_t>{2, 4}));
    EXPECT_EQ(reader->find(3).value()->publishedUnixMs, k10am + 777);
    EXPECT_FALSE(reader->find(2).value()->publishedUnixMs);
}

TEST_F(AHistory, MarksThroughASecondConnectionWhileTheFirstAppends) {
    History writer = openStore();
    History marker = openStore();
    for (int i = 0; i < 20; ++i) {
        const std::int64_t id = append(writer, reading(k10am + i));
        ASSERT_EQ(marker.markPublished({id}, k10am + i).value(), 1);
    }
    EXPECT_EQ(writer.unpublishedCount().value(), 0);
}

// ---- where it lives --------------------------------------------------------------------

// Issue 14, defect 5: a FIFO as the database blocked the open; /dev/zero read as "damaged"
// would have been moved aside. Neither is opened nor moved.
TEST(AHistoryPath, ThatIsAFifoOrADeviceIsRefusedAndLeftWhereItIs) {
    const rangefinder::test::TempDir dir;
    const auto fifo = dir / "history.db";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto recovered = openRecovering(fifo, k10am, true);
    ASSERT_FALSE(recovered);
    EXPECT_EQ(recovered.error().kind, HistoryError::Kind::Other);
    EXPECT_THAT(recovered.error().message, HasSubstr("is a FIFO, not a regular file"));
    EXPECT_TRUE(std::filesystem::is_fifo(fifo));
    const auto zero = History::open("/dev/zero");
    ASSERT_FALSE(zero);
    EXPECT_THAT(zero.error().message, HasSubstr("is a device, not a regular file"));
}

TEST(TheDefaultHistoryPath, FollowsSystemdsStateDirectory) {
    ::setenv("STATE_DIRECTORY", "/var/lib/rangefinder:/var/lib/other", 1);
    EXPECT_EQ(defaultPath(), "/var/lib/rangefinder/history.db");
    ::setenv("STATE_DIRECTORY", "/srv/state", 1);
    EXPECT_EQ(defaultPath(), "/srv/state/history.db");
    ::unsetenv("STATE_DIRECTORY");
    EXPECT_EQ(defaultPath(), kDefaultPath);
}

} // namespace
} // namespace rangefinder::history
