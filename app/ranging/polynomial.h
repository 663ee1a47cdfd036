// SPDX-License-Identifier: Apache-2.0
// Real roots of polynomials up to degree three, found by bracketing on monotonic pieces.
#pragma once

#include <array>
#include <vector>

namespace rangefinder::ranging {

// c[0] + c[1] x + c[2] x^2 + c[3] x^3
struct Cubic {
    std::array<double, 4> c{};

    double operator()(double x) const { return ((c[3] * x + c[2]) * x + c[1]) * x + c[0]; }
    double derivative(double x) const { return (3 * c[3] * x + 2 * c[2]) * x + c[1]; }
};

// Every real x with p(x) == y, ascending. The real line is split at the real roots of p'
// into pieces on which p is monotonic; each piece whose ends straddle y is searched with
// Newton steps kept inside a shrinking bracket (bisection when Newton would leave it), to
// full double precision. Unbounded pieces are bracketed by doubling steps outward.
std::vector<double> solve(const Cubic& p, double y);

} // namespace rangefinder::ranging
