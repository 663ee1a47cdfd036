// SPDX-License-Identifier: Apache-2.0
// The daemon's wiring and its event loop.
#include "app/daemon/daemon.h"

#include <cstdlib>
#include <iostream>
#include <optional>

#include <unistd.h>

#include "app/appliance/appliance.h"
#include "app/config/config.h"
#include "app/config/profile.h"
#include "app/daemon/camera_worker.h"
#include "app/daemon/devices.h"
#include "app/daemon/event_loop.h"
#include "app/daemon/history_store.h"
#include "app/daemon/lcd_screen.h"
#include "app/daemon/recorder.h"
#include "app/daemon/service.h"
#include "app/daemon/telemetry_part.h"
#include "app/log/log.h"
#include "app/version/version.h"
#include "ui/glyphs.h"

namespace rangefinder::daemon {
namespace {

using namespace std::chrono_literals;

constexpr int kBadConfig = 78;

class NullScreen final : public appliance::Screen {
public:
    void show(const ui::Lines&) override {}
};

// In the demo, a very long press ends the program instead of powering the desktop off.
class DemoPower final : public appliance::Power {
public:
    explicit DemoPower(EventLoop& loop) : loop_(loop) {}
    void powerOff() override {
        log::get("Appliance")->warn("very long press: the device would power off now");
        loop_.exit(0);
    }

private:
    EventLoop& loop_;
};

class Observer final : public appliance::Observer {
public:
    Observer(ServiceManager& service, bool journal) : service_(service), journal_(journal) {
        if (const char* fd = std::getenv("RANGEFINDER_COMMITTED_FD"); fd && *fd)
            committedFd_ = std::atoi(fd);
    }
    void reading(const appliance::Completed& r,
                 const tl::expected<std::int64_t, appliance::SaveError>& saved) override {
        if (saved && committedFd_ >= 0) {
            const std::string line = std::to_string(*saved) + "\n";
            [[maybe_unused]] const ssize_t n = ::write(committedFd_, line.data(), line.size());
        }
        if (saved && telemetry)
            telemetry->committed();
        logReading(r, saved, journal_);
    }
    void status(const std::string& text) override { service_.status(text); }
    TelemetryPart* telemetry = nullptr; // when [mqtt] is on

private:
    ServiceManager& service_;
    bool journal_;
    int committedFd_ = -1;
};

std::chrono::nanoseconds steadyNow() {
    return std::chrono::steady_clock::now().time_since_epoch();
}

tl::expected<config::Config, std::string> loadSettings(const DaemonOptions& o) {
    if (!o.config.empty())
        return config::load(o.config);
    std::error_code ec;
    if (o.demo.empty() && std::filesystem::exists(config::kDefaultPath, ec))
        return config::load(config::kDefaultPath);
    return config::Config{};
}

// The screen as a person would read it, glyphs as their UTF-8 fallbacks.
void printScreen(const ui::Lines& lines) {
    for (const std::string& line : lines) {
        std::string text;
        for (const char c : line) {
            std::string cell(1, c);
            for (const ui::Glyph& g : ui::glyphs())
                if (g.code == c)
                    cell = std::string(g.fallback);
            text += cell;
        }
        std::cout << "|" << text << "|\n";
    }
    std::cout.flush();
}

std::filesystem::path makeTempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "rangefinderd-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
        return std::filesystem::temp_directory_path();
    return pattern;
}

} // namespace

