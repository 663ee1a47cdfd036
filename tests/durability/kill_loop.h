// SPDX-License-Identifier: Apache-2.0
// The kill -9 harness: kills a history writer at random moments and checks no committed row is
// lost.
#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace rangefinder::test {

// The writer tells the harness each id it committed as one decimal line on this fd.
inline constexpr int kCommittedFd = 3;
inline constexpr const char* kCommittedFdEnv = "RANGEFINDER_COMMITTED_FD";

struct KillLoopOptions {
    // argv of the writer (a test writer, or later rangefinderd): it finds the fd to report
    // on in $RANGEFINDER_COMMITTED_FD and writes "<id>\n" there right after append returns.
    std::vector<std::string> command;
    std::filesystem::path db; // the history it writes
    int kills = 40;
    int minDelayMs = 0; // each run lives a random time in [min, max] before its SIGKILL
    int maxDelayMs = 150;
    std::uint64_t seed = 1;
};

struct KillLoopResult {
    int kills = 0;                     // SIGKILLs delivered to a running writer
    std::int64_t committed = 0;        // distinct ids the writer reported
    std::int64_t found = 0;            // of those, present when the database was reopened
    std::int64_t lost = 0;             // committed - found, counted after the last kill
    std::int64_t rows = 0;             // rows in the database at the end
    int integrityFailures = 0;         // reopenings whose integrity_check was not ok
    std::vector<std::string> problems; // writer exits on its own, open errors, ...

    bool ok(const KillLoopOptions& options) const { return lost == 0 && soundRun(options); }
    // Ids were lost, and that is the only fault: what a negative control expects.
    bool onlyLost(const KillLoopOptions& options) const { return lost > 0 && soundRun(options); }
    // Every kill landed on a running writer, it committed something, no reopening failed.
    bool soundRun(const KillLoopOptions& options) const {
        return kills == options.kills && committed > 0 && integrityFailures == 0 &&
               problems.empty();
    }
};

// Runs the loop: start the writer, let it run, SIGKILL it, reopen the database read-write
// (as a restarted daemon would), check every id reported so far is there and
// integrity_check says ok; `kills` times. Progress and problems go to `log`.
KillLoopResult runKillLoop(const KillLoopOptions& options, std::ostream& log);

} // namespace rangefinder::test
