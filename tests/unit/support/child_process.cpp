// SPDX-License-Identifier: Apache-2.0
// posix_spawn with redirected output, and waiting with a timeout.
#include "tests/unit/support/child_process.h"

#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace rangefinder::test {
namespace {

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string nameOf(const std::string& assignment) {
    return assignment.substr(0, assignment.find('='));
}

} // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, std::vector<std::string> env,
                           const std::filesystem::path& logDir, const std::string& name)
    : out_(logDir / (name + ".out")), err_(logDir / (name + ".err")) {
    std::vector<std::string> envStore;
    for (char** e = environ; *e; ++e) {
        const std::string var(*e);
        bool replaced = false;
        for (const std::string& mine : env)
            replaced = replaced || nameOf(mine) == nameOf(var);
        if (!replaced)
            envStore.push_back(var);
    }
    envStore.insert(envStore.end(), env.begin(), env.end());
    std::vector<char*> args, envp;
    for (auto& a : argv)
        args.push_back(a.data());
    args.push_back(nullptr);
    for (auto& e : envStore)
        envp.push_back(e.data());
    envp.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, out_.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0644);
    if (posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), envp.data()) != 0)
        pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
}

ChildProcess::~ChildProcess() {
    if (pid_ > 0 && !exited_) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
}

int ChildProcess::wait(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!exited_) {
        int status = 0;
        if (pid_ <= 0)
            return -1;
        if (::waitpid(pid_, &status, WNOHANG) == pid_) {
            exited_ = true;
            status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
            break;
        }
        if (std::chrono::steady_clock::now() >= end)
            return -1;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return status_;
}

void ChildProcess::signal(int sig) {
    if (pid_ > 0 && !exited_)
        ::kill(pid_, sig);
}

bool ChildProcess::running() {
    return wait(std::chrono::milliseconds(0)) == -1 && pid_ > 0;
}

std::string ChildProcess::out() const {
    return slurp(out_);
}

std::string ChildProcess::err() const {
    return slurp(err_);
}

} // namespace rangefinder::test
