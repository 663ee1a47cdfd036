// SPDX-License-Identifier: Apache-2.0
// Halfway crossings of the linear-light brightness around the target, to a fraction of a pixel.
#include "app/vision/edge.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/imgproc.hpp>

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

} // namespace

Edge subpixelEdge(const cv::Mat& bgr, const cv::Mat& labels, int label, cv::Rect box,
                  int erosionRadiusPx, EdgeBuffers& b) {
    Edge edge;
    if (bgr.type() != CV_8UC3 || bgr.size() != labels.size())
        return edge;
    // The halfway line lies a pixel or two beyond the un-eroded mask's edge (more at the ends
    // of a thin bar), which is erosionRadiusPx beyond the eroded one; the surroundings are
    // sampled a little farther.
    const float nearPx = static_cast<float>(erosionRadiusPx + 3);
    const float ringFrom = nearPx + 1, ringTo = nearPx + 3;
    const int reach = static_cast<int>(ringTo) + 1;
    const cv::Rect roi =
        cv::Rect(box.x - reach, box.y - reach, box.width + 2 * reach, box.height + 2 * reach) &
        cv::Rect(0, 0, bgr.cols, bgr.rows);
    cv::compare(labels(roi), label, b.outside, cv::CMP_NE);
    // Chessboard distance (what a square kernel's erosion moves) to the eroded target.
    cv::distanceTransform(b.outside, b.distance, cv::DIST_C, 3, CV_32F);

    const auto& lut = linearLut();
    b.value.create(roi.size(), CV_32F);
    double inSum = 0, ringSum = 0;
    int inCount = 0, ringCount = 0;
    for (int y = 0; y < roi.height; ++y) {
        const auto* px = bgr.ptr<cv::Vec3b>(roi.y + y) + roi.x;
        const float* dist = b.distance.ptr<float>(y);
        float* v = b.value.ptr<float>(y);
        for (int x = 0; x < roi.width; ++x) {
            v[x] = lut[px[x][0]] + lut[px[x][1]];
            if (dist[x] == 0) {
                inSum += v[x];
                ++inCount;
            } else if (dist[x] >= ringFrom && dist[x] <= ringTo) {
                ringSum += v[x];
                ++ringCount;
            }
        }
    }
    if (inCount == 0 || ringCount == 0)
        return edge;
    const float inside = static_cast<float>(inSum / inCount);
    const float around = static_cast<float>(ringSum / ringCount);
    if (std::abs(around - inside) < kMinContrast)
        return edge;
    // The light is not even (a gradient across the scene, the lens' vignetting): 6 % across a
    // 1 m board at 2 m, which would tilt its edges by half a pixel. Light scales the target
    // and its surroundings alike, so the surroundings' local level (the ring's mean within
    // `window` pixels) and the global ratio of inside to around give both local levels.
    const float ratio = inside / around;
    const int window = 2 * reach + 1;
    b.ring.create(roi.size(), CV_32F);
    for (int y = 0; y < roi.height; ++y) {
        const float* dist = b.distance.ptr<float>(y);
        float* r = b.ring.ptr<float>(y);
        for (int x = 0; x < roi.width; ++x)
            r[x] = dist[x] >= ringFrom && dist[x] <= ringTo ? 1.0f : 0.0f;
    }
    cv::multiply(b.ring, b.value, b.ringValue);
    cv::boxFilter(b.ringValue, b.ringValue, CV_32F, {window, window}, {-1, -1}, false,
                  cv::BORDER_CONSTANT);
    cv::boxFilter(b.ring, b.ring, CV_32F, {window, window}, {-1, -1}, false, cv::BORDER_CONSTANT);
    // Coverage by the target: 1 inside, 0 around it, 0.5 on the edge (stored less 0.5).
    for (int y = 0; y < roi.height; ++y) {
        float* v = b.value.ptr<float>(y);
        const float* sum = b.ringValue.ptr<float>(y);
        const float* count = b.ring.ptr<float>(y);
        for (int x = 0; x < roi.width; ++x) {
            const float out = count[x] > 0.5f ? sum[x] / count[x] : around;
            v[x] = (out - v[x]) / (out * (1 - ratio)) - 0.5f;
        }
    }

    // The coverage's gradient at a pixel, by central differences inside the ROI.
    auto gradient = [&](int x, int y) {
        auto at = [&](int xx, int yy) {
            return b.value.at<float>(std::clamp(yy, 0, roi.height - 1),
                                     std::clamp(xx, 0, roi.width - 1));
        };
        return cv::Point2f(at(x + 1, y) - at(x - 1, y), at(x, y + 1) - at(x, y - 1));
    };
    auto crossing = [&](float a, float c, int x, int y, int dx, int dy) {
        if ((a >= 0) == (c >= 0))
            return;
        const float t = a / (a - c);
        edge.points.emplace_back(static_cast<float>(roi.x + x) + t * static_cast<float>(dx),
                                 static_cast<float>(roi.y + y) + t * static_cast<float>(dy));
        const cv::Point2f g = (1 - t) * gradient(x, y) + t * gradient(x + dx, y + dy);
        const float norm = std::hypot(g.x, g.y);
        edge.normals.push_back(norm > 0 ? -g / norm : cv::Point2f(0, 0));
    };
    for (int y = 0; y < roi.height; ++y) {
        const float* v = b.value.ptr<float>(y);
        const float* d = b.distance.ptr<float>(y);
        const float* vNext = y + 1 < roi.height ? b.value.ptr<float>(y + 1) : nullptr;
        const float* dNext = y + 1 < roi.height ? b.distance.ptr<float>(y + 1) : nullptr;
        for (int x = 0; x < roi.width; ++x) {
            if (d[x] > nearPx)
                continue;
            if (x + 1 < roi.width && d[x + 1] <= nearPx)
                crossing(v[x], v[x + 1], x, y, 1, 0);
            if (vNext && dNext[x] <= nearPx)
                crossing(v[x], vNext[x], x, y, 0, 1);
        }
    }
    return edge;
}

} // namespace rangefinder::vision
