// SPDX-License-Identifier: Apache-2.0
// The measuring state machine: starting -> ready -> measuring -> result -> ready, with
// continuous mode, sleep, camera loss and power-off, driven by edges, samples and ticks.
#pragma once

#include <deque>
#include <optional>
#include <string>
#include <string_view>

#include "app/appliance/ports.h"
#include "app/appliance/settings.h"
#include "app/ranging/model.h"
#include "base/core/button_event.h"
#include "ui/gestures.h"

namespace rangefinder::appliance {

enum class State {
    Starting,   // splash, cameras starting
    Ready,      // aiming: pairs stream into the ring
    Measuring,  // a press is waiting for pairs
    Showing,    // a result or a message is on the screen
    Continuous, // a reading every refresh, smoothed over a window
    Lost,       // a camera is gone; the drivers are reopening it
    Asleep,     // cameras stopped after the idle time
    Waking,     // a press restarted the cameras and waits for pairs
    PoweringOff,
};

std::string_view toString(State state);

class Appliance {
public:
    Appliance(ApplianceSettings settings, const ranging::DistanceModel& model, Ports ports);

    void start();
    void onEdge(const core::ButtonEvent& event);
    void onSample(Sample sample);
    void onCameraLost(core::Side side, std::string_view why);
    void onCameraBack(core::Side side);
    // Runs what is due at the clock's now: splash end, measuring timeout, the very-long
    // press, idle sleep.
    void tick();
    // When tick() next has work; the event loop arms a timer for it.
    std::optional<core::Time> nextDeadline() const;

    State state() const { return state_; }
    bool continuous() const { return continuous_; }
    const ui::Lines& screen() const { return shown_; }
    const ApplianceSettings& settings() const { return settings_; }

private:
    struct Job {
        core::Time pressedAt{0};
        core::Time deadline{0};
        core::Time acceptAfter{0}; // samples newer than this count
        std::vector<Sample> taken;
    };

    core::Time now() const { return ports_.clock(); }
    void show(const ui::Lines& lines);
    void setState(State s, const std::string& status);
    void enterReady();
    void trigger(core::Time at);
    void startJob(core::Time pressedAt, std::vector<Sample> already, core::Time acceptAfter,
                  core::Time deadline);
    void finishJob();
    // A reading from `samples`: measured, then published (stored unless live, shown, logged).
    void complete(std::vector<Sample> samples, core::Time pressedAt, ReadingKind kind);
    Completed measure(std::vector<Sample> samples, core::Time pressedAt, ReadingKind kind) const;
    void publish(Completed done);
    ui::Lines screenFor(const Completed& done, const Saved& saved) const;
    void showLive();
    void showLost();
    void toggleContinuous(bool wasContinuous);
    void powerOff();
    bool anyLost() const { return lost_[0] || lost_[1]; }
    std::vector<Sample> lastSamples(std::size_t n) const;

    ApplianceSettings settings_;
    const ranging::DistanceModel& model_;
    Ports ports_;
    ui::GestureRecognizer gestures_;

    State state_ = State::Starting;
    bool continuous_ = false;
    bool continuousBeforePress_ = false;
    bool lost_[2] = {false, false};
    core::Time startedAt_{0};
    core::Time lastActivity_{0};
    core::Time lastLiveShow_{0};
    std::optional<Job> job_;
    std::deque<Sample> ring_;
    ui::Lines shown_;
};

} // namespace rangefinder::appliance
