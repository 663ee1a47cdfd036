// SPDX-License-Identifier: Apache-2.0
// Debouncer: raw GPIO line edges (with the kernel's timestamps) -> clean press and release edges.
#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "drivers/gpio/button.h"

namespace rangefinder::drivers {

// One raw edge as the kernel reported it: the line's logical level after the edge
// (active = pressed, active-low already applied) and when it happened (CLOCK_MONOTONIC).
struct LineEdge {
    bool active = false;
    std::chrono::nanoseconds time{0};
};

// A level is accepted once it has held for the whole window with no edge; the accepted edge
// carries the kernel's timestamp of the first edge of its burst (the first contact), not the
// time it was accepted. So contact bounce and glitches shorter than the window vanish, a
// press is reported `window` late in wall time but with its true time, and edges always
// alternate Pressed/Released. A press shorter than the window is dropped as a glitch.
// Pure: time comes only from the edges and from the `now` given to settle().
class Debouncer {
public:
    explicit Debouncer(std::chrono::nanoseconds window = std::chrono::milliseconds(20));

    // Forgets the history: the line is `active` and stable as of `now`.
    void reset(bool active, std::chrono::nanoseconds now);

    // Feeds one raw edge. An edge repeating the current level (the kernel read the level
    // late, so a pulse was missed) counts as a bounce. Timestamps going backwards are
    // clamped to the last one seen.
    void edge(const LineEdge& edge, std::vector<core::ButtonEvent>& out);

    // Lets time pass up to `now` (the same clock as the edges): emits the pending edge
    // whose level has now held for the window.
    void settle(std::chrono::nanoseconds now, std::vector<core::ButtonEvent>& out);

    // When settle() should next be called to emit a pending edge; empty when none pends.
    std::optional<std::chrono::nanoseconds> deadline() const;

    bool pressed() const { return stable_; }
    std::chrono::nanoseconds window() const { return window_; }

private:
    std::chrono::nanoseconds window_;
    bool stable_ = false;                                // the debounced level reported last
    bool raw_ = false;                                   // the line's level after the last raw edge
    std::chrono::nanoseconds lastEdge_{0};               // when the line last changed
    std::optional<std::chrono::nanoseconds> burstStart_; // first edge since the level was stable
};

} // namespace rangefinder::drivers
