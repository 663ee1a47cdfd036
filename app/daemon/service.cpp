// SPDX-License-Identifier: Apache-2.0
// sd_notify, structured journal entries and logind power-off.
#include "app/daemon/service.h"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <sys/stat.h>
#include <systemd/sd-bus.h>
#include <systemd/sd-daemon.h>
#include <systemd/sd-journal.h>
#include <unistd.h>

#include "app/log/log.h"

namespace rangefinder::daemon {

ServiceManager::ServiceManager() {
    const char* socket = std::getenv("NOTIFY_SOCKET");
    notifying_ = socket && *socket;
    uint64_t usec = 0;
    if (sd_watchdog_enabled(0, &usec) > 0 && usec > 0)
        keepAlive_ = std::chrono::microseconds(usec / 2);
}

void ServiceManager::ready(const std::string& status) {
    lastStatus_ = status;
    sd_notifyf(0, "READY=1\nSTATUS=%s", status.c_str());
}

void ServiceManager::status(const std::string& status) {
    if (status == lastStatus_)
        return;
    lastStatus_ = status;
    sd_notifyf(0, "STATUS=%s", status.c_str());
}

void ServiceManager::keepAlive() {
    sd_notify(0, "WATCHDOG=1");
}

void ServiceManager::stopping() {
    sd_notify(0, "STOPPING=1\nSTATUS=Stopping");
}

bool stderrIsJournal() {
    const char* stream = std::getenv("JOURNAL_STREAM");
    if (!stream)
        return false;
    unsigned long long dev = 0, ino = 0;
    if (std::sscanf(stream, "%llu:%llu", &dev, &ino) != 2)
        return false;
    struct stat st {};
    return fstat(STDERR_FILENO, &st) == 0 && st.st_dev == dev && st.st_ino == ino;
}

void logReading(const appliance::Completed& done,
                const tl::expected<std::int64_t, appliance::SaveError>& saved, bool journal) {
    const ranging::Reading& r = done.reading;
    const std::string status(ranging::toString(r.status));
    const double latencyMs =
        std::chrono::duration<double, std::milli>(done.shownAt - done.pressedAt).count();
    double skewMs = 0;
    for (const auto& s : done.samples)
        skewMs = std::max(skewMs, std::chrono::duration<double, std::milli>(s.skew).count());
    const double distance = r.distanceCm.value_or(-1);
    const long long id = saved ? static_cast<long long>(*saved) : -1;
    char text[256];
    if (r.distanceCm)
        std::snprintf(text, sizeof text,
                      "reading %s %.2f cm +-%.2f (s/sqrt(n)) n=%zu/%zu latency %.1f ms%s",
                      status.c_str(), distance, r.distance.standardError, r.measured, r.pairs,
                      latencyMs, saved ? "" : " NOT SAVED");
    else
        std::snprintf(text, sizeof text, "reading %s n=%zu latency %.1f ms%s", status.c_str(),
                      r.pairs, latencyMs, saved ? "" : " NOT SAVED");
    if (!journal) {
        log::get("Appliance")->info("{}", text);
        return;
    }
    sd_journal_send("MESSAGE=%s", text, "PRIORITY=%d", saved ? 6 : 4, "RANGEFINDER_EVENT=reading",
                    "RANGEFINDER_STATUS=%s", status.c_str(), "RANGEFINDER_DISTANCE_CM=%.3f",
                    distance, "RANGEFINDER_STDDEV_CM=%.4f", r.distance.stddev,
                    "RANGEFINDER_STDERR_CM=%.4f", r.distance.standardError, "RANGEFINDER_PAIRS=%zu",
                    r.pairs, "RANGEFINDER_MEASURED=%zu", r.measured, "RANGEFINDER_LEFT_AREA=%.1f",
                    r.leftArea.mean, "RANGEFINDER_RIGHT_AREA=%.1f", r.rightArea.mean,
                    "RANGEFINDER_LATENCY_MS=%.2f", latencyMs, "RANGEFINDER_SKEW_MS=%.2f", skewMs,
                    "RANGEFINDER_METHOD=%s", done.method.c_str(), "RANGEFINDER_CONTINUOUS=%d",
                    done.continuous ? 1 : 0, "RANGEFINDER_HISTORY_ID=%lld", id, nullptr);
}

void LogindPower::powerOff() {
    auto logger = log::get("Appliance");
    sd_bus* bus = nullptr;
    int r = sd_bus_open_system(&bus);
    if (r < 0) {
        logger->error("power off: cannot reach the system bus: {}", std::strerror(-r));
        return;
    }
    sd_bus_error error = SD_BUS_ERROR_NULL;
    r = sd_bus_call_method(bus, "org.freedesktop.login1", "/org/freedesktop/login1",
                           "org.freedesktop.login1.Manager", "PowerOff", &error, nullptr, "b", 0);
    if (r < 0)
        logger->error("power off: logind refused: {}",
                      error.message ? error.message : std::strerror(-r));
    else
        logger->warn("power off requested (very long press)");
    sd_bus_error_free(&error);
    sd_bus_flush_close_unref(bus);
}

} // namespace rangefinder::daemon
