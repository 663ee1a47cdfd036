// SPDX-License-Identifier: Apache-2.0
// Halfway crossings of the linear-light brightness around the target, to a fraction of a pixel.
#include "app/vision/edge.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>

namespace rangefinder::vision {
namespace {

// sRGB 8-bit code -> linear light, 0..1.
const std::array<float, 256>& linearLut() {
    static const std::array<float, 256> lut = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) {
            const double c = i / 255.0;
            t[i] =
                static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
        }
        return t;
    }();
    return lut;
}

constexpr float kMinContrast = 0.05f; // of green + blue, 0..2: below it there is no edge to fit

// The target's bit rows dilated to nearPx and on to ringPx.
void bitZones(const cv::Mat& target, int erosionRadiusPx, EdgeBuffers& b) {
    const EdgeReach reach = edgeReach(erosionRadiusPx);
    b.inside.resize(target.cols, target.rows);
    for (int y = 0; y < target.rows; ++y)
        packRow(target.ptr<std::uint8_t>(y), target.cols, b.inside.row(y));
    dilate(b.inside, reach.nearPx, b.near, b.scratch);
    dilate(b.near, reach.ringPx - reach.nearPx, b.reach, b.scratch);
}

// Adds (sign 1) or takes away (-1) row y's ring pixels to the sums down the columns.
void addRingRow(EdgeBuffers& b, const cv::Mat& value, int y, double sign) {
    const std::uint64_t* ring = b.ring.row(y);
    const auto* v = value.ptr<float>(y);
    for (int w = 0; w < b.ring.words(); ++w)
        for (std::uint64_t bits = ring[w]; bits != 0; bits &= bits - 1) {
            const int x = 64 * w + std::countr_zero(bits);
            b.columnSum[x] += sign * double(v[x]);
            b.columnCount[x] += sign;
        }
}

// out[x] = the sum of column[x - half .. x + half] (within the row) for x in [from, to), by a
// running sum.
void rowSums(const std::vector<double>& column, int half, int from, int to, float* out) {
    const int w = int(column.size());
    double sum = 0;
    for (int x = std::max(0, from - half); x < std::min(w, from + half); ++x)
        sum += column[x];
    for (int x = from; x < to; ++x) {
        if (x + half < w)
            sum += column[x + half];
        out[x] = static_cast<float>(sum);
        if (x - half >= 0)
            sum -= column[x - half];
    }
}

// The window sums of the ring: the few ring pixels of each row added to sums down the
// columns as the window comes to them and taken away as it leaves, then running sums along
// the row where the window holds a ring pixel (the ring dilated by half a window); 0 elsewhere.
// In double they are exact whatever the order (so equal to boxFilter's): every value is a
// float of at least 2^-12 or 0 (a sum of two linear-light values) and a window's sum stays
// under 2^18 even for the largest erosion the settings allow: 53 bits, a double's.
void sparseRingSums(const cv::Mat& value, int window, EdgeBuffers& b) {
    const int half = window / 2, w = value.cols, h = value.rows;
    dilate(b.ring, half, b.windowed, b.scratch);
    b.columnSum.assign(std::size_t(w), 0.0);
    b.columnCount.assign(std::size_t(w), 0.0);
    for (int y = 0; y < std::min(half, h); ++y)
        addRingRow(b, value, y, 1);
    b.sum.create(value.size(), CV_32F);
    b.count.create(value.size(), CV_32F);
    b.sum.setTo(0);
    b.count.setTo(0);
    for (int y = 0; y < h; ++y) {
        if (y + half < h)
            addRingRow(b, value, y + half, 1);
        forEachRun(b.windowed.row(y), b.windowed.words(), w, [&](int from, int to) {
            rowSums(b.columnSum, half, from, to, b.sum.ptr<float>(y));
            rowSums(b.columnCount, half, from, to, b.count.ptr<float>(y));
        });
        if (y - half >= 0)
            addRingRow(b, value, y - half, -1);
    }
}

