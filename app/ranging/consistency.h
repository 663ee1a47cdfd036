// SPDX-License-Identifier: Apache-2.0
// The one consistency rule: do independent distance estimates of one pair agree?
#pragma once

#include <span>
#include <string>
#include <vector>

#include "app/ranging/model.h"

namespace rangefinder::ranging {

// `[ranging] consistency_sigma`'s default: two estimates disagree when they are more than
// three combined standard deviations apart.
inline constexpr double kDefaultConsistencySigma = 3.0;

struct ConsistencyVerdict {
    bool consistent = true;
    std::vector<std::size_t> kept;    // indices into the estimates: the agreeing majority
    std::vector<std::size_t> dropped; // the ones left out (empty when not consistent)
};

// Two estimates agree when |d1 - d2| <= thresholdSigma * sqrt(s1^2 + s2^2 + m1^2 + m2^2)
// (s: each one's sigma, m: its model term, what the method cannot see). The verdict keeps the
// largest set of estimates that all agree with each other when it is the only set of that
// size and it holds more than half of the groups; the rest are dropped. A group is estimates
// that share a way of failing (`groups[i]`, e.g. both cameras' area methods read the blob's
// area, so a saturated disc fools both alike): two of one kind do not outvote one of another.
// Without `groups` each estimate is its own. No such set (two that disagree, three that all
// do, two area methods against stereo): not consistent, nothing kept. One estimate (or none)
// is consistent.
struct ConsistencyRule {
    double thresholdSigma = kDefaultConsistencySigma;

    bool agree(const MethodEstimate& a, const MethodEstimate& b) const;
    ConsistencyVerdict check(std::span<const MethodEstimate> estimates,
                             std::span<const int> groups = {}) const;
};

} // namespace rangefinder::ranging
