// SPDX-License-Identifier: Apache-2.0
// The consistency rule: pairwise agreement, then the unique agreeing majority.
#include "app/ranging/consistency.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace rangefinder::ranging {
namespace {

// More estimates than this are not searched for a majority (a pair has three or four).
constexpr std::size_t kMaxEstimates = 16;

bool allAgree(std::uint32_t set, const std::vector<std::uint32_t>& agreeing) {
    for (std::size_t i = 0; i < agreeing.size(); ++i)
        if (((set >> i) & 1u) != 0 && (set & ~agreeing[i]) != 0)
            return false;
    return true;
}

// How many distinct groups the estimates in `set` (all of them: ~0u) belong to.
std::size_t groupsIn(std::uint32_t set, std::size_t n, std::span<const int> groups) {
    std::vector<int> seen;
    for (std::size_t i = 0; i < n; ++i) {
        const int g = groups.empty() ? static_cast<int>(i) : groups[i];
        if (((set >> i) & 1u) != 0 && std::find(seen.begin(), seen.end(), g) == seen.end())
            seen.push_back(g);
    }
    return seen.size();
}

} // namespace

bool ConsistencyRule::agree(const MethodEstimate& a, const MethodEstimate& b) const {
    const double spread =
        std::sqrt(a.uncertaintyCm * a.uncertaintyCm + b.uncertaintyCm * b.uncertaintyCm +
                  a.modelTermCm * a.modelTermCm + b.modelTermCm * b.modelTermCm);
    return std::abs(a.distanceCm - b.distanceCm) <= thresholdSigma * spread;
}

ConsistencyVerdict ConsistencyRule::check(std::span<const MethodEstimate> estimates,
                                          std::span<const int> groups) const {
    ConsistencyVerdict v;
    const std::size_t n = estimates.size();
    if (n > kMaxEstimates || (!groups.empty() && groups.size() != n)) {
        v.consistent = false;
        return v;
    }
    // agreeing[i]: the set of estimates estimate i agrees with, itself included.
    std::vector<std::uint32_t> agreeing(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            if (i == j || agree(estimates[i], estimates[j]))
                agreeing[i] |= 1u << j;
    std::uint32_t best = 0;
    int bestSize = 0, ofBestSize = 0;
    for (std::uint32_t set = 1; set < (1u << n); ++set) {
        const int size = std::popcount(set);
        if (size < bestSize || !allAgree(set, agreeing))
            continue;
        ofBestSize = size == bestSize ? ofBestSize + 1 : 1;
        if (size > bestSize)
            best = set;
        bestSize = size;
    }
    if (n > 0 && (ofBestSize != 1 || 2 * groupsIn(best, n, groups) <= groupsIn(~0u, n, groups))) {
        v.consistent = false;
        return v;
    }
    for (std::size_t i = 0; i < n; ++i)
        (((best >> i) & 1u) != 0 ? v.kept : v.dropped).push_back(i);
    return v;
}

} // namespace rangefinder::ranging
