// SPDX-License-Identifier: Apache-2.0
// `kill_loop`: the kill -9 durability check from the command line, for any history writer.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <system_error>

#include <CLI/CLI.hpp>

#include "tests/durability/kill_loop.h"

// The exit status when committed ids were lost and every other check passed (a negative
// control expects it); 1 is any other failure, 2 a usage error.
constexpr int kOnlyLost = 3;

int main(int argc, char** argv) {
    rangefinder::test::KillLoopOptions opt;
    bool fresh = false;
    CLI::App app{"Kills a history writer with SIGKILL at random moments and checks that every "
                 "id it reported on fd 3 ($RANGEFINDER_COMMITTED_FD) is still in the database "
                 "and that PRAGMA integrity_check is ok. Exit status 0: nothing lost and every "
                 "check passed; 3: committed ids lost, every other check passed; 1: any other "
                 "failure; 2: usage."};
    app.name("kill_loop");
    app.add_option("--db", opt.db, "The history database the writer writes")->required();
    app.add_option("--kills", opt.kills, "How many times to kill it")->check(CLI::Range(1, 100000));
    app.add_option("--min-ms", opt.minDelayMs, "Shortest life of one run")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--max-ms", opt.maxDelayMs, "Longest life of one run")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--seed", opt.seed, "Seed of the random delays (default: from the clock)");
    app.add_flag("--fresh", fresh, "Delete the database and its -wal/-shm first");
    app.add_option("command", opt.command, "The writer and its arguments (after --)")->required();
    opt.seed =
        static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
    CLI11_PARSE(app, argc, argv);
    if (opt.maxDelayMs < opt.minDelayMs) {
        std::cerr << "kill_loop: --max-ms must be at least --min-ms\n";
        return 2;
    }
    if (fresh)
        for (const char* suffix : {"", "-wal", "-shm"})
            std::filesystem::remove(opt.db.string() + suffix);
    // The writer's folder exists before it starts, as a service's state directory does: a kill
    // before the writer made it must not leave the harness unable to reopen the database.
    const std::filesystem::path folder = opt.db.parent_path();
    if (std::error_code e;
        !folder.empty() && !std::filesystem::create_directories(folder, e) && e) {
        std::cerr << "kill_loop: cannot make " << folder.string() << ": " << e.message() << "\n";
        return 1;
    }

    const auto r = rangefinder::test::runKillLoop(opt, std::cerr);
    for (const std::string& p : r.problems)
        std::cerr << "kill_loop: " << p << "\n";
    std::cout << "kill_loop: kills=" << r.kills << " committed=" << r.committed
              << " found=" << r.found << " lost=" << r.lost << " rows=" << r.rows
              << " integrity_failures=" << r.integrityFailures << " seed=" << opt.seed << "\n";
    if (r.ok(opt))
        return 0;
    return r.onlyLost(opt) ? kOnlyLost : 1;
}
