// SPDX-License-Identifier: Apache-2.0
// The handles' SQLite calls, kept out of the headers.
#include "app/history/sqlite_handle.h"

#include <sqlite3.h>

namespace rangefinder::history {

void CloseDb::operator()(sqlite3* db) const noexcept {
    sqlite3_close_v2(db);
}

void FinalizeStmt::operator()(sqlite3_stmt* stmt) const noexcept {
    sqlite3_finalize(stmt);
}

StmtReset::~StmtReset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
}

} // namespace rangefinder::history