int runDaemon(const DaemonOptions& options) {
    const bool journal = stderrIsJournal();
    auto settings = loadSettings(options);
    if (!settings) {
        std::cerr << "rangefinderd: " << settings.error() << "\n";
        return kBadConfig;
    }
    config::Config& cfg = *settings;
    const bool demo = !options.demo.empty();
    std::filesystem::path stateDir = options.stateDir;
    if (demo) {
        cfg.cameras.source = config::CameraSource::Replay;
        cfg.cameras.dataset = options.demo.string();
        cfg.lcd.driver = config::DisplayDriver::Terminal;
        cfg.button.gpio = false;
        cfg.button.keyboard = true;
        if (stateDir.empty())
            stateDir = makeTempDir();
    }
    if (!stateDir.empty()) {
        std::filesystem::create_directories(stateDir);
        if (cfg.history.path.empty())
            cfg.history.path = (stateDir / "history.db").string();
        if (cfg.record.dir.empty())
            cfg.record.dir = (stateDir / "recordings").string();
        if (cfg.button.socketPath.empty())
            cfg.button.socketPath = (stateDir / "control.sock").string();
    }
    const char* envLevels = std::getenv(log::kLevelEnv);
    std::string levels = envLevels && *envLevels ? envLevels : cfg.log.levels;
    if (!log::validLevels(levels)) {
        std::cerr << "rangefinderd: " << log::kLevelEnv << "=" << levels
                  << " is not a level spec like \"info\" or \"warn,Camera=debug\"\n";
        levels = cfg.log.levels;
    }
    log::configure(journal ? log::Sink::Journal : log::Sink::Stderr, levels);
    auto logger = log::get("Appliance");
    logger->info("rangefinderd {} starting ({})", version(),
                 cfg.source.empty() ? std::string("default settings") : cfg.source.string());

    EventLoop loop;
    if (auto r = loop.exitOnSignals(0); !r) { // before any thread starts
        logger->critical("{}", r.error());
        return 1;
    }
    ServiceManager service;
    Observer observer(service, journal);

    // The thesis' cubic, or the calibration profile the settings name ([ranging] profile).
    auto model = config::makeModel(cfg);
    if (!model) {
        logger->critical("{}", model.error());
        return kBadConfig;
    }
    auto stereo = makeStereo(cfg);
    if (!stereo) {
        logger->critical("cameras: {}", stereo.error());
        return kBadConfig;
    }
    WorkerSettings workerSettings;
    workerSettings.vision = cfg.vision;
    workerSettings.keepFrames = cfg.appliance.record;
    CameraWorker worker(std::move(*stereo), **model, workerSettings);

    std::unique_ptr<drivers::CharDisplay> display = makeDisplay(cfg);
    std::optional<LcdScreen> lcd;
    NullScreen noScreen;
    if (display) {
        lcd.emplace(*display);
        lcd->open();
    }

    HistoryStore store(config::effective(cfg));
    (void)store.open(historyPath(cfg));
    auto telemetry = TelemetryPart::create(cfg, historyPath(cfg));
    if (!telemetry) {
        logger->critical("{}", telemetry.error());
        return kBadConfig;
    }
    observer.telemetry = telemetry->get();
    MarkedScreen screen(lcd ? static_cast<appliance::Screen&>(*lcd)
                            : static_cast<appliance::Screen&>(noScreen));
    if (*telemetry)
        (void)(*telemetry)->watch(loop, [&screen](bool unsent) { screen.setUnsent(unsent); });
    DatasetRecorder recorder(recordDir(cfg));

    LogindPower logind;
    DemoPower demoPower(loop);

    std::vector<std::unique_ptr<drivers::Button>> buttons = makeButtons(cfg);
    if (auto r = worker.run(); !r) {
        logger->critical("capture thread: {}", r.error());
        return 1;
    }

    appliance::Appliance app(cfg.appliance, **model,
                             appliance::Ports{steadyNow, worker,
                                              screen, store, cfg.appliance.record ? &recorder : nullptr,
                                              demo ? static_cast<appliance::Power&>(demoPower)
                                                   : static_cast<appliance::Power&>(logind),
                                              observer});

    std::function<void()> schedule = [&] {
        if (auto at = app.nextDeadline())
            loop.at("appliance", *at, [&] {
                app.tick();
                schedule();
            });
        else
            loop.cancel("appliance");
    };

    (void)loop.watch(worker.fd(), [&] {
        for (CameraEvent& e : worker.drain()) {
            if (auto* s = std::get_if<appliance::Sample>(&e))
                app.onSample(std::move(*s));
            else if (auto* lost = std::get_if<CameraLost>(&e))
                app.onCameraLost(lost->side, lost->why);
            else if (auto* back = std::get_if<CameraBack>(&e))
                app.onCameraBack(back->side);
        }
        schedule();
    });

    for (auto& button : buttons) {
        auto blog = log::get("Button");
        if (auto r = button->open(); !r) {
            blog->error("{}: {}", button->name(), r.error());
            continue;
        }
        blog->info("trigger: {}", button->name());
        drivers::Button* b = button.get();
        (void)loop.watch(b->fd(), [&app, &schedule, b, blog] {
            auto events = b->read();
            if (!events) {
                blog->warn("{}: {}", b->name(), events.error());
                return;
            }
            for (const drivers::ButtonEvent& ev : *events)
                app.onEdge(ev);
            schedule();
        });
    }

    // Keep-alives only while the capture thread goes round its loop.
    const auto stall = std::chrono::seconds(cfg.service.stallS);
    std::function<void()> watchdog;
    if (auto every = service.keepAliveInterval()) {
        watchdog = [&, every] {
            const auto age = steadyNow() - worker.heartbeat();
            if (age < stall)
                service.keepAlive();
            else
                log::get("Camera")->error(
                    "capture thread silent for {} ms: withholding the watchdog keep-alive",
                    std::chrono::duration_cast<std::chrono::milliseconds>(age).count());
            loop.at("watchdog", monotonicNow() + *every, watchdog);
        };
        loop.at("watchdog", monotonicNow() + *every, watchdog);
    }
    std::function<void()> housekeeping = [&] {
        if (lcd)
            lcd->retry();
        loop.at("housekeeping", monotonicNow() + 1s, housekeeping);
    };
    loop.at("housekeeping", monotonicNow() + 1s, housekeeping);
    std::function<void()> retrySaves = [&] {
        store.retry();
        loop.at("history", monotonicNow() + cfg.history.retry, retrySaves);
    };
    loop.at("history", monotonicNow() + cfg.history.retry, retrySaves);

    // The demo's single press, once a reading can be taken from the ring.
    const bool pressOnce = options.pressOnce || (demo && !isatty(STDIN_FILENO));
    int result = 0;
    std::function<void()> demoStep;
    std::optional<Time> readySince;
    bool pressed = false;
    if (pressOnce) {
        result = 1;
        const auto aimed = std::chrono::duration_cast<Time>(std::chrono::duration<double>(
            double(cfg.appliance.pairsPerReading) / (cfg.cameras.fps > 0 ? cfg.cameras.fps : 30)));
        const auto giveUp = monotonicNow() + 30s;
        demoStep = [&, aimed, giveUp] {
            const Time now = monotonicNow();
            if (!pressed && app.state() == appliance::State::Ready) {
                readySince = readySince.value_or(now);
                if (now - *readySince >= aimed + 200ms) { // the ring holds a reading's pairs
                    const auto t = steadyNow();
                    app.onEdge({drivers::Edge::Pressed, t});
                    app.onEdge({drivers::Edge::Released, t + 100ms});
                    schedule();
                    pressed = true;
                }
            } else if (pressed && app.state() == appliance::State::Showing) {
                if (cfg.lcd.driver != config::DisplayDriver::Terminal) // it printed it already
                    printScreen(app.screen());
                result = 0;
                loop.exit(0);
                return;
            }
            if (now > giveUp) {
                logger->error("no reading within 30 s (state {})", toString(app.state()));
                loop.exit(1);
                return;
            }
            loop.at("demo", now + 50ms, demoStep);
        };
        loop.at("demo", monotonicNow() + 50ms, demoStep);
    }

    std::function<void()> soak;
    if (options.soakMs > 0) {
        const auto every = std::chrono::milliseconds(options.soakMs);
        soak = [&, every] {
            if (app.state() == appliance::State::Ready ||
                app.state() == appliance::State::Showing) {
                const auto t = steadyNow();
                app.onEdge({drivers::Edge::Pressed, t});
                app.onEdge({drivers::Edge::Released, t + 50ms});
                schedule();
            }
            loop.at("soak", monotonicNow() + every, soak);
        };
        loop.at("soak", monotonicNow() + every, soak);
    }

    app.start();
    schedule();
    service.ready("Starting");
    const int code = loop.run();
    service.stopping();
    logger->info("rangefinderd stopping");
    if (*telemetry)
        (*telemetry)->stop();
    worker.stop();
    return pressOnce ? (code != 0 ? code : result) : code;
}

} // namespace rangefinder::daemon
