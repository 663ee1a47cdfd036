// SPDX-License-Identifier: Apache-2.0
// rangefinderd: a Daemon whose members are its parts (settings, devices, capture thread,
// appliance, history, systemd glue), wired to one event loop.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "app/appliance/appliance.h"
#include "app/config/config.h"
#include "app/daemon/camera_worker.h"
#include "app/daemon/daemon_settings.h"
#include "app/daemon/event_loop.h"
#include "app/daemon/history_store.h"
#include "app/daemon/lcd_screen.h"
#include "app/daemon/recorder.h"
#include "app/daemon/service.h"
#include "app/daemon/telemetry_part.h"
#include "app/vision/red_table.h"
#include "drivers/gpio/button.h"
#include "drivers/lcd/char_display.h"

namespace rangefinder::daemon {

inline constexpr int kBadSettings = 78; // systemd does not restart on it
inline constexpr int kFailed = 1;

// The journal entry of each reading, the committed-id line for the kill -9 tests and the
// STATUS= text: what the appliance reports, where the daemon reports it.
class ReadingReporter final : public appliance::Observer {
public:
    ReadingReporter(ServiceManager& service, bool journal);
    void reading(const appliance::Completed& r, const appliance::Saved& saved) override;
    void status(const std::string& text) override { service_.status(text); }
    TelemetryPart* telemetry = nullptr; // woken by each committed reading when [mqtt] is on

private:
    ServiceManager& service_;
    bool journal_;
    int committedFd_ = -1; // $RANGEFINDER_COMMITTED_FD
};

class Daemon {
public:
    // Makes every part from the settings; nothing is started yet. The exit code and why
    // (logged) when a part cannot be made: kBadSettings for the model or the cameras the
    // settings name, kFailed for the rest.
    static tl::expected<std::unique_ptr<Daemon>, int> create(config::Config settings, bool demo);
    ~Daemon();
    Daemon(const Daemon&) = delete;
    Daemon& operator=(const Daemon&) = delete;

    // Starts the capture thread, watches its events and the triggers, arms the timers, says
    // READY and runs the loop until SIGTERM/SIGINT or exit(); the exit code.
    int run();

    // A press of `hold` on the trigger now, as a driver outside the daemon gives it.
    void press(core::Time hold);

    EventLoop& loop() { return loop_; }
    const appliance::Appliance& appliance() const { return *app_; }
    const config::Config& settings() const { return settings_; }

private:
    explicit Daemon(config::Config settings, bool demo);
    tl::expected<void, int> makeModel();
    tl::expected<void, int> makeCameras();
    tl::expected<void, int> makeTelemetry();
    void makeOutputs();
    tl::expected<void, std::string> start();
    tl::expected<void, std::string> watchCameras();
    tl::expected<void, std::string> watchButtons();
    tl::expected<void, std::string> watchTelemetry();
    tl::expected<void, std::string> armTimers();
    void onCameraEvents();
    void keepAlive();
    void schedule(); // arms the appliance's timer for its next deadline
    appliance::Screen& screen();
    appliance::Power& power();

    config::Config settings_;
    bool demo_;
    EventLoop loop_;
    ServiceManager service_;
    ReadingReporter reporter_;
    std::unique_ptr<ranging::DistanceModel> model_;
    // Made before READY=1 and held, so the detectors share it: made on the capture thread at
    // the first frame, it would delay the first reading and look like a stalled thread (about
    // 0.2 s on this x86 core, seconds under emulation).
    std::shared_ptr<const vision::RedTable> redTable_;
    std::unique_ptr<CameraWorker> worker_;
    std::unique_ptr<drivers::CharDisplay> display_;
    std::optional<LcdScreen> lcd_;
    NullScreen noScreen_;
    std::optional<MarkedScreen> marked_;       // lcd_ or noScreen_, with the "not yet sent" mark
    std::unique_ptr<TelemetryPart> telemetry_; // nullptr: [mqtt] is off
    HistoryStore store_;
    DatasetRecorder recorder_;
    LogindPower logind_;
    std::unique_ptr<appliance::Power> demoPower_;
    std::vector<std::unique_ptr<drivers::Button>> buttons_;
    std::optional<appliance::Appliance> app_;
};

// Reads the settings the options name (or none), applies the demo's and the state folder's,
// configures the log and runs the daemon, with the scripted presses the options ask for.
// With $RANGEFINDER_COMMITTED_FD set, the id of every reading is written to that fd as a line
// once it is committed (tests/durability's kill -9 loop checks none is ever lost).
//
// Exit codes: 0 stopped by SIGTERM/SIGINT (or the one press done), 1 a fatal runtime error,
// 78 bad settings (file:line: key: what), which systemd does not restart.
int runDaemon(const DaemonOptions& options);

} // namespace rangefinder::daemon
