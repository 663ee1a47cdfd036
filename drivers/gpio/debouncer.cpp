// SPDX-License-Identifier: Apache-2.0
// Debouncer: accepts a level once it held for the window, dated by the first edge of its burst.
#include "drivers/gpio/debouncer.h"

#include <algorithm>

namespace rangefinder::drivers {

Debouncer::Debouncer(std::chrono::nanoseconds window)
    : window_(std::max(window, std::chrono::nanoseconds(0))) {}

void Debouncer::reset(bool active, std::chrono::nanoseconds now) {
    stable_ = raw_ = active;
    lastEdge_ = now;
    burstStart_.reset();
}

void Debouncer::edge(const LineEdge& edge, std::vector<core::ButtonEvent>& out) {
    const std::chrono::nanoseconds t = std::max(edge.time, lastEdge_);
    settle(t, out);
    raw_ = edge.active;
    lastEdge_ = t;
    if (!burstStart_)
        burstStart_ = t;
    settle(t, out); // a zero window accepts at once
}

void Debouncer::settle(std::chrono::nanoseconds now, std::vector<core::ButtonEvent>& out) {
    if (!burstStart_ || now - lastEdge_ < window_)
        return;
    if (raw_ != stable_) {
        stable_ = raw_;
        out.push_back({stable_ ? core::Edge::Pressed : core::Edge::Released, *burstStart_});
    }
    burstStart_.reset();
}

std::optional<std::chrono::nanoseconds> Debouncer::deadline() const {
    if (!burstStart_ || raw_ == stable_)
        return std::nullopt;
    return lastEdge_ + window_;
}

} // namespace rangefinder::drivers
