// JSON, text and table output of readings.
#include "app/cli/output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "app/ranging/statistics.h"

namespace rangefinder::cli {
namespace {

std::string fixed(double x, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    return buf;
}

} // namespace

double rounded(double x, int decimals) {
    const double scale = std::pow(10.0, decimals);
    return std::round(x * scale) / scale;
}

Json sideJson(const vision::Detection& side) {
    Json j;
    if (side.blob) {
        j["area"] = side.blob->area;
        j["cx"] = rounded(side.blob->centroid.x, 2);
        j["cy"] = rounded(side.blob->centroid.y, 2);
    } else {
        j["area"] = 0;
        j["cx"] = nullptr;
        j["cy"] = nullptr;
    }
    j["status"] = toString(ranging::fromTarget(side.status));
    return j;
}

Json pairJson(const ranging::PairReading& pair, std::optional<double> actualCm) {
    Json j;
    j["status"] = toString(pair.status);
    j["distance_cm"] = pair.distanceCm ? Json(rounded(*pair.distanceCm, 3)) : Json(nullptr);
    j["area_mean"] = rounded(pair.areaMean, 1);
    j["left"] = sideJson(pair.left);
    j["right"] = sideJson(pair.right);
    if (actualCm) {
        j["actual_cm"] = *actualCm;
        j["error_pct"] = pair.distanceCm
                             ? Json(rounded(ranging::errorPercent(*pair.distanceCm, *actualCm), 3))
                             : Json(nullptr);
    }
    return j;
}

std::string pairText(const ranging::PairReading& pair, std::optional<double> actualCm) {
    std::string s = pair.distanceCm ? fixed(*pair.distanceCm, 2) + " cm" : std::string("-");
    s += "  " + std::string(toString(pair.status));
    auto side = [](const vision::Detection& d) {
        return d.blob ? fixed(d.blob->area, 0) + " px"
                      : std::string(toString(ranging::fromTarget(d.status)));
    };
    s += "  (left " + side(pair.left) + ", right " + side(pair.right) + ")";
    if (actualCm && pair.distanceCm)
        s += "  actual " + fixed(*actualCm, 2) + " cm, error " +
             fixed(ranging::errorPercent(*pair.distanceCm, *actualCm), 2) + " %";
    return s;
}

void writeTable(std::ostream& out, std::span<const Row> rows, const ranging::DistanceModel& model) {
    // Group by actual distance; rows without one are grouped together at the end.
    std::map<double, std::vector<const Row*>> groups;
    std::vector<const Row*> unknown;
    for (const Row& r : rows)
        (r.actualCm ? groups[*r.actualCm] : unknown).push_back(&r);

    char line[256];
    std::snprintf(line, sizeof line, "%10s %11s %11s %11s %12s %9s %10s %7s  %s\n", "Actual(cm)",
                  "Left area", "Right area", "Mean area", "Distance(cm)", "Error(%)", "s/sqrt(n)",
                  "n", "status");
    out << line;

    auto writeGroup = [&](std::optional<double> actual, const std::vector<const Row*>& group) {
        std::vector<double> distances;
        std::vector<ranging::PairReading> pairs;
        for (const Row* r : group) {
            pairs.push_back(r->pair);
            if (r->pair.distanceCm)
                distances.push_back(*r->pair.distanceCm);
        }
        const ranging::Reading reading = ranging::combine(pairs, model, 1);
        const std::string actualText = actual ? fixed(*actual, 1) : std::string("-");
        const std::string count =
            std::to_string(distances.size()) + "/" + std::to_string(group.size());
        if (distances.empty()) {
            std::snprintf(line, sizeof line, "%10s %11s %11s %11s %12s %9s %10s %7s  %s\n",
                          actualText.c_str(), "-", "-", "-", "-", "-", "-", count.c_str(),
                          std::string(toString(reading.status)).c_str());
            out << line;
            return;
        }
        // The thesis' procedure (Table 4.3 -> 4.4): average the measurements over the
        // repeats, then ask the model about the average pair.
        auto meanBlob = [&](auto pick) {
            vision::Blob b;
            std::vector<double> xs, ys, areas;
            for (const Row* r : group)
                if (r->pair.distanceCm) {
                    const vision::Blob& blob = *pick(r->pair);
                    areas.push_back(blob.area);
                    xs.push_back(blob.centroid.x);
                    ys.push_back(blob.centroid.y);
                }
            b.area = ranging::summarize(areas).mean;
            b.centroid = {ranging::summarize(xs).mean, ranging::summarize(ys).mean};
            return b;
        };
        const vision::Blob meanLeft = meanBlob([](const auto& p) { return &*p.left.blob; });
        const vision::Blob meanRight = meanBlob([](const auto& p) { return &*p.right.blob; });
        const double meanArea = 0.5 * (meanLeft.area + meanRight.area);
        std::optional<double> distance = model.distanceCm(meanLeft, meanRight);
        if (!distance)
            distance = ranging::summarize(distances).mean;
        const std::string error =
            actual ? fixed(ranging::errorPercent(*distance, *actual), 2) : std::string("-");
        const std::string status =
            model.span().contains(*distance) ? std::string("ok") : std::string("out_of_range");
        std::snprintf(line, sizeof line, "%10s %11.1f %11.1f %11.1f %12.2f %9s %10.3f %7s  %s\n",
                      actualText.c_str(), meanLeft.area, meanRight.area, meanArea, *distance,
                      error.c_str(), ranging::summarize(distances).standardError, count.c_str(),
                      status.c_str());
        out << line;
    };
    for (const auto& [actual, group] : groups)
        writeGroup(actual, group);
    if (!unknown.empty())
        writeGroup(std::nullopt, unknown);
}

Json summaryJson(std::span<const Row> rows) {
    std::size_t ok = 0, scored = 0;
    double maxError = 0, sumError = 0;
    for (const Row& r : rows) {
        if (r.pair.status == ranging::Status::Ok)
            ++ok;
        if (r.actualCm && r.pair.distanceCm) {
            const double e = std::abs(ranging::errorPercent(*r.pair.distanceCm, *r.actualCm));
            maxError = std::max(maxError, e);
            sumError += e;
            ++scored;
        }
    }
    Json s;
    s["count"] = rows.size();
    s["ok"] = ok;
    s["max_error_pct"] = scored ? Json(rounded(maxError, 3)) : Json(nullptr);
    s["mean_error_pct"] = scored ? Json(rounded(sumError / double(scored), 3)) : Json(nullptr);
    return Json{{"summary", s}};
}

} // namespace rangefinder::cli