// Linear light of green + blue at every pixel of the region.
void linearValues(const cv::Mat& bgr, cv::Mat& value) {
    const auto& lut = linearLut();
    value.create(bgr.size(), CV_32F);
    for (int y = 0; y < bgr.rows; ++y) {
        const auto* px = bgr.ptr<cv::Vec3b>(y);
        auto* v = value.ptr<float>(y);
        for (int x = 0; x < bgr.cols; ++x)
            v[x] = lut[px[x][0]] + lut[px[x][1]];
    }
}

// The mean of `value` over the set pixels of `mask`; false when there are none.
bool meanOver(const cv::Mat& value, const BitMask& mask, float& mean) {
    double sum = 0;
    long count = 0;
    for (int y = 0; y < value.rows; ++y) {
        const auto* v = value.ptr<float>(y);
        const std::uint64_t* m = mask.row(y);
        for (int w = 0; w < mask.words(); ++w)
            for (std::uint64_t bits = m[w]; bits != 0; bits &= bits - 1)
                sum += v[64 * w + std::countr_zero(bits)];
        for (int w = 0; w < mask.words(); ++w)
            count += std::popcount(m[w]);
    }
    if (count == 0)
        return false;
    mean = static_cast<float>(sum / double(count));
    return true;
}

// The share of `mask`'s pixels whose green or blue is at the top code.
float clippedShare(const cv::Mat& bgr, const BitMask& mask) {
    long clipped = 0, count = 0;
    for (int y = 0; y < bgr.rows; ++y) {
        const auto* px = bgr.ptr<cv::Vec3b>(y);
        const std::uint64_t* m = mask.row(y);
        for (int w = 0; w < mask.words(); ++w)
            for (std::uint64_t bits = m[w]; bits != 0; bits &= bits - 1, ++count) {
                const cv::Vec3b& p = px[64 * w + std::countr_zero(bits)];
                clipped += p[0] == 255 || p[1] == 255;
            }
    }
    return count > 0 ? static_cast<float>(double(clipped) / double(count)) : 0.0f;
}

// Coverage by the target: 1 inside, 0 around it, 0.5 on the edge (stored less 0.5), where
// `out` is the surroundings' local level. b.positive marks where it is >= 0.
float coverage(float v, float sum, float count, float around, float scale) {
    const float out = count > 0.5f ? sum / count : around;
    return (out - v) / (out * scale) - 0.5f;
}

void coverageRows(cv::Mat& value, float around, float scale, EdgeBuffers& b) {
    b.positive.resize(value.cols, value.rows);
    for (int y = 0; y < value.rows; ++y) {
        auto* v = value.ptr<float>(y);
        const float* sum = b.sum.ptr<float>(y);
        const float* count = b.count.ptr<float>(y);
        std::uint64_t* positive = b.positive.row(y);
        std::fill(positive, positive + b.positive.words(), 0);
        int x = 0;
#if CV_SIMD128
        const cv::v_float32x4 half = cv::v_setall_f32(0.5f), zero = cv::v_setzero_f32(),
                              out0 = cv::v_setall_f32(around), k = cv::v_setall_f32(scale);
        for (; x + 4 <= value.cols; x += 4) { // the same float operations, four at a time
            const cv::v_float32x4 s = cv::v_load(sum + x), c = cv::v_load(count + x);
            const cv::v_float32x4 out = cv::v_select(c > half, s / c, out0);
            const cv::v_float32x4 r = (out - cv::v_load(v + x)) / (out * k) - half;
            cv::v_store(v + x, r);
            positive[x / 64] |= std::uint64_t(unsigned(cv::v_signmask(r >= zero))) << (x % 64);
        }
#endif
        for (; x < value.cols; ++x) {
            v[x] = coverage(v[x], sum[x], count[x], around, scale);
            positive[x / 64] |= std::uint64_t(v[x] >= 0) << (x % 64);
        }
    }
}

