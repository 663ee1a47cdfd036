// SPDX-License-Identifier: Apache-2.0
// The appliance state machine.
#include "app/appliance/appliance.h"

#include <algorithm>
#include <utility>

#include "app/ranging/status.h"
#include "app/version/version.h"

namespace rangefinder::appliance {
namespace {

ui::Message messageFor(ranging::Status status) {
    switch (status) {
    case ranging::Status::TargetCutOff:
        return ui::Message::TargetCutOff;
    case ranging::Status::NotRound:
        return ui::Message::NotRound;
    case ranging::Status::CameraMissing:
        return ui::Message::CamerasLost;
    default:
        return ui::Message::NoTarget;
    }
}

} // namespace

std::string_view toString(State state) {
    switch (state) {
    case State::Starting:
        return "starting";
    case State::Ready:
        return "ready";
    case State::Measuring:
        return "measuring";
    case State::Showing:
        return "showing";
    case State::Continuous:
        return "continuous";
    case State::Lost:
        return "lost";
    case State::Asleep:
        return "asleep";
    case State::Waking:
        return "waking";
    case State::PoweringOff:
        return "powering_off";
    }
    return "unknown";
}

Appliance::Appliance(ApplianceSettings settings, const ranging::DistanceModel& model, Ports ports)
    : settings_(settings), model_(model), ports_(std::move(ports)), gestures_(settings.gestures) {}

void Appliance::show(const ui::Lines& lines) {
    shown_ = lines;
    ports_.screen.show(lines);
}

void Appliance::setState(State s, const std::string& status) {
    state_ = s;
    ports_.observer.status(status);
}

void Appliance::start() {
    startedAt_ = lastActivity_ = now();
    show(ui::splash(settings_.layout, version()));
    setState(State::Starting, "Starting");
    ports_.cameras.start();
}

void Appliance::enterReady() {
    if (anyLost()) {
        showLost();
        return;
    }
    show(ui::ready(settings_.layout, continuous_));
    setState(continuous_ ? State::Continuous : State::Ready, continuous_ ? "Continuous" : "Ready");
}

void Appliance::showLost() {
    const ui::Message m = lost_[0] && lost_[1] ? ui::Message::CamerasLost
                          : lost_[0]           ? ui::Message::LeftCameraLost
                                               : ui::Message::RightCameraLost;
    show(ui::message(settings_.layout, m));
    // The message's first row, unabbreviated; ui::message pads it to the width.
    std::string status = ui::message(ui::Layout{40, 1}, m)[0];
    status.erase(status.find_last_not_of(' ') + 1);
    setState(State::Lost, status);
}

void Appliance::onEdge(const core::ButtonEvent& event) {
    if (state_ == State::PoweringOff)
        return;
    lastActivity_ = event.time;
    if (event.edge == core::Edge::Pressed) {
        continuousBeforePress_ = continuous_;
        gestures_.pressed(event.time);
        trigger(event.time);
        return;
    }
    switch (gestures_.released(event.time).value_or(ui::Gesture::Short)) {
    case ui::Gesture::Short:
        break; // the reading was taken on the press edge
    case ui::Gesture::Long:
        toggleContinuous(continuousBeforePress_);
        break;
    case ui::Gesture::VeryLong:
        powerOff();
        break;
    }
}

void Appliance::trigger(core::Time at) {
    switch (state_) {
    case State::PoweringOff:
        return;
    case State::Asleep:
        ports_.cameras.start();
        show(ui::message(settings_.layout, ui::Message::Waking));
        setState(State::Waking, "Waking cameras");
        startJob(at, {}, at, at + 2 * settings_.measureTimeout);
        return;
    case State::Lost:
        showLost(); // nothing to measure with; say it again
        return;
    case State::Continuous: {
        // A press freezes the live reading and stores it.
        continuous_ = false;
        complete(lastSamples(settings_.continuousWindow), at, ReadingKind::Freeze);
        return;
    }
    default:
        break;
    }
    if (settings_.capture == Capture::AfterPress) {
        startJob(at, {}, at, at + settings_.measureTimeout);
        return;
    }
    // Zero shutter lag: the pairs seen while aiming, up to the press.
    std::vector<Sample> recent;
    for (const Sample& s : ring_)
        if (s.time <= at && s.time >= at - settings_.ringMaxAge)
            recent.push_back(s);
    if (recent.size() > settings_.pairsPerReading)
        recent.erase(recent.begin(),
                     recent.end() - static_cast<std::ptrdiff_t>(settings_.pairsPerReading));
    if (recent.size() == settings_.pairsPerReading) {
        complete(std::move(recent), at, ReadingKind::Press);
        return;
    }
    const core::Time after = recent.empty() ? at : recent.back().time;
    startJob(at, std::move(recent), after, at + settings_.measureTimeout);
}

void Appliance::startJob(core::Time pressedAt, std::vector<Sample> already, core::Time acceptAfter,
                         core::Time deadline) {
    job_ = Job{pressedAt, deadline, acceptAfter, std::move(already)};
    if (state_ != State::Waking) {
        show(ui::measuring(settings_.layout, int(job_->taken.size()),
                           int(settings_.pairsPerReading)));
        setState(State::Measuring, "Measuring");
    }
}

void Appliance::finishJob() {
    Job job = std::move(*job_);
    job_.reset();
    if (job.taken.empty()) {
        show(ui::message(settings_.layout, ui::Message::NoFrames));
        setState(State::Showing, "No frames");
        return;
    }
    complete(std::move(job.taken), job.pressedAt, ReadingKind::Press);
}

std::vector<Sample> Appliance::lastSamples(std::size_t n) const {
    const std::size_t k = std::min(n, ring_.size());
    return {ring_.end() - static_cast<std::ptrdiff_t>(k), ring_.end()};
}

void Appliance::complete(std::vector<Sample> samples, core::Time pressedAt, ReadingKind kind) {
    publish(measure(std::move(samples), pressedAt, kind));
}

Completed Appliance::measure(std::vector<Sample> samples, core::Time pressedAt,
                             ReadingKind kind) const {
    Completed done;
    std::vector<ranging::PairReading> pairs;
    pairs.reserve(samples.size());
    for (const Sample& s : samples)
        pairs.push_back(s.pair);
    done.reading = ranging::combine(pairs, model_);
    done.samples = std::move(samples);
    done.pressedAt = pressedAt;
    done.resultAt = now();
    done.kind = kind;
    done.method = std::string(model_.name());
    return done;
}

void Appliance::publish(Completed done) {
    if (done.kind == ReadingKind::Live) {
        show(screenFor(done, tl::unexpected(SaveError{})));
        return;
    }
    // Committed before the screen says "saved"; the store keeps what it could not save and
    // retries it.
    const Saved saved = ports_.store.save(done);
    show(screenFor(done, saved));
    done.shownAt = now();
    if (settings_.record && ports_.recorder)
        (void)ports_.recorder->record(done); // it logs where the frames went, or why not
    ports_.observer.reading(done, saved);
    setState(State::Showing, std::string("Showing ") + std::string(toString(done.reading.status)));
}

ui::Lines Appliance::screenFor(const Completed& done, const Saved& saved) const {
    const ranging::Reading& r = done.reading;
    auto side = [](const ranging::Summary& s) {
        return s.n > 0 ? std::optional<double>(s.mean) : std::nullopt;
    };
    if (r.status == ranging::Status::Inconsistent)
        return ui::disagree(settings_.layout, settings_.units, side(r.leftCm), side(r.rightCm));
    if (r.status == ranging::Status::TooTilted && r.tiltDeg.n > 0)
        return ui::tooTilted(settings_.layout, r.tiltDeg.mean);
    if (!r.distanceCm)
        return ui::message(settings_.layout, messageFor(r.status));
    const bool stored = done.kind != ReadingKind::Live;
    ui::ResultView v;
    v.distanceCm = *r.distanceCm;
    v.uncertainty = settings_.uncertainty;
    v.plusMinusCm = settings_.uncertainty == ui::Uncertainty::ThreeSigma ? r.distance.threeSigma
                                                                         : r.distance.standardError;
    v.pairs = int(r.measured);
    const ranging::DistanceRange span = model_.span();
    v.spanMinCm = span.minCm;
    v.spanMaxCm = span.maxCm;
    v.range = span.contains(*r.distanceCm) ? ui::ResultView::Range::Inside
              : *r.distanceCm < span.minCm ? ui::ResultView::Range::TooNear
                                           : ui::ResultView::Range::TooFar;
    v.saved = saved ? ui::ResultView::Saved::Yes : ui::ResultView::Saved::No;
    if (saved)
        v.id = *saved;
    else if (stored)
        v.note = saved.error().kind == SaveFailure::DiskFull ? "disk full" : "not saved";
    v.continuous = !stored;
    v.leftArea = r.leftArea.mean;
    v.rightArea = r.rightArea.mean;
    return ui::result(settings_.layout, settings_.units, v);
}

void Appliance::showLive() {
    complete(lastSamples(settings_.continuousWindow), now(), ReadingKind::Live);
}

void Appliance::toggleContinuous(bool wasContinuous) {
    continuous_ = !wasContinuous;
    job_.reset();
    if (continuous_) {
        setState(State::Continuous, "Continuous");
        lastLiveShow_ = core::Time{0};
        showLive();
    } else if (state_ == State::Continuous) {
        enterReady();
    }
    // Leaving continuous with a press: the frozen reading stays on the screen.
}

void Appliance::powerOff() {
    show(ui::message(settings_.layout, ui::Message::PoweringOff));
    setState(State::PoweringOff, "Powering off");
    job_.reset();
    ports_.cameras.stop();
    ports_.power.powerOff();
}

void Appliance::onSample(Sample sample) {
    if (state_ == State::PoweringOff || state_ == State::Asleep)
        return;
    if (anyLost()) { // a pair means both cameras deliver again
        lost_[0] = lost_[1] = false;
        if (state_ == State::Lost)
            enterReady();
    }
    ring_.push_back(sample);
    const std::size_t capacity =
        std::max(settings_.pairsPerReading, settings_.continuousWindow) + 32;
    while (ring_.size() > capacity)
        ring_.pop_front();

    if (job_) {
        if (sample.time > job_->acceptAfter) {
            job_->taken.push_back(std::move(sample));
            if (job_->taken.size() >= settings_.pairsPerReading) {
                finishJob();
                return;
            }
            if (state_ == State::Measuring)
                show(ui::measuring(settings_.layout, int(job_->taken.size()),
                                   int(settings_.pairsPerReading)));
        }
        return;
    }
    if (state_ == State::Starting && now() - startedAt_ >= settings_.splashTime)
        enterReady();
    if (state_ == State::Continuous && now() - lastLiveShow_ >= settings_.continuousRefresh) {
        lastLiveShow_ = now();
        showLive();
    }
}

void Appliance::onCameraLost(core::Side side, std::string_view) {
    const int i = side == core::Side::Left ? 0 : 1;
    if (lost_[i] || state_ == State::PoweringOff)
        return;
    lost_[i] = true;
    job_.reset();
    if (state_ == State::Asleep)
        return;
    showLost();
}

void Appliance::onCameraBack(core::Side side) {
    const int i = side == core::Side::Left ? 0 : 1;
    if (!lost_[i])
        return;
    lost_[i] = false;
    if (state_ == State::Lost && !anyLost())
        enterReady();
}

void Appliance::tick() {
    const core::Time t = now();
    if (gestures_.tick(t) == ui::Gesture::VeryLong) {
        powerOff();
        return;
    }
    if (state_ == State::PoweringOff)
        return;
    if (state_ == State::Starting && t - startedAt_ >= settings_.splashTime)
        enterReady();
    if (job_ && t >= job_->deadline)
        finishJob();
    const bool idle = state_ == State::Ready || state_ == State::Showing;
    if (idle && settings_.idleTimeout.count() > 0 && !gestures_.held() &&
        t - lastActivity_ >= settings_.idleTimeout) {
        ports_.cameras.stop();
        ring_.clear();
        show(ui::asleep(settings_.layout));
        setState(State::Asleep, "Asleep");
    }
}

std::optional<core::Time> Appliance::nextDeadline() const {
    std::optional<core::Time> next;
    auto consider = [&](core::Time t) { next = next ? std::min(*next, t) : t; };
    if (auto d = gestures_.deadline())
        consider(*d);
    if (state_ == State::PoweringOff)
        return next;
    if (state_ == State::Starting)
        consider(startedAt_ + settings_.splashTime);
    if (job_)
        consider(job_->deadline);
    if ((state_ == State::Ready || state_ == State::Showing) && settings_.idleTimeout.count() > 0)
        consider(lastActivity_ + settings_.idleTimeout);
    return next;
}

} // namespace rangefinder::appliance
