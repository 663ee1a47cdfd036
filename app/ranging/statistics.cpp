// SPDX-License-Identifier: Apache-2.0
// Mean, sample standard deviation, standard error and the thesis' error percentage.
#include "app/ranging/statistics.h"

#include <cmath>

namespace rangefinder::ranging {

Summary summarize(std::span<const double> values) {
    Summary s;
    double m2 = 0;
    for (const double v : values) {
        ++s.n;
        const double delta = v - s.mean;
        s.mean += delta / static_cast<double>(s.n);
        m2 += delta * (v - s.mean);
    }
    if (s.n >= 2) {
        s.stddev = std::sqrt(m2 / static_cast<double>(s.n - 1));
        s.standardError = s.stddev / std::sqrt(static_cast<double>(s.n));
        s.threeSigma = 3 * s.standardError;
    }
    return s;
}

double errorPercent(double measured, double actual) {
    return (measured - actual) / actual * 100;
}

} // namespace rangefinder::ranging
