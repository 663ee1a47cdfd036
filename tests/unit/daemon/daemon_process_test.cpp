// SPDX-License-Identifier: Apache-2.0
// Tests of rangefinderd as a process: bad settings exit 78 with file:line, sd_notify READY,
// STATUS, WATCHDOG and STOPPING, a press on the control socket stored in the history, a clean
// stop on SIGTERM, and the unattended demo.
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/history/history.h"
#include "drivers/gpio/control_socket.h"
#include "tests/unit/support/temp_dir.h"

extern char** environ;

namespace rangefinder {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// A datagram socket standing in for systemd's notify socket.
class NotifySocket {
public:
    explicit NotifySocket(const std::filesystem::path& path) : path_(path) {
        fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        sockaddr_un addr{};
        addr.sun_family = AF_UNIX;
        std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", path.c_str());
        bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
    }
    ~NotifySocket() { ::close(fd_); }
    // Messages until one contains `want` (true) or the time runs out (false).
    bool waitFor(const std::string& want, std::chrono::milliseconds timeout) {
        const auto end = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < end) {
            pollfd p{fd_, POLLIN, 0};
            if (poll(&p, 1, 100) <= 0)
                continue;
            char buf[4096];
            const ssize_t n = recv(fd_, buf, sizeof buf, 0);
            if (n <= 0)
                continue;
            const std::string msg(buf, std::size_t(n));
            received_ += msg + "\n";
            if (msg.find(want) != std::string::npos)
                return true;
        }
        return false;
    }
    const std::string& received() const { return received_; }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    int fd_ = -1;
    std::string received_;
};

