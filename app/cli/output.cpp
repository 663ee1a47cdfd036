// SPDX-License-Identifier: Apache-2.0
// JSON, text and table output of readings.
#include "app/cli/output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "app/ranging/statistics.h"

namespace rangefinder::cli {
std::string fixed(double x, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    return buf;
}

namespace {

// A distance as the manifest would write it: one decimal (the thesis' 27.5), or two when
// the distance needs them (26.25 is not 26.2).
std::string distanceText(double cm) {
    return std::abs(cm * 10 - std::round(cm * 10)) < 1e-6 ? fixed(cm, 1) : fixed(cm, 2);
}

// " (pinhole_left+pinhole_right)": the methods the pairs used, when not the model alone.
std::string methodsOf(std::span<const Row> rows, const ranging::DistanceModel& model) {
    std::vector<ranging::PairReading> pairs;
    for (const Row& r : rows)
        pairs.push_back(r.pair);
    const std::string methods = ranging::combine(pairs, model, 1).method;
    return methods.empty() || methods == model.name() ? std::string() : " (" + methods + ")";
}

} // namespace

double rounded(double x, int decimals) {
    const double scale = std::pow(10.0, decimals);
    return std::round(x * scale) / scale;
}

Json sideJson(const vision::Detection& side, std::optional<double> distanceCm) {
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
    j["distance_cm"] = distanceCm ? Json(rounded(*distanceCm, 3)) : Json(nullptr);
    return j;
}

Json pairJson(const ranging::PairReading& pair, std::optional<double> actualCm) {
    Json j;
    j["status"] = toString(pair.status);
    j["distance_cm"] = pair.distanceCm ? Json(rounded(*pair.distanceCm, 3)) : Json(nullptr);
    j["area_mean"] = rounded(pair.areaMean, 1);
    j["left"] = sideJson(pair.left, pair.leftCm);
    j["right"] = sideJson(pair.right, pair.rightCm);
    j["dropped"] = pair.dropped;
    const bool measured = pair.distanceCm.has_value();
    j["method"] = measured ? Json(pair.method) : Json(nullptr);
    j["uncertainty_cm"] = measured && std::isfinite(pair.uncertaintyCm)
                              ? Json(rounded(pair.uncertaintyCm, 4))
                              : Json(nullptr);
    Json methods = Json::array();
    for (const ranging::MethodEstimate& m : pair.methods)
        methods.push_back({{"method", m.method},
                           {"distance_cm", rounded(m.distanceCm, 3)},
                           {"uncertainty_cm", rounded(m.uncertaintyCm, 4)},
                           {"in_span", m.inSpan}});
    j["methods"] = methods;
    j["tilt_deg"] = pair.tiltDeg ? Json(rounded(*pair.tiltDeg, 2)) : Json(nullptr);
    if (pair.size) {
        j["size_cm"] = {{"width", rounded(pair.size->widthCm, 3)},
                        {"height", rounded(pair.size->heightCm, 3)}};
        j["shape"] = pair.size->shape == ranging::ShapeKind::Disc ? "disc" : "polygon";
        if (pair.size->shape == ranging::ShapeKind::Polygon) {
            Json vertices = Json::array();
            for (const cv::Point2d& v : pair.size->verticesCm)
                vertices.push_back({rounded(v.x, 3), rounded(v.y, 3)});
            j["vertices"] = vertices;
        }
    } else {
        j["size_cm"] = nullptr;
        j["shape"] = nullptr;
    }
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
    if (pair.distanceCm && std::isfinite(pair.uncertaintyCm))
        s += " +- " + fixed(pair.uncertaintyCm, pair.uncertaintyCm < 0.1 ? 3 : 2);
    s += "  " + std::string(toString(pair.status));
    if (pair.distanceCm)
        s += "  [" + pair.method + "]";
    for (const std::string& m : pair.dropped)
        s += "  dropped " + m;
    if (pair.tiltDeg)
        s += "  tilt " + fixed(*pair.tiltDeg, 1) + " deg";
    if (pair.status == ranging::Status::Inconsistent && pair.leftCm && pair.rightCm)
        s += "  (cameras " + fixed(*pair.leftCm, 2) + " / " + fixed(*pair.rightCm, 2) + " cm)";
    auto side = [](const vision::Detection& d) {
        return d.blob ? fixed(d.blob->area, 0) + " px"
                      : std::string(toString(ranging::fromTarget(d.status)));
    };
    s += "  (left " + side(pair.left) + ", right " + side(pair.right) + ")";
    if (pair.size)
        s += pair.size->shape == ranging::ShapeKind::Disc
                 ? "  disc " + fixed(pair.size->widthCm, 2) + " cm"
                 : "  " + fixed(pair.size->widthCm, 2) + " x " + fixed(pair.size->heightCm, 2) +
                       " cm, " + std::to_string(pair.size->verticesCm.size()) + " corners";
    if (actualCm && pair.distanceCm)
        s += "  actual " + fixed(*actualCm, 2) + " cm, error " +
             fixed(ranging::errorPercent(*pair.distanceCm, *actualCm), 2) + " %";
    return s;
}

std::vector<TableRow> tableRows(std::span<const Row> rows, const ranging::DistanceModel& model) {
    std::map<double, std::vector<const Row*>> byActual;
    std::vector<std::vector<const Row*>> unknown;
    for (const Row& r : rows) {
        if (r.actualCm)
            byActual[*r.actualCm].push_back(&r);
        else
            unknown.push_back({&r});
    }

    auto summarizeGroup = [&](std::optional<double> actual, const std::vector<const Row*>& group) {
        TableRow t;
        t.actualCm = actual;
        t.pairs = group.size();
        std::vector<ranging::PairReading> pairs;
        std::vector<double> distances, lefts, rights, lxs, lys, rxs, rys;
        std::size_t inconsistent = 0, tilted = 0;
        for (const Row* r : group) {
            pairs.push_back(r->pair);
            if (!r->pair.distanceCm)
                continue;
            inconsistent += r->pair.status == ranging::Status::Inconsistent ? 1 : 0;
            tilted += r->pair.status == ranging::Status::TooTilted ? 1 : 0;
            distances.push_back(*r->pair.distanceCm);
            const vision::Blob& l = *r->pair.left.blob;
            const vision::Blob& rt = *r->pair.right.blob;
            lefts.push_back(l.area);
            rights.push_back(rt.area);
            lxs.push_back(l.centroid.x);
            lys.push_back(l.centroid.y);
            rxs.push_back(rt.centroid.x);
            rys.push_back(rt.centroid.y);
        }
        t.measured = distances.size();
        if (distances.empty()) {
            t.status = ranging::combine(pairs, model, 1).status;
            return t;
        }
        // The thesis' procedure (Table 4.3 -> 4.4): average the measurements over the
        // repeats, then ask the model about the average pair.
        auto mean = [](const std::vector<double>& v) { return ranging::summarize(v).mean; };
        vision::Blob meanLeft, meanRight;
        meanLeft.area = mean(lefts);
        meanLeft.centroid = {mean(lxs), mean(lys)};
        meanRight.area = mean(rights);
        meanRight.centroid = {mean(rxs), mean(rys)};
        t.leftArea = meanLeft.area;
        t.rightArea = meanRight.area;
        t.meanArea = 0.5 * (meanLeft.area + meanRight.area);
        if (model.usesAreasOnly())
            t.distanceCm = model.distanceCm(meanLeft, meanRight);
        // A model that needs each pair's outline (stereo) has no "mean pair": the mean of the
        // pairs' distances instead (and where the mean pair has no root).
        if (!t.distanceCm)
            t.distanceCm = mean(distances);
        if (actual)
            t.errorPct = ranging::errorPercent(*t.distanceCm, *actual);
        const ranging::Summary spread = ranging::summarize(distances);
        if (spread.n >= 2)
            t.standardErrorCm = spread.standardError;
        t.status = model.span().contains(*t.distanceCm) ? ranging::Status::Ok
                                                        : ranging::Status::OutOfRange;
        if (2 * inconsistent > distances.size())
            t.status = ranging::Status::Inconsistent; // most of its pairs are
        else if (2 * tilted > distances.size())
            t.status = ranging::Status::TooTilted;
        return t;
    };

    std::vector<TableRow> table;
    table.reserve(byActual.size() + unknown.size());
    for (const auto& [actual, group] : byActual)
        table.push_back(summarizeGroup(actual, group));
    for (const auto& group : unknown)
        table.push_back(summarizeGroup(std::nullopt, group));
    return table;
}

TableError tableError(std::span<const TableRow> table) {
    TableError e;
    double sum = 0;
    for (const TableRow& t : table) {
        if (!t.errorPct)
            continue;
        const double magnitude = std::abs(*t.errorPct);
        ++e.rows;
        sum += magnitude;
        if (!e.worstActualCm || magnitude > e.maxPct) {
            e.maxPct = magnitude;
            e.worstActualCm = t.actualCm;
        }
    }
    if (e.rows > 0)
        e.meanPct = sum / static_cast<double>(e.rows);
    return e;
}

void writeTable(std::ostream& out, std::span<const Row> rows, const ranging::DistanceModel& model) {
    const std::vector<TableRow> table = tableRows(rows, model);
    char line[256];
    const char* const header = "%10s %11s %11s %11s %12s %9s %10s %7s  %s\n";
    std::snprintf(line, sizeof line, header, "Actual(cm)", "Left area", "Right area", "Mean area",
                  "Distance(cm)", "Error(%)", "s/sqrt(n)", "n", "status");
    out << line;
    for (const TableRow& t : table) {
        const std::string actual = t.actualCm ? distanceText(*t.actualCm) : std::string("-");
        const std::string count = std::to_string(t.measured) + "/" + std::to_string(t.pairs);
        const std::string status(toString(t.status));
        if (!t.distanceCm) {
            std::snprintf(line, sizeof line, header, actual.c_str(), "-", "-", "-", "-", "-", "-",
                          count.c_str(), status.c_str());
        } else {
            const std::string error = t.errorPct ? fixed(*t.errorPct, 2) : std::string("-");
            const std::string se =
                t.standardErrorCm ? fixed(*t.standardErrorCm, 3) : std::string("-");
            std::snprintf(line, sizeof line, "%10s %11.1f %11.1f %11.1f %12.2f %9s %10s %7s  %s\n",
                          actual.c_str(), t.leftArea, t.rightArea, t.meanArea, *t.distanceCm,
                          error.c_str(), se.c_str(), count.c_str(), status.c_str());
        }
        out << line;
    }
    const TableError e = tableError(table);
    if (e.rows > 0)
        out << "max |error| " << fixed(e.maxPct, 2) << " % (at " << distanceText(*e.worstActualCm)
            << " cm), mean |error| " << fixed(e.meanPct, 2) << " % over " << e.rows
            << " distances; model " << model.name() << methodsOf(rows, model) << "\n";
}

std::vector<SizeRow> sizeRows(std::span<const Row> rows) {
    std::map<std::optional<double>, std::vector<const Row*>> groups;
    for (const Row& r : rows)
        groups[r.actualCm].push_back(&r);
    std::vector<SizeRow> out;
    for (const auto& [actual, group] : groups) {
        SizeRow t;
        t.actualCm = actual;
        t.pairs = group.size();
        std::vector<double> widths, heights;
        for (const Row* r : group) {
            if (r->actualWidthCm)
                t.actualWidthMm = 10 * *r->actualWidthCm;
            if (!r->pair.size)
                continue;
            widths.push_back(10 * r->pair.size->widthCm);
            heights.push_back(10 * r->pair.size->heightCm);
        }
        t.widthMm = ranging::summarize(widths);
        t.heightMm = ranging::summarize(heights);
        for (const double w : widths)
            t.sumSquaresMm2 += (w - t.widthMm.mean) * (w - t.widthMm.mean);
        if (t.actualWidthMm && t.widthMm.n > 0)
            t.errorPct = ranging::errorPercent(t.widthMm.mean, *t.actualWidthMm);
        out.push_back(t);
    }
    return out;
}

void writeSizeTable(std::ostream& out, std::span<const Row> rows) {
    char line[256];
    const char* const header = "%6s %9s %10s %8s %8s %18s %16s %7s %9s\n";
    std::snprintf(line, sizeof line, header, "d(m)", "mean(mm)", "sum sq", "s_x(mm)", "3s_x(mm)",
                  "x(mm)", "height(mm)", "n", "error(%)");
    out << line;
    double worst = -1;
    std::optional<double> worstAt;
    for (const SizeRow& t : sizeRows(rows)) {
        const std::string d = t.actualCm ? fixed(*t.actualCm / 100, 2) : std::string("-");
        const std::string n = std::to_string(t.widthMm.n) + "/" + std::to_string(t.pairs);
        if (t.widthMm.n == 0) {
            std::snprintf(line, sizeof line, header, d.c_str(), "-", "-", "-", "-", "-", "-",
                          n.c_str(), "-");
            out << line;
            continue;
        }
        const std::string x = fixed(t.widthMm.mean, 1) + " +- " + fixed(t.widthMm.standardError, 1);
        const std::string h =
            fixed(t.heightMm.mean, 1) + " +- " + fixed(t.heightMm.standardError, 1);
        const std::string e = t.errorPct ? fixed(*t.errorPct, 2) : std::string("-");
        std::snprintf(line, sizeof line, "%6s %9.1f %10.1f %8.2f %8.2f %18s %16s %7s %9s\n",
                      d.c_str(), t.widthMm.mean, t.sumSquaresMm2, t.widthMm.standardError,
                      t.widthMm.threeSigma, x.c_str(), h.c_str(), n.c_str(), e.c_str());
        out << line;
        if (t.errorPct && std::abs(*t.errorPct) > worst) {
            worst = std::abs(*t.errorPct);
            worstAt = t.actualCm;
        }
    }
    if (worstAt)
        out << "max |width error| " << fixed(worst, 2) << " % (at " << fixed(*worstAt / 100, 2)
            << " m)\n";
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
