// SPDX-License-Identifier: Apache-2.0
// Tests of the control socket client and protocol: acks, no daemon, refused, denied, no answer.
#include <future>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "drivers/gpio/control_socket.h"
#include "tests/unit/drivers/gpio/socket_test_support.h"

namespace rangefinder::drivers {
namespace {

using namespace std::chrono_literals;
using testing::HasSubstr;
using testing_support::TempDir;

// A daemon stand-in that accepts one client and answers `reply` to whatever it sends.
std::future<std::string> answerOnce(int listening, std::string reply) {
    return std::async(std::launch::async, [listening, reply] {
        const int client = ::accept(listening, nullptr, nullptr);
        char request[64] = {};
        const ssize_t n = ::recv(client, request, sizeof request - 1, 0);
        ::send(client, reply.data(), reply.size(), 0);
        ::close(client);
        return std::string(request, n > 0 ? static_cast<std::size_t>(n) : 0);
    });
}

TEST(TheControlSocketProtocol, KnowsItsTwoRequests) {
    EXPECT_EQ(requestFor(PressKind::Short), "press");
    EXPECT_EQ(requestFor(PressKind::Long), "long");
    EXPECT_EQ(parseRequest("press"), PressKind::Short);
    EXPECT_EQ(parseRequest("long\n"), PressKind::Long);
    EXPECT_EQ(parseRequest("pres"), std::nullopt);
    EXPECT_EQ(parseRequest(""), std::nullopt);
}

// Found by tests/fuzz (control_socket): "press" and newlines past the 64 bytes the daemon
// reads were a press to the parser and an unknown request to the daemon.
TEST(TheControlSocketProtocol, TakesNoRequestLongerThanTheDaemonReads) {
    const std::string press = "press" + std::string(kMaxRequestBytes - 5, '\n');
    EXPECT_EQ(parseRequest(press), PressKind::Short);
    EXPECT_EQ(parseRequest(press + "\n"), std::nullopt);
}

TEST(TheControlSocketProtocol, LivesInTheServicesRuntimeDirectory) {
    ::setenv("RUNTIME_DIRECTORY", "/run/rangefinder-test:/run/other", 1);
    EXPECT_EQ(defaultControlSocketPath(), "/run/rangefinder-test/control.sock");
    ::unsetenv("RUNTIME_DIRECTORY");
    EXPECT_EQ(defaultControlSocketPath(), "/run/rangefinder/control.sock");
}

TEST(ThePressClient, SendsItsRequestAndSucceedsOnTheAck) {
    TempDir dir;
    const int listening = testing_support::boundSocket(dir.file("control.sock"), true);
    auto server = answerOnce(listening, "ok");
    EXPECT_TRUE(sendPress(dir.file("control.sock"), PressKind::Long, 2000ms));
    EXPECT_EQ(server.get(), "long");
    ::close(listening);
}

TEST(ThePressClient, SaysNoDaemonListensWhenTheSocketIsMissing) {
    TempDir dir;
    const auto r = sendPress(dir.file("control.sock"), PressKind::Short, 500ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, PressError::Kind::NoDaemon);
    EXPECT_THAT(r.error().message, HasSubstr(dir.file("control.sock") + " does not exist"));
}

TEST(ThePressClient, SaysNoDaemonListensOnAStaleSocket) {
    TempDir dir;
    ::close(testing_support::boundSocket(dir.file("control.sock"), false));
    const auto r = sendPress(dir.file("control.sock"), PressKind::Short, 500ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, PressError::Kind::NoDaemon);
    EXPECT_THAT(r.error().message, HasSubstr("connection refused"));
}

TEST(ThePressClient, NamesThePermissionProblemWhenOutsideTheGroup) {
    TempDir dir;
    const std::string path = dir.file("control.sock");
    const int listening = testing_support::boundSocket(path, true);
    ASSERT_EQ(::chmod(path.c_str(), 0660), 0);
    // Root passes every permission check, so the client runs as nobody in a child.
    ::chmod(std::filesystem::path(path).parent_path().c_str(), 0755);
    ::chmod(path.c_str(), ::geteuid() == 0 ? 0660 : 0000);
    int pipeFds[2];
    ASSERT_EQ(::pipe(pipeFds), 0);
    const pid_t child = ::fork();
    if (child == 0) {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0))
            ::_exit(90);
        const auto r = sendPress(path, PressKind::Short, 500ms);
        const std::string message = r ? "" : r.error().message;
        [[maybe_unused]] auto n = ::write(pipeFds[1], message.data(), message.size());
        ::_exit(r ? 0 : static_cast<int>(r.error().kind) + 10);
    }
    ::close(pipeFds[1]);
    char message[512] = {};
    [[maybe_unused]] auto n = ::read(pipeFds[0], message, sizeof message - 1);
    ::close(pipeFds[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), static_cast<int>(PressError::Kind::Denied) + 10) << message;
    EXPECT_THAT(std::string(message), HasSubstr("permission denied on " + path));
    EXPECT_THAT(std::string(message), HasSubstr("only members of the service's group"));
    ::close(listening);
}

TEST(ThePressClient, GivesUpOnADaemonThatNeverAnswers) {
    TempDir dir;
    // Listening, but nobody accepts: connect and send succeed, no answer comes.
    const int listening = testing_support::boundSocket(dir.file("control.sock"), true);
    const auto start = std::chrono::steady_clock::now();
    const auto r = sendPress(dir.file("control.sock"), PressKind::Short, 200ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, PressError::Kind::NoAnswer);
    EXPECT_THAT(r.error().message, HasSubstr("did not answer within 200 ms"));
    EXPECT_GE(std::chrono::steady_clock::now() - start, 200ms);
    ::close(listening);
}

TEST(ThePressClient, ReportsTheDaemonsRefusal) {
    TempDir dir;
    const int listening = testing_support::boundSocket(dir.file("control.sock"), true);
    auto server = answerOnce(listening, "error busy");
    const auto r = sendPress(dir.file("control.sock"), PressKind::Short, 2000ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, PressError::Kind::Refused);
    EXPECT_THAT(r.error().message, HasSubstr("error busy"));
    server.get();
    ::close(listening);
}

TEST(ThePressClient, RejectsAPathTooLongForASocketAddress) {
    const auto r = sendPress("/tmp/" + std::string(200, 'x'), PressKind::Short, 100ms);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, PressError::Kind::Failed);
}

} // namespace
} // namespace rangefinder::drivers
