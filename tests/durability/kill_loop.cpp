// SPDX-License-Identifier: Apache-2.0
// The kill loop: fork/exec the writer with a pipe on fd 3, SIGKILL it, verify the history.
#include "tests/durability/kill_loop.h"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <random>
#include <set>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/history/history.h"

namespace rangefinder::test {
namespace {

using Clock = std::chrono::steady_clock;

struct Child {
    pid_t pid = -1;
    int readFd = -1;
};

Child spawn(const std::vector<std::string>& command) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0)
        return {};
    std::vector<char*> argv;
    for (const std::string& a : command)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        // Only async-signal-safe calls from here to exec.
        if (fds[1] == kCommittedFd)
            fcntl(fds[1], F_SETFD, 0);
        else if (dup2(fds[1], kCommittedFd) < 0)
            _exit(126);
        execvp(argv[0], argv.data());
        _exit(127);
    }
    close(fds[1]);
    if (pid < 0) {
        close(fds[0]);
        return {};
    }
    return {pid, fds[0]};
}

// Reads whatever the writer reports until `deadline` (or EOF when there is none), or, with
// `untilOne`, until it has reported one more id.
void drain(int fd, std::string& pending, std::set<std::int64_t>& ids,
           std::optional<Clock::time_point> deadline, bool untilOne = false) {
    const std::size_t before = ids.size();
    for (;;) {
        int timeoutMs = -1;
        if (deadline) {
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now());
            if (left.count() <= 0)
                return;
            timeoutMs = static_cast<int>(left.count());
        }
        pollfd p{fd, POLLIN, 0};
        const int n = poll(&p, 1, timeoutMs);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return;
        char buf[4096];
        const ssize_t got = read(fd, buf, sizeof buf);
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0)
            return; // EOF: the writer is gone
        pending.append(buf, static_cast<std::size_t>(got));
        for (std::size_t nl; (nl = pending.find('\n')) != std::string::npos;) {
            const std::string line = pending.substr(0, nl);
            pending.erase(0, nl + 1);
            char* end = nullptr;
            const long long id = std::strtoll(line.c_str(), &end, 10);
            if (!line.empty() && end && *end == '\0')
                ids.insert(id);
        }
        if (untilOne && ids.size() > before)
            return;
    }
}

std::string describe(int status) {
    if (WIFEXITED(status))
        return "exited with status " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status))
        return std::string("was killed by ") + strsignal(WTERMSIG(status));
    return "stopped";
}

} // namespace

KillLoopResult runKillLoop(const KillLoopOptions& options, std::ostream& log) {
    KillLoopResult result;
    if (options.command.empty()) {
        result.problems.push_back("no command to run");
        return result;
    }
    ::setenv(kCommittedFdEnv, std::to_string(kCommittedFd).c_str(), 1);
    std::mt19937_64 random(options.seed);
    std::uniform_int_distribution<int> delayMs(options.minDelayMs, options.maxDelayMs);
    std::set<std::int64_t> reported, lost;

    for (int run = 0; run < options.kills; ++run) {
        const Child child = spawn(options.command);
        if (child.pid < 0) {
            result.problems.push_back(std::string("cannot start the writer: ") +
                                      std::strerror(errno));
            break;
        }
        std::string pending;
        // Every other run counts its life from the writer's first report, so kills land in
        // steady writing even when start-up is slow (ASan, a loaded machine); the others
        // count from the start and so also hit start-up and schema creation.
        if (run % 2 == 1)
            drain(child.readFd, pending, reported, Clock::now() + std::chrono::seconds(30), true);
        drain(child.readFd, pending, reported,
              Clock::now() + std::chrono::milliseconds(delayMs(random)));
        int status = 0;
        if (waitpid(child.pid, &status, WNOHANG) == child.pid) {
            result.problems.push_back("run " + std::to_string(run) + ": the writer " +
                                      describe(status) + " before it was killed");
        } else {
            kill(child.pid, SIGKILL);
            waitpid(child.pid, &status, 0);
            ++result.kills;
        }
        drain(child.readFd, pending, reported, std::nullopt);
        close(child.readFd);

        // Reopen as the restarted daemon would: read-write, which also recovers the WAL.
        auto history = history::History::open(options.db);
        if (!history) {
            result.problems.push_back("run " + std::to_string(run) + ": " +
                                      history.error().message);
            continue;
        }
        if (auto ok = history->integrityCheck(); !ok) {
            ++result.integrityFailures;
            log << "kill_loop: run " << run << ": " << ok.error().message << "\n";
        }
        auto rows = history->list(std::nullopt, SIZE_MAX);
        if (!rows) {
            result.problems.push_back("run " + std::to_string(run) + ": " + rows.error().message);
            continue;
        }
        std::set<std::int64_t> present;
        for (const auto& e : *rows)
            present.insert(e.id);
        // An id missing once counts as lost for good: a later run may reuse the number
        // for another reading.
        std::int64_t missingNow = 0;
        for (std::int64_t id : reported)
            if (!present.count(id) && lost.insert(id).second)
                ++missingNow;
        if (missingNow > 0)
            log << "kill_loop: run " << run << ": " << missingNow << " committed ids missing\n";
        result.committed = static_cast<std::int64_t>(reported.size());
        result.lost = static_cast<std::int64_t>(lost.size());
        result.found = result.committed - result.lost;
        result.rows = static_cast<std::int64_t>(present.size());
    }
    return result;
}

} // namespace rangefinder::test
