// SPDX-License-Identifier: Apache-2.0
// Category loggers over spdlog: one shared sink, per-category levels, stderr or journald.
#include "app/log/log.h"

#include <mutex>

#include <spdlog/cfg/helpers.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/sinks/systemd_sink.h>
#include <spdlog/spdlog.h>

namespace rangefinder::log {
namespace {

std::mutex gMutex;
spdlog::sink_ptr gSink;

spdlog::sink_ptr makeSink(Sink sink) {
    if (sink == Sink::Journal) {
        // The identifier stays the program's; the category leads the message text.
        return std::make_shared<spdlog::sinks::systemd_sink_mt>("rangefinderd", true);
    }
    return std::make_shared<spdlog::sinks::stderr_sink_mt>();
}

// The journal stamps and ranks entries itself; a terminal wants both in the line.
void usePattern(Sink sink) {
    spdlog::set_pattern(sink == Sink::Journal ? "%n: %v" : "%H:%M:%S.%e %l %n: %v");
}

spdlog::sink_ptr currentSink() {
    if (!gSink) {
        gSink = makeSink(Sink::Stderr);
        usePattern(Sink::Stderr);
    }
    return gSink;
}

bool isLevel(std::string_view word) {
    return spdlog::level::from_str(std::string(word)) != spdlog::level::off || word == "off";
}

} // namespace

bool validLevels(std::string_view levels) {
    std::string_view rest = levels;
    while (!rest.empty()) {
        const auto comma = rest.find(',');
        std::string_view item = rest.substr(0, comma);
        rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
        if (item.empty())
            return false;
        const auto eq = item.find('=');
        std::string_view level = eq == std::string_view::npos ? item : item.substr(eq + 1);
        if (eq == 0 || !isLevel(level))
            return false;
    }
    return true;
}

std::shared_ptr<spdlog::logger> get(const std::string& category) {
    std::lock_guard lock(gMutex);
    if (auto existing = spdlog::get(category))
        return existing;
    auto logger = std::make_shared<spdlog::logger>(category, currentSink());
    // initialize_logger registers the logger and applies the levels loaded for its name.
    spdlog::initialize_logger(logger);
    return logger;
}

bool configure(Sink sink, std::string_view levels) {
    if (!validLevels(levels))
        return false;
    std::lock_guard lock(gMutex);
    gSink = makeSink(sink);
    spdlog::apply_all(
        [](const std::shared_ptr<spdlog::logger>& logger) { logger->sinks().assign(1, gSink); });
    usePattern(sink);
    if (!levels.empty())
        spdlog::cfg::helpers::load_levels(std::string(levels));
    return true;
}

} // namespace rangefinder::log
