// SPDX-License-Identifier: Apache-2.0
// `history_append_loop`: a history writer for the kill loop; appends readings until it is killed.
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include <unistd.h>

#include "app/history/history.h"
#include "app/history/timestamp.h"
#include "tests/durability/kill_loop.h"
#include "tests/unit/history/sample_record.h"

namespace {

// Writes all of `text` to fd, or returns false.
bool writeAll(int fd, const std::string& text) {
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = write(fd, text.data() + done, text.size() - done);
        if (n <= 0)
            return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

} // namespace

int main(int argc, char** argv) {
    std::string db;
    bool lie = false; // report an id before it is committed: the harness must catch this
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--db" && i + 1 < argc)
            db = argv[++i];
        else if (a == "--report-before-commit")
            lie = true;
        else {
            std::cerr << "usage: history_append_loop --db PATH [--report-before-commit]\n";
            return 2;
        }
    }
    const char* fdText = std::getenv(rangefinder::test::kCommittedFdEnv);
    const int fd = fdText ? std::atoi(fdText) : 1;

    auto history = rangefinder::history::History::open(db);
    if (!history) {
        std::cerr << "history_append_loop: " << history.error().message << "\n";
        return 1;
    }
    // A config text of its own per run, so each run's first append also inserts a config.
    const std::string config =
        "# run " + std::to_string(getpid()) + "\n[ranging]\nbaseline_mm = 80\nrepeats = 10\n";
    std::int64_t next = 0;
    for (std::int64_t n = 0;; ++n) {
        auto r = rangefinder::history::test::sampleRecord(rangefinder::history::nowUnixMs(),
                                                          30.0 + double(n % 200) / 10.0, config);
        if (n % 5 == 4) { // now and then a failed reading, with its nulls
            r.status = "no_target";
            r.distanceCm.reset();
            r.measured = 0;
            r.left = r.right = {};
        }
        if (lie && next > 0) {
            if (!writeAll(fd, std::to_string(next) + "\n"))
                return 1;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        const auto id = history->append(r);
        if (!id) {
            std::cerr << "history_append_loop: " << id.error().message << "\n";
            return 1;
        }
        next = *id + 1;
        if (!lie && !writeAll(fd, std::to_string(*id) + "\n"))
            return 1;
    }
}
