// SPDX-License-Identifier: Apache-2.0
// The daemon's side of systemd: sd_notify (READY, STATUS, WATCHDOG, STOPPING), the journal
// entry of each reading, and power-off through logind.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "app/appliance/ports.h"

namespace rangefinder::daemon {

class ServiceManager {
public:
    ServiceManager();

    bool notifying() const { return notifying_; } // NOTIFY_SOCKET is set
    // Half of WatchdogSec= when the manager expects keep-alives from this process.
    std::optional<std::chrono::microseconds> keepAliveInterval() const { return keepAlive_; }

    void ready(const std::string& status);
    void status(const std::string& status);
    void keepAlive();
    void stopping();

private:
    bool notifying_ = false;
    std::optional<std::chrono::microseconds> keepAlive_;
    std::string lastStatus_;
};

// True when stderr is connected to the journal (JOURNAL_STREAM names it), so logs and the
// reading entries go to journald with fields.
bool stderrIsJournal();

// The journal entry of a reading: MESSAGE plus RANGEFINDER_* fields (status, distance,
// spread, pairs, areas, latency from the trigger to the LCD, pair skew, method, continuous,
// history id or -1, and the disc's tilt when the reading has one), each "KEY=value".
std::vector<std::string> journalFields(const appliance::Completed& done,
                                       const appliance::Saved& saved);
// Its MESSAGE: "reading ok 32.58 cm +-0.02 (s/sqrt(n)) n=10/10 latency 12.3 ms".
std::string readingMessage(const appliance::Completed& done, const appliance::Saved& saved);

// One entry per reading: to the journal with its fields, or as the message on stderr.
void logReading(const appliance::Completed& done, const appliance::Saved& saved, bool journal);

// At shutdown, readings that waited for the history (a full disk) and are lost: an error on
// stderr, or a journal entry with RANGEFINDER_EVENT=readings_lost, RANGEFINDER_LOST=N.
void logLostReadings(std::size_t lost, bool journal);

// Asks logind to power off (org.freedesktop.login1.Manager.PowerOff, non-interactive);
// the polkit rule in systemd/ lets the service's user do that and nothing more.
class LogindPower final : public appliance::Power {
public:
    void powerOff() override;
};

} // namespace rangefinder::daemon
