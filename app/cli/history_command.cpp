// SPDX-License-Identifier: Apache-2.0
// `rangefinder history`: the stored readings, newest first, as a table, JSON Lines or CSV.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/devices/devices.h"
#include "app/history/history.h"
#include "app/history/history_json.h"
#include "app/history/timestamp.h"

namespace rangefinder::cli {
namespace {

struct HistoryCommandOptions {
    std::string db, config, since, limit;
    bool json = false;
    bool csv = false;
};

// The table shows the last readings; --json and --csv are exports and give them all.
constexpr std::size_t kTableLimit = 20;

// Where the history is: --db, else the settings' [history] path, else the daemon's default
// under its state directory (as rangefinderd picks it).
std::filesystem::path historyPath(const HistoryCommandOptions& opt,
                                  const config::Config& settings) {
    if (!opt.db.empty())
        return opt.db;
    return devices::historyPath(settings);
}

// The shortest text that reads back as the same double; empty for null.
std::string number(const std::optional<double>& x) {
    if (!x)
        return {};
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, *x);
    return ec == std::errc() ? std::string(buf, end) : std::string();
}

std::string fixedOrDash(const std::optional<double>& x, int decimals) {
    if (!x)
        return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, *x);
    return buf;
}

// The row and whether the broker has it: "sent" and "sent_unix_ms" (null until then).
Json sentEntryJson(const history::HistoryEntry& e) {
    Json j = history::entryJson(e);
    j["sent"] = e.publishedUnixMs.has_value();
    j["sent_unix_ms"] = e.publishedUnixMs ? Json(*e.publishedUnixMs) : Json(nullptr);
    return j;
}

// RFC 4180: a field with a comma, quote or line break is quoted, its quotes doubled.
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\r\n") == std::string::npos)
        return s;
    std::string q = "\"";
    for (char c : s) {
        if (c == '"')
            q += '"';
        q += c;
    }
    return q + "\"";
}

void writeCsv(std::ostream& out, const std::vector<history::HistoryEntry>& entries) {
    out << "id,time,unix_ms,status,distance_cm,stddev_cm,stderr_cm,pairs,measured,left_area,"
           "left_cx,left_cy,right_area,right_cx,right_cy,model,latency_ms,skew_ms,"
           "config_sha256,sent_unix_ms,left_distance_cm,right_distance_cm,dropped,tilt_deg\n";
    for (const auto& e : entries) {
        const history::HistoryRecord& r = e.record;
        const std::string fields[] = {std::to_string(e.id),
                                      e.timeUtc,
                                      std::to_string(r.unixMs),
                                      r.status,
                                      number(r.distanceCm),
                                      number(r.stddevCm),
                                      number(r.stderrCm),
                                      std::to_string(r.pairs),
                                      std::to_string(r.measured),
                                      number(r.left.area),
                                      number(r.left.cx),
                                      number(r.left.cy),
                                      number(r.right.area),
                                      number(r.right.cx),
                                      number(r.right.cy),
                                      r.model,
                                      number(r.latencyMs),
                                      number(r.skewMs),
                                      e.configSha256,
                                      e.publishedUnixMs ? std::to_string(*e.publishedUnixMs)
                                                        : std::string(),
                                      number(r.left.distanceCm),
                                      number(r.right.distanceCm),
                                      r.dropped,
                                      number(r.tiltDeg)};
        for (std::size_t i = 0; i < std::size(fields); ++i)
            out << (i ? "," : "") << csvField(fields[i]);
        out << "\n";
    }
}

void writeText(std::ostream& out, const std::vector<history::HistoryEntry>& entries) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "%6s  %-24s  %-14s  %9s  %6s  %5s  %9s  %9s  %7s  %7s  %-12s  %7s  %-8s  %s\n",
                  "id", "time (UTC)", "status", "distance", "+-", "pairs", "left px", "right px",
                  "left cm", "right cm", "model", "latency", "config", "sent");
    out << line;
    for (const auto& e : entries) {
        const history::HistoryRecord& r = e.record;
        const std::string distance = r.distanceCm ? fixedOrDash(r.distanceCm, 2) + " cm" : "-";
        const std::string pairs = std::to_string(r.measured) + "/" + std::to_string(r.pairs);
        const std::string latency = r.latencyMs ? fixedOrDash(r.latencyMs, 0) + " ms" : "-";
        std::snprintf(line, sizeof line,
                      "%6lld  %-24s  %-14s  %9s  %6s  %5s  %9s  %9s  %7s  %7s  %-12s  %7s  "
                      "%-8.8s  %s\n",
                      static_cast<long long>(e.id), e.timeUtc.c_str(), r.status.c_str(),
                      distance.c_str(), fixedOrDash(r.stderrCm, 2).c_str(), pairs.c_str(),
                      fixedOrDash(r.left.area, 0).c_str(), fixedOrDash(r.right.area, 0).c_str(),
                      fixedOrDash(r.left.distanceCm, 2).c_str(),
                      fixedOrDash(r.right.distanceCm, 2).c_str(), r.model.c_str(), latency.c_str(),
                      e.configSha256.c_str(), e.publishedUnixMs ? "yes" : "no");
        out << line;
    }
}