class Daemon {
public:
    Daemon(std::vector<std::string> args, std::vector<std::string> env,
           const std::filesystem::path& logDir) {
        args.insert(args.begin(), RANGEFINDERD);
        std::vector<char*> argv;
        for (auto& a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        std::vector<std::string> envStore;
        for (char** e = environ; *e; ++e)
            if (std::string_view(*e).rfind("NOTIFY_SOCKET=", 0) != 0 &&
                std::string_view(*e).rfind("WATCHDOG_", 0) != 0)
                envStore.emplace_back(*e);
        envStore.insert(envStore.end(), env.begin(), env.end());
        std::vector<char*> envp;
        for (auto& e : envStore)
            envp.push_back(e.data());
        envp.push_back(nullptr);
        out_ = logDir / "stdout";
        err_ = logDir / "stderr";
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
        posix_spawn_file_actions_addopen(&actions, 2, err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
        posix_spawn(&pid_, RANGEFINDERD, &actions, nullptr, argv.data(), envp.data());
        posix_spawn_file_actions_destroy(&actions);
    }
    ~Daemon() {
        if (pid_ > 0 && !exited_) {
            kill(pid_, SIGKILL);
            waitpid(pid_, nullptr, 0);
        }
    }
    // The exit status, or -1 if it still runs after `timeout`.
    int wait(std::chrono::milliseconds timeout) {
        const auto end = std::chrono::steady_clock::now() + timeout;
        while (std::chrono::steady_clock::now() < end) {
            int status = 0;
            if (waitpid(pid_, &status, WNOHANG) == pid_) {
                exited_ = true;
                return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
            }
            std::this_thread::sleep_for(20ms);
        }
        return -1;
    }
    void signal(int sig) { kill(pid_, sig); }
    std::string out() const { return slurp(out_); }
    std::string err() const { return slurp(err_); }

private:
    pid_t pid_ = -1;
    bool exited_ = false;
    std::filesystem::path out_, err_;
};

std::string replaySettings(const test::TempDir& dir) {
    return "[cameras]\nsource = \"replay\"\ndataset = \"" RANGEFINDER_TEST_DATA_DIR "/sample\"\n"
           "[button]\ngpio = false\nsocket_path = \"" +
           (dir / "control.sock").string() +
           "\"\n[lcd]\ndriver = \"none\"\n"
           "[history]\npath = \"" +
           (dir / "history.db").string() + "\"\n[power]\nsplash_ms = 100\n";
}

TEST(TheDaemon, WithABadSettingsFileExits78NamingItsLine) {
    test::TempDir dir;
    const auto cfg = dir.write("rf.toml", "[cameras]\nfps = \"fast\"\n");
    Daemon d({"--config", cfg.string()}, {}, dir.path());
    EXPECT_EQ(d.wait(20s), 78);
    EXPECT_THAT(d.err(), HasSubstr(cfg.string() + ":2: cameras.fps: expected a number"));
}

TEST(TheDaemon, WithACalibrationProfileItCannotReadExits78NamingIt) {
    test::TempDir dir;
    const auto cfg = dir.write("rf.toml", "[ranging]\nprofile = \"missing.toml\"\n");
    Daemon d({"--config", cfg.string()}, {}, dir.path());
    EXPECT_EQ(d.wait(20s), 78);
    EXPECT_THAT(d.err(), HasSubstr("ranging.profile: " + (dir / "missing.toml").string()));
}

// A press waits as long as ten pairs take, so a test can expect n=10 however slow the machine:
// under qemu-user (the arm64 build's tests) the daemon measures about one pair a second.
constexpr const char* kPatientPress = "[measure]\nring_max_age_ms = 60000\ntimeout_ms = 60000\n";

TEST(TheDaemon, TellsSystemdItIsReadyStoresAPressAndStopsCleanly) {
    test::TempDir dir;
    const auto cfg = dir.write("rf.toml", replaySettings(dir) + kPatientPress);
    NotifySocket notify(dir / "notify.sock");
    Daemon d({"--config", cfg.string()},
             {"NOTIFY_SOCKET=" + notify.path().string(), "WATCHDOG_USEC=500000"}, dir.path());
    ASSERT_TRUE(notify.waitFor("READY=1", 30s)) << d.err();
    ASSERT_TRUE(notify.waitFor("STATUS=Ready", 30s)) << notify.received() << d.err();
    EXPECT_TRUE(notify.waitFor("WATCHDOG=1", 5s)) << notify.received();
    std::this_thread::sleep_for(800ms); // the ring fills with ten pairs (30 fps)

    auto pressed =
        drivers::sendPress((dir / "control.sock").string(), drivers::PressKind::Short, 5s);
    ASSERT_TRUE(pressed) << pressed.error().message;
    ASSERT_TRUE(notify.waitFor("STATUS=Showing ok", 60s)) << notify.received() << d.err();

    auto h = history::History::openReadOnly(dir / "history.db");
    ASSERT_TRUE(h) << h.error().message;
    auto rows = h->list(std::nullopt, 10);
    ASSERT_TRUE(rows);
    ASSERT_EQ(rows->size(), 1u);
    const history::HistoryRecord& r = rows->front().record;
    EXPECT_EQ(r.status, "ok");
    ASSERT_TRUE(r.distanceCm);
    EXPECT_NEAR(*r.distanceCm, 35, 0.5); // the sample pair is at 35 cm
    EXPECT_EQ(r.pairs, 10);
    EXPECT_THAT(r.config, HasSubstr("source = \"replay\""));
    EXPECT_THAT(d.err(), HasSubstr("reading ok"));
    // The red table is made before the cameras start, not at the capture thread's first frame.
    const std::string err = d.err();
    const auto table = err.find("red table for YUYV frames made in ");
    EXPECT_NE(table, std::string::npos) << err;
    EXPECT_LT(table, err.find("cameras streaming")) << err;

    d.signal(SIGTERM);
    EXPECT_EQ(d.wait(20s), 0) << d.err();
    EXPECT_TRUE(notify.waitFor("STOPPING=1", 1s)) << notify.received();
    EXPECT_FALSE(std::filesystem::exists(dir / "control.sock")); // removed on the way out
}

TEST(TheDaemon, KeepsMeasuringWithoutAUsableHistory) {
    test::TempDir dir;
    std::string settings = replaySettings(dir);
    settings.replace(settings.find(dir.path().string() + "/history.db"),
                     (dir.path().string() + "/history.db").size(), "/proc/nope/history.db");
    const auto cfg = dir.write("rf.toml", settings + kPatientPress);
    NotifySocket notify(dir / "notify.sock");
    Daemon d({"--config", cfg.string()}, {"NOTIFY_SOCKET=" + notify.path().string()}, dir.path());
    ASSERT_TRUE(notify.waitFor("STATUS=Ready", 30s)) << d.err();
    std::this_thread::sleep_for(800ms); // the ring fills with ten pairs (30 fps)
    ASSERT_TRUE(drivers::sendPress((dir / "control.sock").string(), drivers::PressKind::Short, 5s));
    EXPECT_TRUE(notify.waitFor("STATUS=Showing ok", 60s)) << notify.received() << d.err();
    EXPECT_THAT(d.err(), HasSubstr("NOT SAVED"));
    d.signal(SIGTERM);
    EXPECT_EQ(d.wait(20s), 0);
}

TEST(TheDemo, UnattendedPressesOncePrintsTheResultAndExitsZero) {
    test::TempDir dir;
    const auto cfg = dir.write("rf.toml", kPatientPress);
    Daemon d({"--demo", RANGEFINDER_TEST_DATA_DIR "/sample", "--state-dir", dir.path().string(),
              "--config", cfg.string()},
             {}, dir.path());
    EXPECT_EQ(d.wait(60s), 0) << d.err();
    EXPECT_THAT(d.out(), HasSubstr("cm"));
    EXPECT_THAT(d.out(), HasSubstr("n=10"));
    EXPECT_TRUE(std::filesystem::exists(dir / "history.db"));
}

} // namespace
} // namespace rangefinder
