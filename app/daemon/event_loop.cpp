// SPDX-License-Identifier: Apache-2.0
// sd-event sources behind std::function callbacks.
#include "app/daemon/event_loop.h"

#include <csignal>
#include <cstring>
#include <ctime>
#include <map>
#include <vector>

#include <sys/epoll.h>
#include <systemd/sd-event.h>

namespace rangefinder::daemon {
namespace {

struct SourceUnref {
    void operator()(sd_event_source* s) const { sd_event_source_unref(s); }
};
using SourcePtr = std::unique_ptr<sd_event_source, SourceUnref>;

std::string err(const char* what, int r) {
    return std::string(what) + ": " + std::strerror(-r);
}

} // namespace

Time monotonicNow() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
}

struct EventLoop::Impl {
    sd_event* event = nullptr;
    struct Callback {
        std::function<void()> fn;
        SourcePtr source;
    };
    std::vector<std::unique_ptr<Callback>> watches;
    std::map<std::string, std::unique_ptr<Callback>> timers;
    SourcePtr sigterm, sigint;
    int exitCode = 0;

    static int onIo(sd_event_source*, int, uint32_t, void* user) {
        static_cast<Callback*>(user)->fn();
        return 0;
    }
    static int onTime(sd_event_source*, uint64_t, void* user) {
        static_cast<Callback*>(user)->fn();
        return 0;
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

tl::expected<void, std::string> EventLoop::at(const std::string& name, Time when,
                                              std::function<void()> due) {
    const uint64_t usec = static_cast<uint64_t>(
        std::max<int64_t>(0, std::chrono::duration_cast<std::chrono::microseconds>(when).count()));
    auto& slot = impl_->timers[name];
    if (!slot) {
        slot = std::make_unique<Impl::Callback>();
        sd_event_source* s = nullptr;
        const int r = sd_event_add_time(impl_->event, &s, CLOCK_MONOTONIC, usec, 1000,
                                        &Impl::onTime, slot.get());
        if (r < 0) {
            impl_->timers.erase(name);
            return tl::unexpected(err("sd_event_add_time", r));
        }
        slot->source.reset(s);
    } else {
        sd_event_source_set_time(slot->source.get(), usec);
    }
    slot->fn = std::move(due);
    sd_event_source_set_enabled(slot->source.get(), SD_EVENT_ONESHOT);
    return {};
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
