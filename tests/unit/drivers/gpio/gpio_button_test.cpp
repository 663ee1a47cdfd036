// SPDX-License-Identifier: Apache-2.0
// Tests of GpioButton on a scripted line: wake-ups through its one fd, debounce, timestamps,
// errors.
#include <cerrno>
#include <deque>
#include <iostream>
#include <thread>

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include "drivers/gpio/gpio_button.h"
#include "drivers/gpio/synthetic_press.h"

namespace rangefinder::drivers {
namespace {

using core::Edge;
using core::monotonicNow;

using namespace std::chrono_literals;
using testing::ElementsAre;
using testing::HasSubstr;
using testing::IsEmpty;

MATCHER_P2(IsEdge, edge, time, "") {
    return arg.edge == edge && arg.time == time;
}

// A line whose fd (a pipe) becomes readable when the test queues edges, like the kernel's.
class ScriptedLine final : public LineSource {
public:
    ~ScriptedLine() override {
        for (int fd : pipe_)
            if (fd >= 0)
                ::close(fd);
    }
    std::string name() const override { return "scripted:17"; }
    tl::expected<void, DeviceError> open() override {
        if (::pipe2(pipe_, O_NONBLOCK | O_CLOEXEC) != 0)
            return tl::unexpected(deviceError(errno, "pipe2"));
        return {};
    }
    int fd() const override { return pipe_[0]; }
    tl::expected<bool, DeviceError> active() override { return level; }
    tl::expected<std::vector<LineEdge>, DeviceError> read() override {
        char drain[64];
        while (::read(pipe_[0], drain, sizeof drain) > 0) {
        }
        if (!failure.empty())
            return tl::unexpected(deviceError(ENODEV, failure));
        std::vector<LineEdge> edges(queue.begin(), queue.end());
        queue.clear();
        return edges;
    }
    void push(bool active, std::chrono::nanoseconds at) {
        queue.push_back({active, at});
        [[maybe_unused]] auto n = ::write(pipe_[1], "e", 1);
    }

    bool level = false;
    std::string failure;
    std::deque<LineEdge> queue;

private:
    int pipe_[2] = {-1, -1};
};

bool readable(int fd, std::chrono::milliseconds timeout) {
    pollfd p{fd, POLLIN, 0};
    return ::poll(&p, 1, static_cast<int>(timeout.count())) == 1;
}

struct Fixture {
    ScriptedLine* line = new ScriptedLine;
    GpioButton button{std::unique_ptr<LineSource>(line), 20ms};
};

TEST(AGpioButton, OpensWithTheLinesLevelAndReportsNothingForIt) {
    Fixture f;
    f.line->level = true;
    ASSERT_TRUE(f.button.open());
    EXPECT_TRUE(f.button.pressed());
    auto events = f.button.read();
    ASSERT_TRUE(events);
    EXPECT_THAT(*events, IsEmpty());
    EXPECT_FALSE(readable(f.button.fd(), 50ms));
}

TEST(AGpioButton, WakesItsEventLoopOnceTheBounceHasSettledAndKeepsTheFirstTimestamp) {
    Fixture f;
    ASSERT_TRUE(f.button.open());
    const auto t0 = monotonicNow();
    f.line->push(true, t0);
    f.line->push(false, t0 + 1ms);
    f.line->push(true, t0 + 3ms);
    ASSERT_TRUE(readable(f.button.fd(), 0ms)); // the edges themselves
    auto early = f.button.read();
    ASSERT_TRUE(early);
    EXPECT_THAT(*early, IsEmpty()); // the level has not held for 20 ms yet

    // No further kernel event comes: the settle timer must wake the loop.
    ASSERT_TRUE(readable(f.button.fd(), 500ms));
    const auto woke = monotonicNow();
    auto events = f.button.read();
    ASSERT_TRUE(events);
    EXPECT_THAT(*events, ElementsAre(IsEdge(Edge::Pressed, t0)));
    EXPECT_GE(woke - t0, 23ms);
    std::cout << "[ measure  ] press reported "
              << std::chrono::duration<double, std::milli>(woke - (t0 + 3ms)).count()
              << " ms after the last bounce (window 20 ms), dated at the first edge\n";
    EXPECT_FALSE(readable(f.button.fd(), 50ms)); // timer consumed, not re-armed
}

TEST(AGpioButton, ReportsAWholePressAndReleaseInOrder) {
    Fixture f;
    ASSERT_TRUE(f.button.open());
    const auto t0 = monotonicNow();
    f.line->push(true, t0);
    f.line->push(false, t0 + 2ms);
    f.line->push(true, t0 + 4ms);
    f.line->push(false, t0 + 300ms);
    f.line->push(true, t0 + 301ms);
    f.line->push(false, t0 + 302ms);
    std::this_thread::sleep_for(340ms); // all of it waited in the kernel's queue
    auto events = f.button.read();
    ASSERT_TRUE(events);
    EXPECT_THAT(*events,
                ElementsAre(IsEdge(Edge::Pressed, t0), IsEdge(Edge::Released, t0 + 300ms)));
    EXPECT_FALSE(f.button.pressed());
}

TEST(AGpioButton, PassesOnTheLinesReadError) {
    Fixture f;
    ASSERT_TRUE(f.button.open());
    f.line->failure = "reading events: No such device";
    f.line->push(true, monotonicNow());
    auto events = f.button.read();
    ASSERT_FALSE(events);
    EXPECT_THAT(events.error().message, HasSubstr("No such device"));
}

TEST(AGpioButton, HasNoFdAndNoEventsBeforeItIsOpen) {
    Fixture f;
    EXPECT_EQ(f.button.fd(), -1);
    EXPECT_FALSE(f.button.read());
}

TEST(AGpiodLine, ReportsAMissingChipAsAnErrorRatherThanAnException) {
    GpioButton button(GpioButtonConfig{{.chip = "/dev/gpiochip-that-does-not-exist"}});
    const auto r = button.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("gpiochip-that-does-not-exist"));
    EXPECT_EQ(button.fd(), -1);
}

TEST(AGpiodLine, ReportsALineNameNoChipHas) {
    GpiodLine line({.chip = "", .line = "NO_SUCH_TRIGGER_LINE"});
    const auto r = line.open();
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().message, HasSubstr("NO_SUCH_TRIGGER_LINE"));
}

} // namespace
} // namespace rangefinder::drivers
