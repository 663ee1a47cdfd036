// SPDX-License-Identifier: Apache-2.0
// Names of the history error kinds and the mapping from SQLite result codes to them.
#include "app/history/history_error.h"

#include <sqlite3.h>

namespace rangefinder::history {

std::string_view toString(HistoryError::Kind kind) {
    using K = HistoryError::Kind;
    switch (kind) {
    case K::Missing:
        return "missing";
    case K::Corrupt:
        return "corrupt";
    case K::Full:
        return "full";
    case K::Io:
        return "io";
    case K::ReadOnly:
        return "read_only";
    case K::Busy:
        return "busy";
    case K::Schema:
        return "schema";
    case K::Invalid:
        return "invalid";
    case K::Other:
        return "other";
    }
    return "other";
}

HistoryError::Kind kindOfSqliteCode(int code) {
    using K = HistoryError::Kind;
    switch (code & 0xff) {
    case SQLITE_FULL:
        return K::Full;
    case SQLITE_IOERR:
        return K::Io;
    case SQLITE_READONLY:
    case SQLITE_PERM:
        return K::ReadOnly;
    case SQLITE_CORRUPT:
    case SQLITE_NOTADB:
        return K::Corrupt;
    case SQLITE_CANTOPEN:
        return K::Missing;
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        return K::Busy;
    case SQLITE_CONSTRAINT:
    case SQLITE_MISMATCH:
    case SQLITE_RANGE:
        return K::Invalid;
    default:
        return K::Other;
    }
}

} // namespace rangefinder::history
