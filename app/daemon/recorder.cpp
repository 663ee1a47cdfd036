// SPDX-License-Identifier: Apache-2.0
// Readings' frames -> dataset folders.
#include "app/daemon/recorder.h"

#include <chrono>
#include <cstdio>
#include <ctime>

#include "app/ranging/status.h"
#include "base/log/log.h"
#include "drivers/camera/dataset.h"

namespace rangefinder::daemon {

tl::expected<std::string, std::string> DatasetRecorder::record(const appliance::Completed& done) {
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    std::tm utc{};
    gmtime_r(&t, &utc);
    char name[64];
    std::snprintf(
        name, sizeof name, "%04d%02d%02dT%02d%02d%02d.%03dZ", utc.tm_year + 1900, utc.tm_mon + 1,
        utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
        int(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() %
            1000));
    auto writer = drivers::DatasetWriter::open(dir_ / name, {"distance_cm", "status"});
    if (!writer) {
        log::get(log::Category::Appliance)->error("recording: {}", writer.error());
        return tl::unexpected(writer.error());
    }
    for (const appliance::Sample& s : done.samples) {
        if (!s.frames)
            continue;
        char distance[32] = "";
        if (s.pair.distanceCm)
            std::snprintf(distance, sizeof distance, "%.3f", *s.pair.distanceCm);
        if (auto added = writer->add(s.frames->left, s.frames->right, std::nullopt,
                                     {distance, std::string(ranging::toString(s.pair.status))});
            !added) {
            log::get(log::Category::Appliance)->error("recording: {}", added.error());
            return tl::unexpected(added.error());
        }
    }
    log::get(log::Category::Appliance)
        ->info("recorded {} pairs in {}", writer->rows(), writer->dir().string());
    return writer->dir().string();
}

} // namespace rangefinder::daemon
