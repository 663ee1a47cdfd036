// SPDX-License-Identifier: Apache-2.0
// sd_notify, structured journal entries and logind power-off.
#include "app/daemon/service.h"

#include <cinttypes>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include <sys/stat.h>
#include <sys/uio.h>
#include <systemd/sd-bus.h>
#include <systemd/sd-daemon.h>
#include <systemd/sd-journal.h>
#include <unistd.h>

#include "base/core/errno_text.h"
#include "base/log/log.h"

namespace rangefinder::daemon {

ServiceManager::ServiceManager() {
    // NOLINTNEXTLINE(concurrency-mt-unsafe): a start-up read; the one setenv (libcamera) runs once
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
    // NOLINTNEXTLINE(concurrency-mt-unsafe): a start-up read; the one setenv (libcamera) runs once
    const char* stream = std::getenv("JOURNAL_STREAM");
    if (!stream)
        return false;
    unsigned long long dev = 0, ino = 0;
    if (std::sscanf(stream, "%llu:%llu", &dev, &ino) != 2)
        return false;
    struct stat st {};
    return fstat(STDERR_FILENO, &st) == 0 && st.st_dev == dev && st.st_ino == ino;
}

namespace {

__attribute__((format(printf, 1, 2))) std::string format(const char* fmt, ...) {
    char text[256];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(text, sizeof text, fmt, args);
    va_end(args);
    return text;
}

} // namespace

std::string readingMessage(const appliance::Completed& done, const appliance::Saved& saved) {
    const ranging::Reading& r = done.reading;
    const std::string status(ranging::toString(r.status));
    const double latencyMs = core::inMilliseconds(done.pressToScreen());
    const char* notSaved = saved ? "" : " NOT SAVED";
    if (r.distanceCm)
        return format("reading %s %.2f cm +-%.2f (s/sqrt(n)) n=%zu/%zu latency %.1f ms%s",
                      status.c_str(), *r.distanceCm, r.distance.standardError, r.measured, r.pairs,
                      latencyMs, notSaved);
    return format("reading %s n=%zu latency %.1f ms%s", status.c_str(), r.pairs, latencyMs,
                  notSaved);
}

std::vector<std::string> journalFields(const appliance::Completed& done,
                                       const appliance::Saved& saved) {
    const ranging::Reading& r = done.reading;
    const double skewMs = core::inMilliseconds(done.largestSkew().value_or(core::Time{0}));
    const long long id = saved ? static_cast<long long>(*saved) : -1;
    std::vector<std::string> fields{
        "MESSAGE=" + readingMessage(done, saved),
        format("PRIORITY=%d", saved ? 6 : 4),
        "RANGEFINDER_EVENT=reading",
        "RANGEFINDER_STATUS=" + std::string(ranging::toString(r.status)),
        format("RANGEFINDER_DISTANCE_CM=%.3f", r.distanceCm.value_or(-1)),
        format("RANGEFINDER_STDDEV_CM=%.4f", r.distance.stddev),
        format("RANGEFINDER_STDERR_CM=%.4f", r.distance.standardError),
        format("RANGEFINDER_PAIRS=%zu", r.pairs),
        format("RANGEFINDER_MEASURED=%zu", r.measured),
        format("RANGEFINDER_LEFT_AREA=%.1f", r.leftArea.mean),
        format("RANGEFINDER_RIGHT_AREA=%.1f", r.rightArea.mean),
        format("RANGEFINDER_LATENCY_MS=%.2f", core::inMilliseconds(done.pressToScreen())),
        format("RANGEFINDER_SKEW_MS=%.2f", skewMs),
        "RANGEFINDER_METHOD=" + done.method,
        format("RANGEFINDER_CONTINUOUS=%d", done.continuous() ? 1 : 0),
        format("RANGEFINDER_HISTORY_ID=%lld", id)};
    // Only when the model sees the disc's tilt (a profile with intrinsics), as in the history.
    if (r.tiltDeg.n > 0)
        fields.push_back(format("RANGEFINDER_TILT_DEG=%.1f", r.tiltDeg.mean));
    return fields;
}

namespace {

void sendToJournal(const std::vector<std::string>& fields) {
    std::vector<iovec> iov;
    iov.reserve(fields.size());
    for (const std::string& f : fields)
        iov.push_back({const_cast<char*>(f.data()), f.size()});
    sd_journal_sendv(iov.data(), static_cast<int>(iov.size()));
}

} // namespace

void logReading(const appliance::Completed& done, const appliance::Saved& saved, bool journal) {
    if (!journal) {
        log::get(log::Category::Appliance)->info("{}", readingMessage(done, saved));
        return;
    }
    sendToJournal(journalFields(done, saved));
}

void logLostReadings(std::size_t lost, bool journal) {
    const std::string message =
        format("%zu reading(s) waiting for the history could not be saved and are lost", lost);
    if (!journal) {
        log::get(log::Category::History)->error("{}", message);
        return;
    }
    sendToJournal({"MESSAGE=" + message, "PRIORITY=3", "RANGEFINDER_EVENT=readings_lost",
                   format("RANGEFINDER_LOST=%zu", lost)});
}

void LogindPower::powerOff() {
    auto logger = log::get(log::Category::Appliance);
    sd_bus* bus = nullptr;
    int r = sd_bus_open_system(&bus);
    if (r < 0) {
        logger->error("power off: cannot reach the system bus: {}", core::errnoText(-r));
        return;
    }
    sd_bus_error error{}; // SD_BUS_ERROR_NULL without its C compound literal
    r = sd_bus_call_method(bus, "org.freedesktop.login1", "/org/freedesktop/login1",
                           "org.freedesktop.login1.Manager", "PowerOff", &error, nullptr, "b", 0);
    if (r < 0)
        logger->error("power off: logind refused: {}",
                      error.message ? error.message : core::errnoText(-r));
    else
        logger->warn("power off requested (very long press)");
    sd_bus_error_free(&error);
    sd_bus_flush_close_unref(bus);
}

} // namespace rangefinder::daemon
