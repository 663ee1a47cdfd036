// SPDX-License-Identifier: Apache-2.0
// The daemon's parts, how they are made and wired to the event loop.
#include "app/daemon/daemon.h"

#include <cstdlib>
#include <iostream>

#include <unistd.h>

#include "app/config/profile.h"
#include "app/daemon/scripted_press.h"
#include "app/devices/devices.h"
#include "app/version/version.h"
#include "base/log/log.h"

namespace rangefinder::daemon {
namespace {

using namespace std::chrono_literals;

// In the demo, a very long press ends the program instead of powering the desktop off.
class DemoPower final : public appliance::Power {
public:
    explicit DemoPower(EventLoop& loop) : loop_(loop) {}
    void powerOff() override {
        log::get(log::Category::Appliance)->warn("very long press: the device would power off now");
        loop_.exit(0);
    }

private:
    EventLoop& loop_;
};

std::string settingsName(const config::Config& c) {
    return c.source.empty() ? std::string("default settings") : c.source.string();
}

} // namespace

ReadingReporter::ReadingReporter(ServiceManager& service, bool journal)
    : service_(service), journal_(journal) {
    // NOLINTNEXTLINE(concurrency-mt-unsafe): a start-up read; the one setenv (libcamera) runs once
    if (const char* fd = std::getenv("RANGEFINDER_COMMITTED_FD"); fd && *fd)
        committedFd_ = std::atoi(fd);
}

void ReadingReporter::reading(const appliance::Completed& r, const appliance::Saved& saved) {
    if (saved && committedFd_ >= 0) {
        const std::string line = std::to_string(*saved) + "\n";
        [[maybe_unused]] const ssize_t n = ::write(committedFd_, line.data(), line.size());
    }
    if (saved && telemetry)
        telemetry->committed();
    logReading(r, saved, journal_);
}

Daemon::Daemon(config::Config settings, bool demo)
    : settings_(std::move(settings)), demo_(demo), reporter_(service_, stderrIsJournal()),
      store_(config::effective(settings_)), recorder_(devices::recordDir(settings_)) {}

Daemon::~Daemon() {
    if (worker_)
        worker_->stop();
}

tl::expected<std::unique_ptr<Daemon>, int> Daemon::create(config::Config settings, bool demo) {
    std::unique_ptr<Daemon> d(new Daemon(std::move(settings), demo));
    if (auto r = d->loop_.exitOnSignals(0); !r) { // before any thread starts
        log::get(log::Category::Appliance)->critical("{}", r.error());
        return tl::unexpected(kFailed);
    }
    return d->makeModel()
        .and_then([&] { return d->makeCameras(); })
        .and_then([&] { return d->makeTelemetry(); })
        .map([&] {
            d->makeOutputs();
            return std::move(d);
        });
}

// The thesis' cubic, or the calibration profile the settings name ([ranging] profile).
tl::expected<void, int> Daemon::makeModel() {
    auto model = config::makeModel(settings_);
    if (!model) {
        log::get(log::Category::Appliance)->critical("{}", model.error());
        return tl::unexpected(kBadSettings);
    }
    model_ = std::move(*model);
    log::get(log::Category::Ranging)
        ->info("model {}, calibrated {}-{} cm", model_->name(), model_->span().minCm,
               model_->span().maxCm);
    return {};
}

// The MQTT publisher when [mqtt] is on; a password file or device id it cannot use is a bad
// setting.
tl::expected<void, int> Daemon::makeTelemetry() {
    auto telemetry = TelemetryPart::create(settings_, devices::historyPath(settings_));
    if (!telemetry) {
        log::get(log::Category::Telemetry)->critical("{}", telemetry.error());
        return tl::unexpected(kBadSettings);
    }
    telemetry_ = std::move(*telemetry);
    reporter_.telemetry = telemetry_.get();
    return {};
}

tl::expected<void, int> Daemon::makeCameras() {
    auto stereo = devices::makeStereo(settings_);
    if (!stereo) {
        log::get(log::Category::Appliance)->critical("cameras: {}", stereo.error());
        return tl::unexpected(kBadSettings);
    }
    const auto format = devices::frameFormat(settings_.cameras);
    const core::Time began = core::monotonicNow();
    redTable_ = vision::RedTable::shared(format, settings_.vision.red);
    log::get(log::Category::Camera)
        ->info("red table for {} frames made in {} ms",
               format == core::PixelFormat::Yuyv ? "YUYV" : "BGR",
               std::chrono::duration_cast<std::chrono::milliseconds>(core::monotonicNow() - began)
                   .count());
    WorkerSettings worker;
    worker.vision = settings_.vision;
    worker.keepFrames = settings_.appliance.record;
    worker_ = std::make_unique<CameraWorker>(std::move(*stereo), *model_, worker);
    return {};
}

// The display, the history, the power-off, the triggers and the appliance over them; what
// fails here is logged and retried or left out, never fatal.
void Daemon::makeOutputs() {
    display_ = devices::makeDisplay(settings_);
    if (display_) {
        lcd_.emplace(*display_);
        lcd_->open(); // a failure is logged and retried
    }
    (void)store_.open(devices::historyPath(settings_)); // without it, readings say why
    if (demo_)
        demoPower_ = std::make_unique<DemoPower>(loop_);
    buttons_ = devices::makeButtons(settings_);
    app_.emplace(settings_.appliance, *model_,
                 appliance::Ports{core::monotonicNow, *worker_, marked_.emplace(screen()), store_,
                                  settings_.appliance.record ? &recorder_ : nullptr, power(),
                                  reporter_});
}

appliance::Screen& Daemon::screen() {
    return lcd_ ? static_cast<appliance::Screen&>(*lcd_) : noScreen_;
}

appliance::Power& Daemon::power() {
    return demoPower_ ? *demoPower_ : static_cast<appliance::Power&>(logind_);
}

int Daemon::run() {
    if (auto r = start(); !r) {
        log::get(log::Category::Appliance)->critical("{}", r.error());
        return kFailed;
    }
    app_->start();
    schedule();
    service_.ready("Starting");
    const int code = loop_.run();
    service_.stopping();
    log::get(log::Category::Appliance)->info("rangefinderd stopping");
    if (telemetry_)
        telemetry_->stop();
    worker_->stop();
    if (const std::size_t lost = store_.lastSave(); lost > 0)
        logLostReadings(lost, stderrIsJournal());
    return code;
}

tl::expected<void, std::string> Daemon::start() {
    if (auto r = worker_->run(); !r)
        return tl::unexpected("capture thread: " + r.error());
    return watchCameras()
        .and_then([&] { return watchButtons(); })
        .and_then([&] { return watchTelemetry(); })
        .and_then([&] { return armTimers(); });
}

tl::expected<void, std::string> Daemon::watchCameras() {
    // Without this watch the daemon would say READY and never see a frame.
    return loop_.watch(worker_->fd(), [this] { onCameraEvents(); })
        .map_error([](const std::string& e) { return "watching the capture thread: " + e; });
}

void Daemon::onCameraEvents() {
    for (CameraEvent& e : worker_->drain()) {
        if (auto* s = std::get_if<appliance::Sample>(&e))
            app_->onSample(std::move(*s));
        else if (auto* lost = std::get_if<CameraLost>(&e))
            app_->onCameraLost(lost->side, lost->why);
        else if (auto* back = std::get_if<CameraBack>(&e))
            app_->onCameraBack(back->side);
    }
    schedule();
}

// The publisher's "not yet sent" on the LCD.
tl::expected<void, std::string> Daemon::watchTelemetry() {
    if (!telemetry_)
        return {};
    return telemetry_->watch(loop_, [this](bool unsent) { marked_->setUnsent(unsent); });
}

// A trigger that does not open is logged and left out; one that opened is watched.
tl::expected<void, std::string> Daemon::watchButtons() {
    auto logger = log::get(log::Category::Button);
    for (auto& button : buttons_) {
        if (auto r = button->open(); !r) {
            logger->error("{}: {}", button->name(), r.error().message);
            continue;
        }
        logger->info("trigger: {}", button->name());
        drivers::Button* b = button.get();
        auto watched = loop_.watch(b->fd(), [this, b, logger] {
            auto events = b->read();
            if (!events) {
                logger->warn("{}: {}", b->name(), events.error().message);
                return;
            }
            for (const core::ButtonEvent& ev : *events)
                app_->onEdge(ev);
            schedule();
        });
        if (!watched)
            return tl::unexpected("watching " + b->name() + ": " + watched.error());
    }
    return {};
}

tl::expected<void, std::string> Daemon::armTimers() {
    tl::expected<void, std::string> armed;
    if (auto every = service_.keepAliveInterval())
        armed = loop_.every("watchdog", *every, [this] { keepAlive(); });
    return armed
        .and_then([&] {
            return loop_.every("housekeeping", 1s, [this] {
                if (lcd_)
                    lcd_->retry();
            });
        })
        .and_then([&] {
            return loop_.every("history", settings_.history.retry, [this] { store_.retry(); });
        });
}

// Keep-alives only while the capture thread goes round its loop.
void Daemon::keepAlive() {
    const core::Time age = core::monotonicNow() - worker_->heartbeat();
    if (age < std::chrono::seconds(settings_.service.stallS))
        service_.keepAlive();
    else
        log::get(log::Category::Camera)
            ->error("capture thread silent for {} ms: withholding the watchdog keep-alive",
                    std::chrono::duration_cast<std::chrono::milliseconds>(age).count());
}

void Daemon::schedule() {
    const auto next = app_->nextDeadline();
    if (!next) {
        loop_.cancel("appliance");
        return;
    }
    if (auto r = loop_.at("appliance", *next,
                          [this] {
                              app_->tick();
                              schedule();
                          });
        !r) {
        log::get(log::Category::Appliance)->critical("appliance timer: {}", r.error());
        loop_.exit(kFailed);
    }
}

void Daemon::press(core::Time hold) {
    const core::Time t = core::monotonicNow();
    app_->onEdge({core::Edge::Pressed, t});
    app_->onEdge({core::Edge::Released, t + hold});
    schedule();
}

int runDaemon(const DaemonOptions& options) {
    auto settings = daemonSettings(options);
    if (!settings) {
        std::cerr << "rangefinderd: " << settings.error() << "\n";
        return kBadSettings;
    }
    configureLog(*settings);
    log::get(log::Category::Appliance)
        ->info("rangefinderd {} starting ({})", version(), settingsName(*settings));
    const bool demo = !options.demo.empty();
    auto daemon = Daemon::create(std::move(*settings), demo);
    if (!daemon)
        return daemon.error();
    std::optional<PressOnce> once;
    std::optional<Soak> soak;
    tl::expected<void, std::string> scripted;
    if (options.pressOnce || (demo && !isatty(STDIN_FILENO)))
        scripted = once.emplace(**daemon).start();
    if (scripted && options.soakMs > 0)
        scripted = soak.emplace(**daemon, std::chrono::milliseconds(options.soakMs)).start();
    if (!scripted) {
        log::get(log::Category::Appliance)->critical("scripted presses: {}", scripted.error());
        return kFailed;
    }
    const int code = (*daemon)->run();
    return once && code == 0 ? once->result() : code;
}

} // namespace rangefinder::daemon
