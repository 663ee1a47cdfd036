// SPDX-License-Identifier: Apache-2.0
// Owning handles for SQLite's C objects: a connection and a prepared statement.
#pragma once

#include <memory>

// SQLite's types stay opaque outside app/history's sources: no header includes <sqlite3.h>.
struct sqlite3;
struct sqlite3_stmt;

namespace rangefinder::history {

struct CloseDb {
    // sqlite3_close_v2 defers the close until the last statement is finalized, so an
    // order mistake cannot leak the connection.
    void operator()(sqlite3* db) const noexcept;
};
struct FinalizeStmt {
    void operator()(sqlite3_stmt* stmt) const noexcept;
};

using DbHandle = std::unique_ptr<sqlite3, CloseDb>;
using StmtHandle = std::unique_ptr<sqlite3_stmt, FinalizeStmt>;

// Resets a statement (and clears its bindings) when a scope ends, so a failed step never
// leaves it holding a read lock or a stale value.
class StmtReset {
public:
    explicit StmtReset(sqlite3_stmt* stmt) : stmt_(stmt) {}
    StmtReset(const StmtReset&) = delete;
    StmtReset& operator=(const StmtReset&) = delete;
    ~StmtReset();

private:
    sqlite3_stmt* stmt_;
};

} // namespace rangefinder::history
