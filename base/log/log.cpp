// SPDX-License-Identifier: Apache-2.0
// Category loggers over spdlog: one shared sink, per-category levels, stderr or journald.
#include "base/log/log.h"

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

bool isCategory(std::string_view word) {
    for (const Category c : kCategories)
        if (name(c) == word)
            return true;
    return false;
}

std::string categoryList() {
    std::string list;
    for (const Category c : kCategories)
        list += (list.empty() ? "" : ", ") + std::string(name(c));
    return list;
}

// What is wrong with one comma-separated item: "level" or "Category=level".
std::optional<std::string> itemError(std::string_view item) {
    const auto eq = item.find('=');
    const std::string_view level = eq == std::string_view::npos ? item : item.substr(eq + 1);
    if (item.empty() || eq == 0 || !isLevel(level))
        return R"(is not a level spec like "info" or "warn,Camera=debug")";
    if (eq != std::string_view::npos && !isCategory(item.substr(0, eq)))
        return "names the unknown category \"" + std::string(item.substr(0, eq)) + "\" (" +
               categoryList() + ")";
    return std::nullopt;
}

} // namespace

std::string_view name(Category category) {
    switch (category) {
    case Category::Camera:
        return "Camera";
    case Category::Button:
        return "Button";
    case Category::Lcd:
        return "Lcd";
    case Category::Ranging:
        return "Ranging";
    case Category::Appliance:
        return "Appliance";
    case Category::History:
        return "History";
    case Category::Telemetry:
        return "Telemetry";
    }
    return "?";
}

std::optional<std::string> levelsError(std::string_view levels) {
    std::string_view rest = levels;
    while (!rest.empty()) {
        const auto comma = rest.find(',');
        if (auto why = itemError(rest.substr(0, comma)))
            return why;
        rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
        if (comma != std::string_view::npos && rest.empty())
            return itemError(rest);
    }
    return std::nullopt;
}

std::shared_ptr<spdlog::logger> get(Category category) {
    const std::string label(name(category));
    std::lock_guard lock(gMutex);
    if (auto existing = spdlog::get(label))
        return existing;
    auto logger = std::make_shared<spdlog::logger>(label, currentSink());
    // initialize_logger registers the logger and applies the levels loaded for its name.
    spdlog::initialize_logger(logger);
    return logger;
}

bool configure(Sink sink, std::string_view levels) {
    if (levelsError(levels))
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
