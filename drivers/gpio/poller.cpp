// SPDX-License-Identifier: Apache-2.0
// Poller (epoll) and DeadlineTimer (timerfd) for the buttons' single event-loop descriptor.
#include "drivers/gpio/poller.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>

#include <sys/epoll.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include "base/core/errno_text.h"

namespace rangefinder::drivers {

tl::expected<void, DeviceError> Poller::open() {
    const int fd = ::epoll_create1(EPOLL_CLOEXEC);
    if (fd < 0)
        return tl::unexpected(
            deviceError(errno, std::string("epoll_create1: ") + core::errnoText(errno)));
    epoll_ = UniqueFd(Sys::real(), fd);
    return {};
}

tl::expected<void, DeviceError> Poller::add(int fd) {
    epoll_event event{};
    event.events = EPOLLIN;
    event.data.fd = fd;
    if (::epoll_ctl(epoll_.get(), EPOLL_CTL_ADD, fd, &event) < 0)
        return tl::unexpected(
            deviceError(errno, std::string("epoll_ctl: ") + core::errnoText(errno)));
    return {};
}

void Poller::remove(int fd) {
    if (epoll_)
        ::epoll_ctl(epoll_.get(), EPOLL_CTL_DEL, fd, nullptr);
}

tl::expected<void, DeviceError> DeadlineTimer::open() {
    const int fd = ::timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
    if (fd < 0)
        return tl::unexpected(
            deviceError(errno, std::string("timerfd_create: ") + core::errnoText(errno)));
    timer_ = UniqueFd(Sys::real(), fd);
    return {};
}

void DeadlineTimer::armAt(std::chrono::nanoseconds when) {
    if (!timer_)
        return;
    // An all-zero it_value would disarm, so a deadline at (or before) zero becomes 1 ns.
    const auto ns = std::max<std::int64_t>(when.count(), 1);
    itimerspec spec{};
    spec.it_value.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
    spec.it_value.tv_nsec = static_cast<long>(ns % 1'000'000'000);
    ::timerfd_settime(timer_.get(), TFD_TIMER_ABSTIME, &spec, nullptr);
}

void DeadlineTimer::disarm() {
    if (!timer_)
        return;
    itimerspec spec{};
    ::timerfd_settime(timer_.get(), 0, &spec, nullptr);
}

void DeadlineTimer::consume() {
    if (!timer_)
        return;
    std::uint64_t expirations = 0;
    [[maybe_unused]] const ssize_t n = ::read(timer_.get(), &expirations, sizeof expirations);
}

} // namespace rangefinder::drivers
