// SPDX-License-Identifier: Apache-2.0
// Tests of SocketButton on a real socket in a temporary directory: mode, presses, acks, stale
// files.
#include <fstream>
#include <future>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/stat.h>

#include "drivers/gpio/socket_button.h"
#include "tests/unit/drivers/gpio/socket_test_support.h"

namespace rangefinder::drivers {
namespace {

using core::ButtonEvent;
using core::Edge;
using core::monotonicNow;

using namespace std::chrono_literals;
using testing::HasSubstr;
using testing::IsEmpty;
using testing_support::TempDir;

// Serves the button until `events` edges arrived or `timeout` passed.
std::vector<ButtonEvent> serve(SocketButton& button, std::size_t events,
                               std::chrono::milliseconds timeout = 2000ms) {
    std::vector<ButtonEvent> got;
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (got.size() < events && std::chrono::steady_clock::now() < end) {
        pollfd p{button.fd(), POLLIN, 0};
        if (::poll(&p, 1, 50) != 1)
            continue;
        auto r = button.read();
        EXPECT_TRUE(r);
        if (r)
            got.insert(got.end(), r->begin(), r->end());
    }
    return got;
}

// Presses through the client (in another thread) while serving the button; returns the edges
// and checks the press was acknowledged.
std::vector<ButtonEvent> pressAndServe(SocketButton& button, const std::string& path,
                                       PressKind kind = PressKind::Short) {
    auto client = std::async(std::launch::async, [&] { return sendPress(path, kind, 2000ms); });
    auto events = serve(button, 2);
    const auto acked = client.get();
    EXPECT_TRUE(acked) << (acked ? "" : acked.error().message);
    return events;
}

TEST(ASocketButton, CreatesItsSocketWithMode0660) {
    TempDir dir;
    SocketButton button({.path = dir.file("control.sock")});
    ASSERT_TRUE(button.open());
    struct stat st {};
    ASSERT_EQ(::lstat(dir.file("control.sock").c_str(), &st), 0);
    EXPECT_TRUE(S_ISSOCK(st.st_mode));
    EXPECT_EQ(st.st_mode & 07777, 0660u);
}

TEST(ASocketButton, TurnsAPressIntoAPressedAndReleasedPairAndAcknowledgesIt) {
    TempDir dir;
    SocketButton button({.path = dir.file("control.sock")});
    ASSERT_TRUE(button.open());
    const auto before = monotonicNow();
    const auto events = pressAndServe(button, dir.file("control.sock"));
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].edge, Edge::Pressed);
    EXPECT_EQ(events[1].edge, Edge::Released);
    EXPECT_LT(events[1].time - events[0].time, 1s);
    EXPECT_GE(events[1].time, before);
    EXPECT_LE(events[1].time, monotonicNow());
}

TEST(ASocketButton, MakesALongPressLastAtLeastASecond) {
    TempDir dir;
    SocketButton button({.path = dir.file("control.sock")});
    ASSERT_TRUE(button.open());
    const auto events = pressAndServe(button, dir.file("control.sock"), PressKind::Long);
    ASSERT_EQ(events.size(), 2u);
    EXPECT_GE(events[1].time - events[0].time, 1s);
}

TEST(ASocketButton, ServesAClientThatConnectsBeforeItSends) {
    TempDir dir;
    SocketButton button({.path = dir.file("control.sock")});
    ASSERT_TRUE(button.open());
    const int client = testing_support::connectedClient(dir.file("control.sock"));
    ASSERT_GE(client, 0);
    auto first = button.read(); // accepts; nothing to read yet
    ASSERT_TRUE(first);
    EXPECT_THAT(*first, IsEmpty());
    ASSERT_EQ(::send(client, "press", 5, 0), 5);
    const auto events = serve(button, 2); // the waiting client wakes the fd
    EXPECT_EQ(events.size(), 2u);
    char reply[16] = {};
    EXPECT_EQ(::recv(client, reply, sizeof reply, 0), 2);
    EXPECT_STREQ(reply, "ok");
    ::close(client);
}

TEST(ASocketButton, AnswersAnUnknownRequestWithAnErrorAndNoEdges) {
    TempDir dir;
    SocketButton button({.path = dir.file("control.sock")});
    ASSERT_TRUE(button.open());
    const int client = testing_support::connectedClient(dir.file("control.sock"));
    ASSERT_EQ(::send(client, "jump", 4, 0), 4);
    EXPECT_THAT(serve(button, 1, 300ms), IsEmpty());
    char reply[128] = {};
    ASSERT_GT(::recv(client, reply, sizeof reply - 1, MSG_DONTWAIT), 0);
    EXPECT_THAT(std::string(reply), testing::StartsWith("error"));
    ::close(client);
}

