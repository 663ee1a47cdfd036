// SPDX-License-Identifier: Apache-2.0
// Tests of `rangefinder press`: exit codes and messages against a listening SocketButton and none.
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>

#include "app/cli/cli.h"
#include "drivers/gpio/socket_button.h"
#include "tests/unit/cli/run_cli.h"

namespace rangefinder::cli {
namespace {

using testing::HasSubstr;

Outcome press(std::vector<std::string> args) {
    args.insert(args.begin(), "press");
    return rangefinder(std::move(args));
}

struct Daemon {
    explicit Daemon(std::string path) : button({.path = std::move(path)}) {
        opened = static_cast<bool>(button.open());
        loop = std::thread([this] {
            while (!stop) {
                pollfd p{button.fd(), POLLIN, 0};
                if (::poll(&p, 1, 20) == 1)
                    if (auto r = button.read())
                        edges += static_cast<int>(r->size());
            }
        });
    }
    ~Daemon() {
        stop = true;
        loop.join();
    }
    drivers::SocketButton button;
    bool opened = false;
    std::atomic<bool> stop{false};
    std::atomic<int> edges{0};
    std::thread loop;
};

std::string tempSocket() {
    return (std::filesystem::temp_directory_path() /
            ("rangefinder-press-" + std::to_string(::getpid()) + ".sock"))
        .string();
}

TEST(ThePressCommand, ExitsZeroOnceTheDaemonAcknowledges) {
    const std::string path = tempSocket();
    Daemon daemon(path);
    ASSERT_TRUE(daemon.opened);
    const Outcome r = press({"--socket", path});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("press acknowledged"));
    const Outcome l = press({"--long", "--socket", path});
    EXPECT_EQ(l.code, 0) << l.err;
    EXPECT_THAT(l.out, HasSubstr("long press acknowledged"));
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (daemon.edges < 4 && std::chrono::steady_clock::now() < until)
        std::this_thread::yield();
    EXPECT_EQ(daemon.edges, 4);
}

TEST(ThePressCommand, ExitsTwoWithAClearMessageWhenNoDaemonListens) {
    const Outcome r = press({"--socket", tempSocket() + ".missing"});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr("no daemon listening"));
    EXPECT_THAT(r.err, HasSubstr(".missing does not exist"));
}

TEST(ThePressCommand, UsesTheServicesRuntimeDirectoryByDefault) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("rangefinder-runtime-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    ::setenv("RUNTIME_DIRECTORY", dir.c_str(), 1);
    {
        Daemon daemon((dir / "control.sock").string());
        ASSERT_TRUE(daemon.opened);
        EXPECT_EQ(press({}).code, 0);
    }
    ::unsetenv("RUNTIME_DIRECTORY");
    std::filesystem::remove_all(dir);
}

TEST(ThePressCommand, RejectsAnUnknownOption) {
    EXPECT_EQ(press({"--hard"}).code, kBadInput);
}

} // namespace
} // namespace rangefinder::cli
