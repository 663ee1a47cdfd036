// The interface every distance model implements: one stereo pair's blobs -> a distance.
#pragma once

#include <optional>
#include <string_view>

#include "app/vision/target.h"

namespace rangefinder::ranging {

// The distances a model was calibrated on; readings outside are flagged out of range.
struct Span {
    double minCm = 25;
    double maxCm = 50;

    bool contains(double cm) const { return cm >= minCm && cm <= maxCm; }
};

class DistanceModel {
public:
    virtual ~DistanceModel() = default;

    // A short name for logs and JSON ("thesis_cubic", ...).
    virtual std::string_view name() const = 0;
    virtual Span span() const = 0;

    // The distance, in cm, to a target measured as `left` and `right` in one stereo pair;
    // nullopt when the model has no answer for these measurements (no real root).
    virtual std::optional<double> distanceCm(const vision::Blob& left,
                                             const vision::Blob& right) const = 0;
};

} // namespace rangefinder::ranging
