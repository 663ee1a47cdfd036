// SPDX-License-Identifier: Apache-2.0
// A seeded random source whose numbers are the same on every platform and library version.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace rangefinder::render {

// std::mt19937_64's output is fixed by the standard, but std::*_distribution is not: libstdc++
// and libc++ (and their versions) may turn the same bits into different numbers. So the
// distributions are written out here.
class Prng {
public:
    explicit Prng(std::uint64_t seed) : engine_(seed) {}

    // Uniform on [0, 1) with 53 random bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

    // Standard normal, Box-Muller; the second value of each pair is kept for the next call.
    double normal() {
        if (spare_) {
            spare_ = false;
            return spareValue_;
        }
        const double u1 = 1.0 - uniform(); // (0, 1]: log is finite
        const double u2 = uniform();
        const double r = std::sqrt(-2.0 * std::log(u1));
        spareValue_ = r * std::sin(2 * std::numbers::pi * u2);
        spare_ = true;
        return r * std::cos(2 * std::numbers::pi * u2);
    }

    std::uint64_t next() { return engine_(); }

private:
    std::mt19937_64 engine_;
    bool spare_ = false;
    double spareValue_ = 0;
};

// SplitMix64: derives independent seeds (one per camera, one for the jitter) from one seed, so
// rendering only the left view gives the same left image as rendering both.
inline std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

} // namespace rangefinder::render
