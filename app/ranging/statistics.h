// SPDX-License-Identifier: Apache-2.0
// Measurement statistics of repeated readings (robot paper eq. 2-4, thesis eq. 3.3).
#pragma once

#include <cstddef>
#include <span>

namespace rangefinder::ranging {

struct Summary {
    std::size_t n = 0;
    double mean = 0;
    double stddev = 0;        // sample standard deviation s (n - 1); 0 when n < 2
    double standardError = 0; // s / sqrt(n)
    double threeSigma = 0;    // 3 s / sqrt(n), the paper's 3*s_x column
};

// Welford's one-pass mean and variance, stable for values far from zero.
Summary summarize(std::span<const double> values);

// (measured - actual) / actual, in percent (thesis eq. 3.3 times 100). Signed.
double errorPercent(double measured, double actual);

} // namespace rangefinder::ranging
