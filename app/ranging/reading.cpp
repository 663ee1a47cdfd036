// SPDX-License-Identifier: Apache-2.0
// Pair readings from two detections, and their combination over repeats.
#include "app/ranging/reading.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "app/ranging/stereo_calibration.h"

namespace rangefinder::ranging {
namespace {

// The mean of the two cameras' sizes; the left camera's vertices (a polygon's corners do not
// pair up between views of different resolution).
std::optional<ObjectSize> pairSize(const vision::Blob& left, const vision::Blob& right,
                                   const DistanceModel& model, double distanceCm) {
    std::optional<ObjectSize> sizes[2];
    const vision::Blob* blobs[2] = {&left, &right};
    const core::Side sides[2] = {core::Side::Left, core::Side::Right};
    for (int i = 0; i < 2; ++i)
        if (const CameraIntrinsics* camera = model.intrinsics(sides[i]))
            sizes[i] = objectSize(*blobs[i], *camera, distanceCm);
    if (!sizes[0] || !sizes[1])
        return sizes[0] ? sizes[0] : sizes[1];
    ObjectSize s = *sizes[0];
    s.widthCm = 0.5 * (sizes[0]->widthCm + sizes[1]->widthCm);
    s.heightCm = 0.5 * (sizes[0]->heightCm + sizes[1]->heightCm);
    return s;
}

void addMethods(std::string& joined, const std::string& methods) {
    std::size_t start = 0;
    while (start <= methods.size()) {
        const std::size_t end = std::min(methods.find('+', start), methods.size());
        const std::string one = methods.substr(start, end - start);
        std::string bounded = "+" + joined + "+";
        if (!one.empty() && bounded.find("+" + one + "+") == std::string::npos)
            joined += (joined.empty() ? "" : "+") + one;
        start = end + 1;
    }
}

} // namespace

PairReading measurePair(const vision::Detection& left, const vision::Detection& right,
                        const DistanceModel& model) {
    PairReading r;
    r.left = left;
    r.right = right;
    const Status ls = fromTarget(left.status);
    const Status rs = fromTarget(right.status);
    if (ls != Status::Ok || rs != Status::Ok) {
        r.status = moreInformative(ls, rs);
        return r;
    }
    r.areaMean = 0.5 * (left.blob->area + right.blob->area);
    Estimate e = model.estimate(*left.blob, *right.blob);
    r.distanceCm = e.distanceCm;
    r.methods = std::move(e.methods);
    r.leftCm = e.leftCm;
    r.rightCm = e.rightCm;
    if (!r.distanceCm) {
        r.status = Status::OutOfRange; // no real root: far outside anything calibrated
        return r;
    }
    r.uncertaintyCm = e.uncertaintyCm;
    r.method = std::move(e.method);
    r.dropped = std::move(e.dropped);
    r.tiltDeg = e.tiltDeg;
    r.status = !e.consistent ? Status::Inconsistent
               : e.tooTilted ? Status::TooTilted
               : e.inSpan    ? Status::Ok
                             : Status::OutOfRange;
    r.size = pairSize(*left.blob, *right.blob, model, *r.distanceCm);
    return r;
}

Reading combine(std::span<const PairReading> pairs, const DistanceModel& model,
                std::optional<std::size_t> minMeasured) {
    Reading reading;
    reading.pairs = pairs.size();
    std::vector<double> distances, leftAreas, rightAreas, widths, heights, lefts, rights, tilts;
    double sumVariance = 0;
    std::map<Status, std::size_t> failures;
    for (const PairReading& p : pairs) {
        if (p.leftCm)
            lefts.push_back(*p.leftCm);
        if (p.rightCm)
            rights.push_back(*p.rightCm);
        if (p.tiltDeg)
            tilts.push_back(*p.tiltDeg);
        if (p.distanceCm && !withheld(p.status)) {
            for (const std::string& d : p.dropped)
                addMethods(reading.dropped, d);
            distances.push_back(*p.distanceCm);
            leftAreas.push_back(p.left.blob->area);
            rightAreas.push_back(p.right.blob->area);
            if (std::isfinite(p.uncertaintyCm))
                sumVariance += p.uncertaintyCm * p.uncertaintyCm;
            addMethods(reading.method, p.method);
            if (p.size) {
                widths.push_back(p.size->widthCm);
                heights.push_back(p.size->heightCm);
                if (!reading.shape || p.size->shape == ShapeKind::Polygon)
                    reading.shape = p.size->shape;
            }
        } else {
            ++failures[p.status];
        }
    }
    reading.measured = distances.size();
    reading.leftCm = summarize(lefts);
    reading.rightCm = summarize(rights);
    reading.tiltDeg = summarize(tilts);
    const std::size_t needed =
        minMeasured.value_or(std::max<std::size_t>(1, (pairs.size() + 1) / 2));
    if (reading.measured > 0 && reading.measured >= needed) {
        reading.distance = summarize(distances);
        reading.leftArea = summarize(leftAreas);
        reading.rightArea = summarize(rightAreas);
        reading.widthCm = summarize(widths);
        reading.heightCm = summarize(heights);
        reading.distanceCm = reading.distance.mean;
        const auto n = static_cast<double>(reading.measured);
        reading.uncertaintyCm =
            std::max(reading.distance.standardError, std::sqrt(sumVariance / n) / std::sqrt(n));
        reading.status =
            model.span().contains(reading.distance.mean) ? Status::Ok : Status::OutOfRange;
        return reading;
    }
    reading.method.clear();
    reading.dropped.clear();
    reading.shape.reset();
    std::size_t best = 0;
    for (const auto& [status, count] : failures)
        if (count > best || (count == best && moreInformative(reading.status, status) == status)) {
            best = count;
            reading.status = status;
        }
    if (failures.empty() && reading.measured > 0)
        reading.status = Status::OutOfRange;
    return reading;
}

} // namespace rangefinder::ranging
