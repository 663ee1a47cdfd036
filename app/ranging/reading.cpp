// Pair readings from two detections, and their combination over repeats.
#include "app/ranging/reading.h"

#include <algorithm>
#include <map>
#include <vector>

namespace rangefinder::ranging {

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
    r.distanceCm = model.distanceCm(*left.blob, *right.blob);
    if (!r.distanceCm)
        r.status = Status::OutOfRange; // no real root: far outside anything calibrated
    else
        r.status = model.span().contains(*r.distanceCm) ? Status::Ok : Status::OutOfRange;
    return r;
}

Reading combine(std::span<const PairReading> pairs, const DistanceModel& model,
                std::optional<std::size_t> minMeasured) {
    Reading reading;
    reading.pairs = pairs.size();
    std::vector<double> distances, leftAreas, rightAreas;
    std::map<Status, std::size_t> failures;
    for (const PairReading& p : pairs) {
        if (p.distanceCm) {
            distances.push_back(*p.distanceCm);
            leftAreas.push_back(p.left.blob->area);
            rightAreas.push_back(p.right.blob->area);
        } else {
            ++failures[p.status];
        }
    }
    reading.measured = distances.size();
    const std::size_t needed =
        minMeasured.value_or(std::max<std::size_t>(1, (pairs.size() + 1) / 2));
    if (reading.measured > 0 && reading.measured >= needed) {
        reading.distance = summarize(distances);
        reading.leftArea = summarize(leftAreas);
        reading.rightArea = summarize(rightAreas);
        reading.distanceCm = reading.distance.mean;
        reading.status =
            model.span().contains(reading.distance.mean) ? Status::Ok : Status::OutOfRange;
        return reading;
    }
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
