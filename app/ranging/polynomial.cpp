// SPDX-License-Identifier: Apache-2.0
// Safeguarded Newton root finding on the monotonic pieces of a cubic.
#include "app/ranging/polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace rangefinder::ranging {
namespace {

// Real roots of a x^2 + b x + c, ascending, without the cancellation of the school formula.
std::vector<double> quadraticRoots(double a, double b, double c) {
    if (a == 0) {
        if (b == 0)
            return {};
        return {-c / b};
    }
    const double disc = b * b - 4 * a * c;
    if (disc < 0)
        return {};
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    std::vector<double> roots;
    if (q != 0)
        roots = {q / a, c / q};
    else
        roots = {0.0};
    std::sort(roots.begin(), roots.end());
    roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
    return roots;
}

// Root of f in [lo, hi] where f(lo) and f(hi) have opposite signs (or one is zero).
double bracketedRoot(const Cubic& p, double y, double lo, double hi) {
    auto f = [&](double x) { return p(x) - y; };
    double flo = f(lo);
    if (flo == 0)
        return lo;
    if (f(hi) == 0)
        return hi;
    double x = 0.5 * (lo + hi);
    for (int i = 0; i < 200; ++i) {
        const double fx = f(x);
        if (fx == 0)
            return x;
        if ((fx < 0) == (flo < 0)) {
            lo = x;
            flo = fx;
        } else {
            hi = x;
        }
        const double d = p.derivative(x);
        double next = d != 0 ? x - fx / d : lo - 1; // force bisection when flat
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (std::abs(next - x) <= 4 * std::numeric_limits<double>::epsilon() * std::abs(x) ||
            hi - lo <= std::numeric_limits<double>::min())
            return next;
        x = next;
    }
    return x;
}

// Walks outward from `from` (direction -1 or +1) until p(x) - y changes sign.
std::optional<double> expandBracket(const Cubic& p, double y, double from, int direction) {
    const bool startBelow = p(from) - y < 0;
    double step = std::max(1.0, std::abs(from));
    for (int i = 0; i < 1100; ++i) {
        const double x = from + direction * step;
        if (!std::isfinite(x))
            return std::nullopt;
        const double fx = p(x) - y;
        if (fx == 0 || (fx < 0) != startBelow)
            return x;
        step *= 2;
    }
    return std::nullopt;
}

} // namespace

std::vector<double> solve(const Cubic& p, double y) {
    if (!std::isfinite(y))
        return {};
    // Critical points split the line into monotonic pieces.
    std::vector<double> cuts = quadraticRoots(3 * p.c[3], 2 * p.c[2], p.c[1]);
    if (p.c[3] == 0 && p.c[2] == 0 && p.c[1] == 0)
        return {}; // a constant has no single root worth reporting
    std::vector<double> roots;
    auto consider = [&](double lo, double hi) {
        const double flo = p(lo) - y, fhi = p(hi) - y;
        if ((flo <= 0 && fhi >= 0) || (flo >= 0 && fhi <= 0))
            roots.push_back(bracketedRoot(p, y, lo, hi));
    };
    const double first = cuts.empty() ? 0.0 : cuts.front();
    const double last = cuts.empty() ? 0.0 : cuts.back();
    if (auto lo = expandBracket(p, y, first, -1))
        consider(*lo, first);
    for (size_t i = 0; i + 1 < cuts.size(); ++i)
        consider(cuts[i], cuts[i + 1]);
    if (auto hi = expandBracket(p, y, last, +1))
        consider(last, *hi);
    std::sort(roots.begin(), roots.end());
    // A root sitting exactly on a cut is found from both sides.
    roots.erase(std::unique(roots.begin(), roots.end(),
                            [](double a, double b) {
                                return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
                            }),
                roots.end());
    return roots;
}

} // namespace rangefinder::ranging