// Found by tests/fuzz (control_socket): only the first 64 bytes of a request were read, so a
// longer message that began "press" and newlines was taken for a press.
TEST(ASocketButton, RefusesARequestLongerThanItReadsThoughItStartsAsAPress) {
    TempDir dir;
    SocketButton button({.path = dir.file("control.sock")});
    ASSERT_TRUE(button.open());
    const int client = testing_support::connectedClient(dir.file("control.sock"));
    const std::string request = "press" + std::string(70, '\n') + "jump";
    ASSERT_EQ(::send(client, request.data(), request.size(), 0),
              static_cast<ssize_t>(request.size()));
    EXPECT_THAT(serve(button, 1, 300ms), IsEmpty());
    char reply[128] = {};
    ASSERT_GT(::recv(client, reply, sizeof reply - 1, MSG_DONTWAIT), 0);
    EXPECT_THAT(std::string(reply), testing::StartsWith("error"));
    ::close(client);
}

// Whether the daemon closed `client` (EOF) within `timeout`, serving the button meanwhile.
bool closedWhileServing(SocketButton& button, int client, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
        serve(button, 1, 20ms);
        char byte = 0;
        if (::recv(client, &byte, 1, MSG_DONTWAIT) == 0)
            return true;
    }
    return false;
}

TEST(ASocketButton, DropsAnIdleClientOnItsOwnWithoutOtherTraffic) {
    TempDir dir;
    SocketButton button({.path = dir.file("control.sock"), .patience = 200ms});
    ASSERT_TRUE(button.open());
    const int client = testing_support::connectedClient(dir.file("control.sock"));
    ASSERT_GE(client, 0);
    const auto start = std::chrono::steady_clock::now();
    // Nothing but the idle client: only the button's own timer can wake its fd.
    EXPECT_TRUE(closedWhileServing(button, client, 2000ms));
    EXPECT_GE(std::chrono::steady_clock::now() - start, 200ms);
    ::close(client);
    pollfd p{button.fd(), POLLIN, 0};
    EXPECT_EQ(::poll(&p, 1, 300), 0) << "the fd stays readable with no client left";
}

TEST(ASocketButton, KeepsNoMoreThanItsCapOfIdleClientsAndStillServesAPress) {
    TempDir dir;
    SocketButton button({.path = dir.file("control.sock"), .patience = 10s});
    ASSERT_TRUE(button.open());
    std::vector<int> idle;
    for (std::size_t i = 0; i < kMaxClients + 4; ++i) {
        idle.push_back(testing_support::connectedClient(dir.file("control.sock")));
        ASSERT_GE(idle.back(), 0);
        ASSERT_TRUE(button.read());
    }
    // The four oldest were pushed out at once, long before their patience ran out.
    for (std::size_t i = 0; i < idle.size(); ++i) {
        char byte = 0;
        EXPECT_EQ(::recv(idle[i], &byte, 1, MSG_DONTWAIT) == 0, i < 4) << "client " << i;
    }
    EXPECT_EQ(pressAndServe(button, dir.file("control.sock")).size(), 2u);
    for (const int fd : idle)
        ::close(fd);
}

TEST(ASocketButton, ReplacesAStaleSocketFileLeftByACrashedDaemon) {
    TempDir dir;
    ::close(testing_support::boundSocket(dir.file("control.sock"), false));
    SocketButton button({.path = dir.file("control.sock")});
    ASSERT_TRUE(button.open());
    EXPECT_EQ(pressAndServe(button, dir.file("control.sock")).size(), 2u);
}

TEST(ASocketButton, RefusesToTakeOverTheSocketOfALiveDaemon) {
    TempDir dir;
    SocketButton first({.path = dir.file("control.sock")});
    ASSERT_TRUE(first.open());
    SocketButton second({.path = dir.file("control.sock")});
    const auto r = second.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("already listening"));
    EXPECT_EQ(pressAndServe(first, dir.file("control.sock")).size(), 2u);
}

TEST(ASocketButton, LeavesAFileThatIsNotASocketAlone) {
    TempDir dir;
    { std::ofstream(dir.file("control.sock")) << "precious"; }
    SocketButton button({.path = dir.file("control.sock")});
    const auto r = button.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("not a socket"));
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.file("control.sock")));
}

TEST(ASocketButton, RemovesItsSocketFileWhenDestroyed) {
    TempDir dir;
    {
        SocketButton button({.path = dir.file("control.sock")});
        ASSERT_TRUE(button.open());
        EXPECT_TRUE(std::filesystem::exists(dir.file("control.sock")));
    }
    EXPECT_FALSE(std::filesystem::exists(dir.file("control.sock")));
}

TEST(ASocketButton, ReportsADirectoryThatDoesNotExist) {
    TempDir dir;
    SocketButton button({.path = dir.file("missing/control.sock")});
    const auto r = button.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("No such file or directory"));
}

} // namespace
} // namespace rangefinder::drivers