// The crossings of 0 between two near pixels side by side or one above the other, in rows
// then columns, each pixel's pair to the right before its pair below.
void crossings(const cv::Mat& coverage, cv::Point origin, const EdgeBuffers& b, Edge& edge) {
    const int w = coverage.cols, h = coverage.rows, words = b.near.words();
    // The coverage's gradient at a pixel, by central differences inside the region.
    auto gradient = [&](int x, int y) {
        auto at = [&](int xx, int yy) {
            return coverage.at<float>(std::clamp(yy, 0, h - 1), std::clamp(xx, 0, w - 1));
        };
        return cv::Point2f(at(x + 1, y) - at(x - 1, y), at(x, y + 1) - at(x, y - 1));
    };
    auto crossing = [&](float a, float c, int x, int y, int dx, int dy) {
        const float t = a / (a - c);
        edge.points.emplace_back(static_cast<float>(origin.x + x) + t * static_cast<float>(dx),
                                 static_cast<float>(origin.y + y) + t * static_cast<float>(dy));
        const cv::Point2f g = (1 - t) * gradient(x, y) + t * gradient(x + dx, y + dy);
        const float norm = std::hypot(g.x, g.y);
        edge.normals.push_back(norm > 0 ? -g / norm : cv::Point2f(0, 0));
    };
    for (int y = 0; y < h; ++y) {
        const std::uint64_t *near = b.near.row(y), *pos = b.positive.row(y);
        const bool last = y + 1 == h;
        const auto* v = coverage.ptr<float>(y);
        for (int i = 0; i < words; ++i) {
            const std::uint64_t nextNear = near[i] >> 1 | (i + 1 < words ? near[i + 1] << 63 : 0);
            const std::uint64_t nextPos = pos[i] >> 1 | (i + 1 < words ? pos[i + 1] << 63 : 0);
            const std::uint64_t right = near[i] & nextNear & (pos[i] ^ nextPos);
            const std::uint64_t below =
                last ? 0 : near[i] & b.near.row(y + 1)[i] & (pos[i] ^ b.positive.row(y + 1)[i]);
            for (std::uint64_t any = right | below; any != 0; any &= any - 1) {
                const int x = 64 * i + std::countr_zero(any);
                if ((right >> (x % 64)) & 1)
                    crossing(v[x], v[x + 1], x, y, 1, 0);
                if ((below >> (x % 64)) & 1)
                    crossing(v[x], coverage.ptr<float>(y + 1)[x], x, y, 0, 1);
            }
        }
    }
}

} // namespace

const EdgePrimitives kFastEdgePrimitives{bitZones, sparseRingSums};

EdgeReach edgeReach(int erosionRadiusPx) {
    return {erosionRadiusPx + 3, erosionRadiusPx + 6, 2 * (erosionRadiusPx + 7) + 1};
}

cv::Rect edgeRegion(cv::Rect box, int erosionRadiusPx, cv::Size frame) {
    const int reach = edgeReach(erosionRadiusPx).windowPx / 2;
    return cv::Rect(box.x - reach, box.y - reach, box.width + 2 * reach, box.height + 2 * reach) &
           cv::Rect({0, 0}, frame);
}

Edge subpixelEdge(const cv::Mat& bgr, const cv::Mat& target, cv::Point origin, int erosionRadiusPx,
                  EdgeBuffers& b, const EdgePrimitives& primitives) {
    Edge edge;
    if (bgr.type() != CV_8UC3 || target.type() != CV_8U || bgr.size() != target.size())
        return edge;
    primitives.zones(target, erosionRadiusPx, b);
    b.ring.resize(target.cols, target.rows);
    for (int y = 0; y < target.rows; ++y)
        for (int i = 0; i < b.ring.words(); ++i)
            b.ring.row(y)[i] = b.reach.row(y)[i] & ~b.near.row(y)[i];
    linearValues(bgr, b.value);
    float inside = 0, around = 0;
    if (!meanOver(b.value, b.inside, inside) || !meanOver(b.value, b.ring, around) ||
        std::abs(around - inside) < kMinContrast)
        return edge;
    edge.clippedShare = clippedShare(bgr, b.ring);
    // The light is not even (a gradient across the scene, the lens' vignetting): 6 % across a
    // 1 m board at 2 m, which would tilt its edges by half a pixel. Light scales the target
    // and its surroundings alike, so the surroundings' local level (the ring's mean within
    // the window) and the global ratio of inside to around give both local levels.
    const float ratio = inside / around;
    primitives.ringSums(b.value, edgeReach(erosionRadiusPx).windowPx, b);
    coverageRows(b.value, around, 1 - ratio, b);
    crossings(b.value, origin, b, edge);
    return edge;
}

} // namespace rangefinder::vision
