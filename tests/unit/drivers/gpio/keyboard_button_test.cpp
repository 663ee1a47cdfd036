// SPDX-License-Identifier: Apache-2.0
// Tests of KeyboardButton on a pseudo-terminal: raw mode, keys to presses, the terminal restored.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>

#include "drivers/gpio/keyboard_button.h"

namespace rangefinder::drivers {
namespace {

using core::ButtonEvent;
using core::Edge;

using namespace std::chrono_literals;
using testing::HasSubstr;

struct Pty {
    Pty() {
        master = ::posix_openpt(O_RDWR | O_NOCTTY);
        ::grantpt(master);
        ::unlockpt(master);
        slave = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
    }
    ~Pty() {
        ::close(slave);
        ::close(master);
    }
    tcflag_t localFlags() const {
        termios t{};
        ::tcgetattr(slave, &t);
        return t.c_lflag;
    }
    void type(std::string_view keys) const {
        [[maybe_unused]] auto n = ::write(master, keys.data(), keys.size());
    }
    int master = -1;
    int slave = -1;
};

std::vector<ButtonEvent> readAfterWaiting(KeyboardButton& button) {
    pollfd p{button.fd(), POLLIN, 0};
    EXPECT_EQ(::poll(&p, 1, 1000), 1);
    auto r = button.read();
    EXPECT_TRUE(r);
    return r ? *r : std::vector<ButtonEvent>{};
}

TEST(AKeyboardButton, TurnsEchoAndLineEditingOffAndRestoresThem) {
    Pty pty;
    ASSERT_GE(pty.slave, 0);
    const tcflag_t before = pty.localFlags();
    ASSERT_TRUE(before & ICANON);
    {
        KeyboardButton button({.fd = pty.slave});
        ASSERT_TRUE(button.open());
        EXPECT_FALSE(pty.localFlags() & (ICANON | ECHO));
        EXPECT_TRUE(pty.localFlags() & ISIG); // Ctrl-C still interrupts
    }
    EXPECT_EQ(pty.localFlags(), before);
}

TEST(AKeyboardButton, MakesSpaceAShortPressAndLALongOne) {
    Pty pty;
    KeyboardButton button({.fd = pty.slave});
    ASSERT_TRUE(button.open());
    pty.type(" l");
    const auto events = readAfterWaiting(button);
    ASSERT_EQ(events.size(), 4u);
    EXPECT_EQ(events[0].edge, Edge::Pressed);
    EXPECT_EQ(events[1].edge, Edge::Released);
    EXPECT_LT(events[1].time - events[0].time, 1s);
    EXPECT_EQ(events[2].edge, Edge::Pressed);
    EXPECT_EQ(events[3].edge, Edge::Released);
    EXPECT_GE(events[3].time - events[2].time, 1s);
}

TEST(AKeyboardButton, IgnoresOtherKeys) {
    Pty pty;
    KeyboardButton button({.fd = pty.slave});
    ASSERT_TRUE(button.open());
    pty.type("xyz\n");
    const auto events = readAfterWaiting(button);
    EXPECT_EQ(events.size(), 2u); // only Enter
}

TEST(AKeyboardButton, RefusesSomethingThatIsNotATerminal) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    KeyboardButton button({.fd = fds[0]});
    const auto r = button.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("not a terminal"));
    EXPECT_EQ(button.fd(), -1);
    ::close(fds[0]);
    ::close(fds[1]);
}

} // namespace
} // namespace rangefinder::drivers
