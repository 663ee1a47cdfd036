// SPDX-License-Identifier: Apache-2.0
// Settings -> the daemon's settings: the demo's devices, the state folder, the log.
#include "app/daemon/daemon_settings.h"

#include <cstdlib>
#include <iostream>

#include <unistd.h>

#include "app/daemon/service.h"
#include "base/log/log.h"

namespace rangefinder::daemon {
namespace {

tl::expected<config::Config, std::string> load(const DaemonOptions& o) {
    if (!o.config.empty())
        return config::load(o.config);
    std::error_code ec;
    if (o.demo.empty() && std::filesystem::exists(config::kDefaultPath, ec))
        return config::load(config::kDefaultPath);
    return config::Config{};
}

std::filesystem::path makeTempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "rangefinderd-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
        return std::filesystem::temp_directory_path();
    return pattern;
}

void useDemoDevices(config::Config& c, const std::filesystem::path& dataset) {
    c.cameras.source = config::CameraSource::Replay;
    c.cameras.dataset = dataset.string();
    c.lcd.driver = config::DisplayDriver::Terminal;
    c.button.gpio = false;
    c.button.keyboard = true;
}

void useStateDir(config::Config& c, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    if (c.history.path.empty())
        c.history.path = (dir / "history.db").string();
    if (c.record.dir.empty())
        c.record.dir = (dir / "recordings").string();
    if (c.button.socketPath.empty())
        c.button.socketPath = (dir / "control.sock").string();
}

} // namespace

tl::expected<config::Config, std::string> daemonSettings(const DaemonOptions& options) {
    return load(options).map([&](config::Config c) {
        std::filesystem::path stateDir = options.stateDir;
        if (!options.demo.empty()) {
            useDemoDevices(c, options.demo);
            if (stateDir.empty())
                stateDir = makeTempDir();
        }
        if (!stateDir.empty())
            useStateDir(c, stateDir);
        return c;
    });
}

void configureLog(const config::Config& settings) {
    // NOLINTNEXTLINE(concurrency-mt-unsafe): a start-up read; the one setenv (libcamera) runs once
    const char* fromEnv = std::getenv(log::kLevelEnv);
    std::string levels = fromEnv && *fromEnv ? fromEnv : settings.log.levels;
    if (auto why = log::levelsError(levels)) {
        std::cerr << "rangefinderd: " << log::kLevelEnv << "=" << levels << " " << *why << "\n";
        levels = settings.log.levels;
    }
    log::configure(stderrIsJournal() ? log::Sink::Journal : log::Sink::Stderr, levels);
}

} // namespace rangefinder::daemon
