// SPDX-License-Identifier: Apache-2.0
// The errors of the history store: a kind the daemon can act on and a message naming the file.
#pragma once

#include <string>
#include <string_view>

namespace rangefinder::history {

struct HistoryError {
    enum class Kind {
        Missing,  // the file (or its folder) does not exist or cannot be opened
        Corrupt,  // not a database, or a damaged one: move it aside and start afresh
        Full,     // disk (or the configured size limit) full; committed rows are intact
        Io,       // an I/O error from the kernel
        ReadOnly, // opened read-only, or the file or folder is not writable
        Busy,     // another connection held a lock longer than the busy timeout
        Schema,   // written by a newer rangefinder, or not a history database
        Invalid,  // the record breaks a constraint (e.g. measured > pairs)
        Other,
    };
    Kind kind = Kind::Other;
    std::string message; // "history /var/lib/rangefinder/history.db: ..."
    int sqliteCode = 0;  // the extended SQLite result code, 0 when not from SQLite
};

std::string_view toString(HistoryError::Kind kind); // "missing", "corrupt", "full", ...

// The kind of an (extended) SQLite result code.
HistoryError::Kind kindOfSqliteCode(int code);

} // namespace rangefinder::history
