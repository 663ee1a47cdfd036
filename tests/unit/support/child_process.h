// SPDX-License-Identifier: Apache-2.0
// A program the test starts (the daemon, a broker): stdout and stderr to files, signals, wait.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/types.h>

namespace rangefinder::test {

class ChildProcess {
public:
    // Starts `argv` (argv[0] a path) with the test's environment plus `env` ("NAME=value",
    // replacing a variable of that name); stdin is /dev/null, stdout and stderr go to
    // `logDir`/`name`.out and .err. Killed (SIGKILL) when destroyed while it runs.
    ChildProcess(std::vector<std::string> argv, std::vector<std::string> env,
                 const std::filesystem::path& logDir, const std::string& name);
    ~ChildProcess();
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    // The exit status (128 + signal when killed), or -1 if it still runs after `timeout`.
    int wait(std::chrono::milliseconds timeout);
    void signal(int sig);
    bool running();
    pid_t pid() const { return pid_; }
    std::string out() const;
    std::string err() const;

private:
    pid_t pid_ = -1;
    bool exited_ = false;
    int status_ = -1;
    std::filesystem::path out_, err_;
};

} // namespace rangefinder::test