int showHistory(const HistoryCommandOptions& opt, Streams io) {
    auto settings = loadConfigOption(opt.config);
    if (!settings) {
        io.err << "rangefinder history: " << settings.error() << "\n";
        return kBadConfig;
    }
    std::optional<std::int64_t> since;
    if (!opt.since.empty()) {
        since = history::parseTime(opt.since, history::nowUnixMs());
        if (!since) {
            io.err << "rangefinder history: --since '" << opt.since
                   << "' is not a time: give 2026-12-14, 2026-12-14T10:00 (UTC unless it ends "
                      "in Z or an offset like +01:00) or an age like 90s, 15m, 1h, 2d, 1w\n";
            return kBadInput;
        }
    }
    std::size_t limit = opt.json || opt.csv ? SIZE_MAX : kTableLimit;
    if (!opt.limit.empty()) {
        const char* end = opt.limit.data() + opt.limit.size();
        const auto [ptr, ec] = std::from_chars(opt.limit.data(), end, limit);
        if (ec != std::errc() || ptr != end || limit == 0) {
            io.err << "rangefinder history: --limit '" << opt.limit
                   << "' is not a positive whole number\n";
            return kBadInput;
        }
    }
    // Read-only: it runs beside the daemon, which keeps writing (WAL lets both).
    const std::filesystem::path path = historyPath(opt, *settings);
    auto store = history::History::openReadOnly(path);
    if (!store) {
        io.err << "rangefinder history: " << store.error().message << "\n";
        if (store.error().kind == history::HistoryError::Kind::Missing && opt.db.empty())
            io.err << "rangefinder history: give the database with --db PATH or --config\n";
        return kBadInput;
    }
    auto entries = store->list(since, limit);
    if (!entries) {
        io.err << "rangefinder history: " << entries.error().message << "\n";
        return kBadInput;
    }
    if (opt.json) {
        for (const auto& e : *entries)
            io.out << sentEntryJson(e).dump() << "\n";
    } else if (opt.csv) {
        writeCsv(io.out, *entries);
    } else if (entries->empty()) {
        io.out << "no readings" << (since ? " since " + history::formatUtc(*since) : "") << " in "
               << path.string() << "\n";
    } else {
        writeText(io.out, *entries);
    }
    return kMeasured;
}

} // namespace

void addHistoryCommand(CLI::App& app, Action& action) {
    auto opt = std::make_shared<HistoryCommandOptions>();
    CLI::App* cmd = app.add_subcommand("history", "The stored readings, newest first");
    cmd->add_option("--db", opt->db,
                    std::string("History database (default: ") + history::kDefaultPath +
                        ", or $STATE_DIRECTORY/history.db)")
        ->type_name("PATH");
    cmd->add_option("--config", opt->config,
                    "Settings file (TOML): its [history] path, when there is no --db");
    auto* json = cmd->add_flag("--json", opt->json, "One JSON object per reading (JSON Lines)");
    auto* csv = cmd->add_flag("--csv", opt->csv, "CSV with a header line");
    json->excludes(csv);
    cmd->add_option("--since", opt->since,
                    "Only readings at or after T: 2026-12-14, 2026-12-14T10:00[Z|+01:00], or an "
                    "age: 90s, 15m, 1h, 2d, 1w")
        ->type_name("T");
    cmd->add_option("--limit", opt->limit,
                    "At most N readings (default: 20 in the table, all with --json or --csv)")
        ->type_name("N");
    cmd->footer("Exit codes: 0 listed (also when there are none), 2 usage, bad input, or a "
                "missing or unreadable database, 78 bad settings.");
    cmd->callback([opt, &action] { action = [opt](Streams io) { return showHistory(*opt, io); }; });
}

} // namespace rangefinder::cli
