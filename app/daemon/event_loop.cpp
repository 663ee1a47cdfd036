// SPDX-License-Identifier: Apache-2.0
// sd-event sources behind std::function callbacks.
#include "app/daemon/event_loop.h"

#include <csignal>
#include <ctime>
#include <map>
#include <vector>

#include <sys/epoll.h>
#include <systemd/sd-event.h>

#include "base/core/errno_text.h"

namespace rangefinder::daemon {
namespace {

struct SourceUnref {
    void operator()(sd_event_source* s) const { sd_event_source_unref(s); }
};
using SourcePtr = std::unique_ptr<sd_event_source, SourceUnref>;

std::string err(const char* what, int r) {
    return std::string(what) + ": " + core::errnoText(-r);
}

uint64_t microseconds(core::Time t) {
    return static_cast<uint64_t>(
        std::max<int64_t>(0, std::chrono::duration_cast<std::chrono::microseconds>(t).count()));
}

} // namespace

struct EventLoop::Impl {
    sd_event* event = nullptr;
    struct Callback {
        std::function<void()> fn;
        SourcePtr source;
        core::Time interval{0}; // a periodic timer's; 0 for a one-shot
    };
    std::vector<std::unique_ptr<Callback>> watches;
    std::map<std::string, std::unique_ptr<Callback>> timers;
    SourcePtr sigterm, sigint;
    int exitCode = 0;

    static int onIo(sd_event_source*, int, uint32_t, void* user) {
        static_cast<Callback*>(user)->fn();
        return 0;
    }
    static int onTime(sd_event_source* source, uint64_t, void* user) {
        auto* cb = static_cast<Callback*>(user);
        if (cb->interval.count() > 0) { // re-armed first, so the callback may cancel it
            sd_event_source_set_time(source, microseconds(core::monotonicNow() + cb->interval));
            sd_event_source_set_enabled(source, SD_EVENT_ONESHOT);
        }
        // A copy: the callback may re-arm its own timer, which replaces cb->fn.
        const std::function<void()> fn = cb->fn;
        fn();
        return 0;
    }

    tl::expected<Callback*, std::string> timer(const std::string& name, core::Time when) {
        auto& slot = timers[name];
        if (slot) {
            sd_event_source_set_time(slot->source.get(), microseconds(when));
            return slot.get();
        }
        slot = std::make_unique<Callback>();
        sd_event_source* s = nullptr;
        const int r = sd_event_add_time(event, &s, CLOCK_MONOTONIC, microseconds(when), 1000,
                                        &onTime, slot.get());
        if (r < 0) {
            timers.erase(name);
            return tl::unexpected(err("sd_event_add_time", r));
        }
        slot->source.reset(s);
        return slot.get();
    }
};

EventLoop::EventLoop() : impl_(std::make_unique<Impl>()) {
    sd_event_new(&impl_->event);
}

EventLoop::~EventLoop() {
    impl_->watches.clear();
    impl_->timers.clear();
    impl_->sigterm.reset();
    impl_->sigint.reset();
    sd_event_unref(impl_->event);
}

tl::expected<void, std::string> EventLoop::watch(int fd, std::function<void()> ready) {
    auto cb = std::make_unique<Impl::Callback>();
    cb->fn = std::move(ready);
    sd_event_source* s = nullptr;
    const int r =
        sd_event_add_io(impl_->event, &s, fd, EPOLLIN | EPOLLERR | EPOLLHUP, &Impl::onIo, cb.get());
    if (r < 0)
        return tl::unexpected(err("sd_event_add_io", r));
    cb->source.reset(s);
    impl_->watches.push_back(std::move(cb));
    return {};
}

tl::expected<void, std::string> EventLoop::at(const std::string& name, core::Time when,
                                              std::function<void()> due) {
    return impl_->timer(name, when).map([&](Impl::Callback* cb) {
        cb->fn = std::move(due);
        cb->interval = core::Time{0};
        sd_event_source_set_enabled(cb->source.get(), SD_EVENT_ONESHOT);
    });
}

tl::expected<void, std::string> EventLoop::every(const std::string& name, core::Time interval,
                                                 std::function<void()> due) {
    return impl_->timer(name, core::monotonicNow() + interval).map([&](Impl::Callback* cb) {
        cb->fn = std::move(due);
        cb->interval = interval;
        sd_event_source_set_enabled(cb->source.get(), SD_EVENT_ONESHOT);
    });
}

void EventLoop::cancel(const std::string& name) {
    auto it = impl_->timers.find(name);
    if (it != impl_->timers.end())
        sd_event_source_set_enabled(it->second->source.get(), SD_EVENT_OFF);
}

tl::expected<void, std::string> EventLoop::exitOnSignals(int code) {
    sigset_t mask;
    sigemptyset(&mask);
    sigaddset(&mask, SIGTERM);
    sigaddset(&mask, SIGINT);
    pthread_sigmask(SIG_BLOCK, &mask, nullptr);
    impl_->exitCode = code;
    for (int sig : {SIGTERM, SIGINT}) {
        sd_event_source* s = nullptr;
        const int r = sd_event_add_signal(
            impl_->event, &s, sig,
            [](sd_event_source* src, const struct signalfd_siginfo*, void* user) {
                auto* impl = static_cast<Impl*>(user);
                return sd_event_exit(sd_event_source_get_event(src), impl->exitCode);
            },
            impl_.get());
        if (r < 0)
            return tl::unexpected(err("sd_event_add_signal", r));
        (sig == SIGTERM ? impl_->sigterm : impl_->sigint).reset(s);
    }
    return {};
}

int EventLoop::run() {
    const int r = sd_event_loop(impl_->event);
    return r < 0 ? 1 : r;
}

void EventLoop::exit(int code) {
    sd_event_exit(impl_->event, code);
}

} // namespace rangefinder::daemon
