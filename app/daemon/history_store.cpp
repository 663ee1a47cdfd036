// SPDX-License-Identifier: Apache-2.0
// Completed readings -> history rows, through the backlog.
#include "app/daemon/history_store.h"

#include <chrono>

#include "app/history/timestamp.h"
#include "app/ranging/status.h"
#include "base/log/log.h"

namespace rangefinder::daemon {
namespace {

appliance::SaveError toSaveError(const history::HistoryError& e) {
    return {e.kind == history::HistoryError::Kind::Full ? appliance::SaveFailure::DiskFull
                                                        : appliance::SaveFailure::Other,
            e.message};
}

} // namespace

history::HistoryRecord toRecord(const appliance::Completed& done, std::int64_t unixMs,
                                std::optional<double> latencyMs, const std::string& config) {
    const ranging::Reading& r = done.reading;
    history::HistoryRecord rec;
    rec.unixMs = unixMs;
    rec.status = std::string(ranging::toString(r.status));
    rec.distanceCm = r.distanceCm;
    rec.pairs = static_cast<std::int64_t>(r.pairs);
    rec.measured = static_cast<std::int64_t>(r.measured);
    if (r.measured > 0) {
        rec.stddevCm = r.distance.stddev;
        rec.stderrCm = r.distance.standardError;
        rec.left.area = r.leftArea.mean;
        rec.right.area = r.rightArea.mean;
        double lx = 0, ly = 0, rx = 0, ry = 0;
        std::size_t n = 0;
        for (const appliance::Sample& s : done.samples)
            if (s.pair.distanceCm && !ranging::withheld(s.pair.status)) {
                lx += s.pair.left.blob->centroid.x;
                ly += s.pair.left.blob->centroid.y;
                rx += s.pair.right.blob->centroid.x;
                ry += s.pair.right.blob->centroid.y;
                ++n;
            }
        if (n > 0) {
            const double k = 1.0 / double(n);
            rec.left.cx = lx * k;
            rec.left.cy = ly * k;
            rec.right.cx = rx * k;
            rec.right.cy = ry * k;
        }
    }
    if (const auto skew = done.largestSkew())
        rec.skewMs = core::inMilliseconds(*skew);
    rec.latencyMs = latencyMs;
    rec.model = done.method;
    rec.dropped = r.dropped;
    if (r.tiltDeg.n > 0)
        rec.tiltDeg = r.tiltDeg.mean;
    if (r.leftCm.n > 0)
        rec.left.distanceCm = r.leftCm.mean;
    if (r.rightCm.n > 0)
        rec.right.distanceCm = r.rightCm.mean;
    rec.config = config;
    return rec;
}

tl::expected<void, std::string> HistoryStore::open(const std::filesystem::path& path,
                                                   const history::HistoryOptions& options) {
    auto logger = log::get(log::Category::History);
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    auto opened = history::openRecovering(path, history::nowUnixMs(), true, options);
    if (!opened) {
        unavailable_ = opened.error().message;
        logger->error("{}; readings will not be saved", unavailable_);
        return tl::unexpected(unavailable_);
    }
    if (opened->movedAside)
        logger->error("{} was damaged ({}); moved it to {} and started a new history",
                      path.string(), opened->reason ? opened->reason->message : "?",
                      opened->movedAside->string());
    history_.emplace(std::move(opened->history));
    logger->info("history {}", path.string());
    return {};
}

tl::expected<std::int64_t, appliance::SaveError>
HistoryStore::save(const appliance::Completed& done) {
    if (!history_)
        return tl::unexpected(appliance::SaveError{appliance::SaveFailure::Other, unavailable_});
    auto id =
        backlog_.append(*history_, toRecord(done, history::nowUnixMs(),
                                            core::inMilliseconds(done.pressToResult()), config_));
    if (!id) {
        log::get(log::Category::History)
            ->error("reading not saved ({} waiting): {}", backlog_.waiting(), id.error().message);
        return tl::unexpected(toSaveError(id.error()));
    }
    return *id;
}

void HistoryStore::retry() {
    if (!history_ || backlog_.waiting() == 0)
        return;
    if (auto saved = backlog_.flush(*history_); saved && *saved > 0)
        log::get(log::Category::History)->info("saved {} waiting reading(s)", *saved);
}

std::size_t HistoryStore::lastSave() {
    retry();
    return backlog_.waiting();
}

} // namespace rangefinder::daemon
