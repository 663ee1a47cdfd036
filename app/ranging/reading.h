// SPDX-License-Identifier: Apache-2.0
// One stereo pair -> a pair reading; repeated pairs -> one reading with its spread.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/ranging/model.h"
#include "app/ranging/outline.h"
#include "app/ranging/statistics.h"
#include "app/ranging/status.h"
#include "app/vision/target.h"

namespace rangefinder::ranging {

struct PairReading {
    Status status = Status::NoTarget;
    vision::Detection left, right;
    double areaMean = 0;                   // the virtual centre camera; 0 unless both measured
    std::optional<double> distanceCm;      // the model's root, also when out of range
    double uncertaintyCm = 0;              // one standard deviation of distanceCm (0 without one)
    std::string method;                    // the methods that made distanceCm, joined by '+'
    std::vector<MethodEstimate> methods;   // each method's own answer, used or not
    std::vector<std::string> dropped;      // methods the agreeing majority left out
    std::optional<double> leftCm, rightCm; // each camera's own distance, when the model has one
    // The target's size, when the model knows the cameras' intrinsics (stereo calibration):
    // the mean of what the two cameras see.
    std::optional<ObjectSize> size;
    // The disc's tilt (degrees from facing the rig), when the model sees it (disc_pose.h); above
    // `[ranging] max_tilt_deg` the pair is too_tilted (its distance kept).
    std::optional<double> tiltDeg;
};

// Both sides measured -> the model's distance: inconsistent when its methods (or the two
// cameras) disagree beyond their uncertainties, too_tilted when the disc is turned beyond what
// the model trusts, else ok or out_of_range by whether its methods were inside their spans;
// otherwise the more informative of the two sides' failures.
PairReading measurePair(const vision::Detection& left, const vision::Detection& right,
                        const DistanceModel& model);

struct Reading {
    Status status = Status::NoTarget;
    std::size_t pairs = 0;    // pairs looked at
    std::size_t measured = 0; // pairs that gave a distance the cameras agree on
    Summary distance;         // over the measured pairs
    Summary leftArea, rightArea;
    // Each camera's own distance over every pair that had one, inconsistent ones included:
    // what an inconsistent reading shows instead of a distance.
    Summary leftCm, rightCm;
    Summary tiltDeg;     // over every pair that had a tilt, too_tilted ones included
    std::string dropped; // every method a measured pair left out, joined by '+'

    std::optional<double> distanceCm; // distance.mean when measured > 0
    // The larger of s / sqrt(n) and the pairs' RMS uncertainty / sqrt(n): the mean's standard
    // deviation, by the scatter seen or by what the model says of each pair.
    double uncertaintyCm = 0;
    std::string method; // every method any measured pair used, joined by '+'
    // The object's width and height over the pairs that had a size (robot paper eq. 2-4).
    std::optional<ShapeKind> shape;
    Summary widthCm, heightCm;
};

// Combines repeated pairs of one aim. The reading is measured when at least `minMeasured`
// pairs (default: half, at least one) gave a distance that is not withheld (inconsistent,
// too_tilted); its status is then ok or out_of_range by the mean. Otherwise it is the commonest
// failure among the pairs (inconsistent and too_tilted among them).
Reading combine(std::span<const PairReading> pairs, const DistanceModel& model,
                std::optional<std::size_t> minMeasured = std::nullopt);

} // namespace rangefinder::ranging
