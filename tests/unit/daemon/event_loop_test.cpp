// SPDX-License-Identifier: Apache-2.0
// Tests of the event loop over sd-event: watches, one-shot and periodic timers, signals.
#include <csignal>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "app/daemon/event_loop.h"

namespace rangefinder::daemon {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

core::Time in(core::Time dt) {
    return core::monotonicNow() + dt;
}

TEST(TheEventLoop, CallsAWatchWhenItsDescriptorIsReadable) {
    EventLoop loop;
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    char got = 0;
    ASSERT_TRUE(loop.watch(fds[0], [&] {
        ASSERT_EQ(::read(fds[0], &got, 1), 1);
        loop.exit(7);
    }));
    ASSERT_TRUE(loop.at("write", in(10ms), [&] { ASSERT_EQ(::write(fds[1], "x", 1), 1); }));
    EXPECT_EQ(loop.run(), 7);
    EXPECT_EQ(got, 'x');
    ::close(fds[0]);
    ::close(fds[1]);
}

TEST(TheEventLoop, RunsATimerOnceAtItsTime) {
    EventLoop loop;
    int calls = 0;
    const core::Time start = core::monotonicNow();
    core::Time calledAt{0};
    ASSERT_TRUE(loop.at("once", start + 30ms, [&] {
        ++calls;
        calledAt = core::monotonicNow();
    }));
    ASSERT_TRUE(loop.at("end", start + 150ms, [&] { loop.exit(0); }));
    EXPECT_EQ(loop.run(), 0);
    EXPECT_EQ(calls, 1);
    EXPECT_GE(calledAt - start, 30ms);
}

TEST(TheEventLoop, LetsATimerReArmItselfFromItsCallback) {
    EventLoop loop;
    int calls = 0;
    std::function<void()> again = [&] {
        if (++calls == 3)
            loop.exit(0);
        else
            ASSERT_TRUE(loop.at("self", in(5ms), again));
    };
    ASSERT_TRUE(loop.at("self", in(5ms), again));
    EXPECT_EQ(loop.run(), 0);
    EXPECT_EQ(calls, 3);
}

TEST(TheEventLoop, RepeatsAPeriodicTimerUntilItIsCancelled) {
    EventLoop loop;
    int ticks = 0;
    ASSERT_TRUE(loop.every("tick", 10ms, [&] {
        if (++ticks == 5) {
            loop.cancel("tick");
            ASSERT_TRUE(loop.at("end", in(60ms), [&] { loop.exit(0); }));
        }
    }));
    EXPECT_EQ(loop.run(), 0);
    EXPECT_EQ(ticks, 5); // none after the cancel
}

TEST(TheEventLoop, DoesNotRunACancelledTimer) {
    EventLoop loop;
    bool ran = false;
    ASSERT_TRUE(loop.at("never", in(10ms), [&] { ran = true; }));
    loop.cancel("never");
    ASSERT_TRUE(loop.at("end", in(50ms), [&] { loop.exit(0); }));
    EXPECT_EQ(loop.run(), 0);
    EXPECT_FALSE(ran);
}

TEST(TheEventLoop, RefusesToWatchABadDescriptorAndSaysWhy) {
    EventLoop loop;
    auto r = loop.watch(-1, [] {});
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error(), HasSubstr("sd_event_add_io"));
}

TEST(TheEventLoop, EndsWithItsCodeOnSigterm) {
    sigset_t before;
    pthread_sigmask(SIG_SETMASK, nullptr, &before);
    {
        EventLoop loop;
        ASSERT_TRUE(loop.exitOnSignals(3));
        ASSERT_TRUE(loop.at("signal", in(10ms), [] { ::kill(::getpid(), SIGTERM); }));
        ASSERT_TRUE(loop.at("timeout", in(2s), [&] { loop.exit(99); }));
        EXPECT_EQ(loop.run(), 3);
    }
    pthread_sigmask(SIG_SETMASK, &before, nullptr);
}

} // namespace
} // namespace rangefinder::daemon
