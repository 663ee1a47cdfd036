// SPDX-License-Identifier: Apache-2.0
// Circle fit, the robot paper's polygon steps, vertex refinement and the object's size.
#include "app/ranging/outline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <opencv2/core.hpp>

#include "app/ranging/stereo_calibration.h"

namespace rangefinder::ranging {
namespace {

double cross(const cv::Point2d& a, const cv::Point2d& b) {
    return a.x * b.y - a.y * b.x;
}

// Distance of p from the line through a and b.
double lineDistance(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
    const cv::Point2d d = b - a;
    const double len = std::hypot(d.x, d.y);
    return len > 0 ? std::abs(cross(d, p - a)) / len : std::hypot(p.x - a.x, p.y - a.y);
}

// Distance of p from the segment a-b.
double segmentDistance(const cv::Point2d& p, const cv::Point2d& a, const cv::Point2d& b) {
    const cv::Point2d d = b - a;
    const double len2 = d.dot(d);
    const double s = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return cv::norm(p - (a + s * d));
}

cv::Point2d meanOf(std::span<const cv::Point2d> points) {
    cv::Point2d mean(0, 0);
    for (const auto& p : points)
        mean += p;
    return mean * (1.0 / static_cast<double>(points.size()));
}

struct Line {
    cv::Point2d point, direction; // direction has unit length
};

// Total least squares: the line through the mean along the principal axis of the points.
std::optional<Line> fitLine(std::span<const cv::Point2d> points) {
    if (points.size() < 3)
        return std::nullopt;
    const cv::Point2d mean = meanOf(points);
    double sxx = 0, sxy = 0, syy = 0;
    for (const auto& p : points) {
        const cv::Point2d d = p - mean;
        sxx += d.x * d.x;
        sxy += d.x * d.y;
        syy += d.y * d.y;
    }
    const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
    return Line{mean, {std::cos(angle), std::sin(angle)}};
}

std::optional<cv::Point2d> intersect(const Line& a, const Line& b) {
    const double den = cross(a.direction, b.direction);
    if (std::abs(den) < 0.2) // closer than about 12 degrees: the corner is not well defined
        return std::nullopt;
    const double s = cross(b.point - a.point, b.direction) / den;
    return a.point + s * a.direction;
}

} // namespace

std::vector<cv::Point2d> convexHull(std::span<const cv::Point2d> points) {
    std::vector<cv::Point2d> p(points.begin(), points.end());
    std::sort(p.begin(), p.end(), [](const cv::Point2d& a, const cv::Point2d& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    p.erase(std::unique(p.begin(), p.end()), p.end());
    if (p.size() < 3)
        return p;
    std::vector<cv::Point2d> hull(2 * p.size());
    std::size_t k = 0;
    auto turn = [&](const cv::Point2d& o) {
        return cross(hull[k - 1] - hull[k - 2], o - hull[k - 2]);
    };
    for (const auto& q : p) { // lower chain
        while (k >= 2 && turn(q) <= 0)
            --k;
        hull[k++] = q;
    }
    const std::size_t lower = k + 1;
    for (auto it = p.rbegin() + 1; it != p.rend(); ++it) { // upper chain
        while (k >= lower && turn(*it) <= 0)
            --k;
        hull[k++] = *it;
    }
    hull.resize(k - 1);
    return hull;
}

cv::Point2d polygonCentroid(std::span<const cv::Point2d> v) {
    double a = 0;
    cv::Point2d c(0, 0);
    for (std::size_t i = 0; i < v.size(); ++i) {
        const cv::Point2d& p = v[i];
        const cv::Point2d& q = v[(i + 1) % v.size()];
        const double w = cross(p, q);
        a += w;
        c += w * (p + q);
    }
    if (std::abs(a) < 1e-300) {
        for (const auto& p : v)
            c += p;
        return c * (1.0 / static_cast<double>(v.size()));
    }
    return c * (1.0 / (3 * a));
}

std::optional<Circle> fitCircle(std::span<const cv::Point2d> points) {
    if (points.size() < 3)
        return std::nullopt;
    const cv::Point2d mean = meanOf(points);
    // Minimise sum (x^2 + y^2 + D x + E y + F)^2 about the mean: three normal equations.
    cv::Matx33d a = cv::Matx33d::zeros();
    cv::Vec3d b(0, 0, 0);
    for (const auto& p : points) {
        const double x = p.x - mean.x, y = p.y - mean.y, z = x * x + y * y;
        const cv::Vec3d row(x, y, 1);
        a += row * row.t();
        b -= z * row;
    }
    cv::Vec3d s;
    if (!cv::solve(a, b, s, cv::DECOMP_LU))
        return std::nullopt;
    Circle c;
    c.centre = mean + cv::Point2d(-s[0] / 2, -s[1] / 2);
    const double r2 = s[0] * s[0] / 4 + s[1] * s[1] / 4 - s[2];
    if (!(r2 > 0))
        return std::nullopt;
    c.radius = std::sqrt(r2);
    double sum = 0;
    for (const auto& p : points) {
        const double d = std::hypot(p.x - c.centre.x, p.y - c.centre.y) - c.radius;
        sum += d * d;
    }
    c.rmsResidual = std::sqrt(sum / static_cast<double>(points.size()));
    return c;
}

std::optional<cv::Matx33d> fitConic(std::span<const cv::Point2d> points) {
    if (points.size() < 5)
        return std::nullopt;
    // Centred and scaled to unit RMS radius for a well-conditioned system.
    const cv::Point2d mean = meanOf(points);
    double spread = 0;
    for (const auto& p : points)
        spread += (p - mean).dot(p - mean);
    const double s = std::sqrt(spread / static_cast<double>(points.size()));
    if (!(s > 0))
        return std::nullopt;
    // (x^2 - y^2) a + xy b + x d + y e + f = -y^2, with c = 1 - a.
    // The normal equations' upper triangle, summed in plain doubles (a Matx outer product per
    // point cost a pair of tilted discs half its time, pipeline_bench BM_FuseTiltedPair).
    cv::Matx<double, 5, 5> ata = cv::Matx<double, 5, 5>::zeros();
    cv::Vec<double, 5> atb = cv::Vec<double, 5>::all(0);
    for (const auto& p : points) {
        const double x = (p.x - mean.x) / s, y = (p.y - mean.y) / s;
        const std::array<double, 5> row{x * x - y * y, x * y, x, y, 1};
        for (int i = 0; i < 5; ++i) {
            atb[i] -= y * y * row[i];
            for (int j = i; j < 5; ++j)
                ata(i, j) += row[i] * row[j];
        }
    }
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < i; ++j)
            ata(i, j) = ata(j, i);
    cv::Vec<double, 5> q;
    if (!cv::solve(ata, atb, q, cv::DECOMP_CHOLESKY))
        return std::nullopt;
    const double a = q[0], b = q[1], c = 1 - q[0], d = q[2], e = q[3], f = q[4];
    const cv::Matx33d scaled(a, b / 2, d / 2, b / 2, c, e / 2, d / 2, e / 2, f);
    // Back to the points' coordinates: p' = T p.
    const cv::Matx33d t(1 / s, 0, -mean.x / s, 0, 1 / s, -mean.y / s, 0, 0, 1);
    return cv::Matx33d(t.t() * scaled * t);
}

std::optional<cv::Point2d> projectedCentre(const cv::Matx33d& conic, const cv::Vec3d& line) {
    cv::Vec3d pole;
    if (!cv::solve(conic, line, pole, cv::DECOMP_LU) || !(std::abs(pole[2]) > 0))
        return std::nullopt;
    return cv::Point2d(pole[0] / pole[2], pole[1] / pole[2]);
}

double mergeDistance(std::span<const cv::Point2d> points) {
    if (points.empty())
        return 0;
    double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
    for (const auto& p : points) {
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
    }
    return std::sqrt((x1 - x0) * (y1 - y0)) / 15;
}

std::vector<cv::Point2d> paperPolygon(std::span<const cv::Point2d> points, double t) {
    if (points.size() < 3)
        return {};
    // Near-corner optimisation: consecutive points within t become their average.
    std::vector<cv::Point2d> v;
    for (const auto& p : convexHull(points)) {
        if (!v.empty() && cv::norm(v.back() - p) <= t)
            v.back() = 0.5 * (v.back() + p);
        else
            v.push_back(p);
    }
    if (v.size() > 1 && cv::norm(v.front() - v.back()) <= t) {
        v.front() = 0.5 * (v.front() + v.back());
        v.pop_back();
    }
    // Alignment optimisation: a point near the line through its neighbours is no corner.
    for (bool changed = true; changed && v.size() > 3;) {
        changed = false;
        for (std::size_t i = 0; i < v.size(); ++i) {
            const auto& prev = v[(i + v.size() - 1) % v.size()];
            const auto& next = v[(i + 1) % v.size()];
            if (lineDistance(v[i], prev, next) <= t) {
                v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
                changed = true;
                break;
            }
        }
    }
    return v;
}

std::vector<cv::Point2d> refineVertices(std::span<const cv::Point2d> polygon,
                                        std::span<const cv::Point2d> points,
                                        std::span<const cv::Point2d> normals, double t) {
    std::vector<cv::Point2d> v(polygon.begin(), polygon.end());
    if (v.size() < 3)
        return v;
    const bool haveNormals = normals.size() == points.size();
    // The merged vertices can sit several pixels off their corners (the merge walks along a
    // densely sampled side), so the sides are found again: each point goes to the nearest side
    // that faces its way (its edge normal within 35 degrees of the side's, 25 after the first
    // round) and is near it (3t, then t); the points within t of either end of a side's points
    // are left out (the blur rounds the corners), a straight line is fitted to the rest and
    // the corners are where the lines cross; three rounds, as the corners move.
    for (int round = 0; round < 3; ++round) {
        const std::size_t n = v.size();
        const double reach = round == 0 ? 3 * t : t;
        const double minCos = std::cos((round == 0 ? 35.0 : 25.0) * std::numbers::pi / 180);
        const cv::Point2d centre = polygonCentroid(v);
        std::vector<cv::Point2d> outward(n);
        for (std::size_t i = 0; i < n; ++i) {
            const cv::Point2d d = v[(i + 1) % n] - v[i];
            cv::Point2d normal(d.y, -d.x);
            normal *= 1 / std::max(1e-300, cv::norm(normal));
            if (normal.dot(v[i] - centre) < 0)
                normal = -normal;
            outward[i] = normal;
        }
        std::vector<std::vector<cv::Point2d>> along(n);
        for (std::size_t k = 0; k < points.size(); ++k) {
            const cv::Point2d& p = points[k];
            std::size_t best = n;
            double bestDistance = reach;
            for (std::size_t i = 0; i < n; ++i) {
                if (haveNormals && normals[k].dot(outward[i]) < minCos)
                    continue;
                const double d = segmentDistance(p, v[i], v[(i + 1) % n]);
                if (d <= bestDistance) {
                    bestDistance = d;
                    best = i;
                }
            }
            if (best < n)
                along[best].push_back(p);
        }
        std::vector<std::optional<Line>> sides(n);
        for (std::size_t i = 0; i < n; ++i) {
            const cv::Point2d d = v[(i + 1) % n] - v[i];
            const double length = cv::norm(d);
            if (along[i].size() < 3 || length == 0)
                continue;
            const cv::Point2d u = d * (1 / length);
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const auto& p : along[i]) {
                lo = std::min(lo, u.dot(p));
                hi = std::max(hi, u.dot(p));
            }
            std::vector<cv::Point2d> middle;
            for (const auto& p : along[i])
                if (u.dot(p) >= lo + t && u.dot(p) <= hi - t)
                    middle.push_back(p);
            sides[i] = fitLine(middle);
        }
        std::vector<cv::Point2d> next = v;
        for (std::size_t i = 0; i < n; ++i) {
            const auto& before = sides[(i + n - 1) % n];
            const auto& after = sides[i];
            if (before && after)
                if (auto corner = intersect(*before, *after))
                    next[i] = *corner;
        }
        v = std::move(next);
    }
    return v;
}

std::vector<cv::Point2d> outlinePolygon(std::span<const cv::Point2d> points,
                                        std::span<const cv::Point2d> normals) {
    const double t = mergeDistance(points);
    return refineVertices(paperPolygon(points, t), points, normals, t);
}

std::vector<cv::Point2d> edgeNormals(const vision::Blob& blob) {
    return {blob.edgeNormals.begin(), blob.edgeNormals.end()};
}

std::optional<ObjectSize> objectSize(const vision::Blob& blob, const CameraIntrinsics& intrinsics,
                                     double distanceCm) {
    if (blob.edge.size() < 8 || !(distanceCm > 0))
        return std::nullopt;
    // Undistorted, in pixels of this camera's focal length so t keeps the paper's meaning.
    std::vector<cv::Point2d> points = intrinsics.normalize(blob.edge);
    const double f = intrinsics.fx();
    for (auto& p : points)
        p *= f;
    const double cmPerPx = distanceCm / f;
    ObjectSize size;
    if (blob.round) {
        const auto circle = fitCircle(points);
        if (!circle)
            return std::nullopt;
        size.shape = ShapeKind::Disc;
        size.widthCm = size.heightCm = 2 * circle->radius * cmPerPx;
        return size;
    }
    const std::vector<cv::Point2d> polygon = outlinePolygon(points, edgeNormals(blob));
    if (polygon.size() < 3)
        return std::nullopt;
    size.shape = ShapeKind::Polygon;
    const cv::Point2d centre = polygonCentroid(polygon);
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    for (const auto& v : polygon) {
        const cv::Point2d cm = (v - centre) * cmPerPx;
        size.verticesCm.push_back(cm);
        x0 = std::min(x0, cm.x);
        x1 = std::max(x1, cm.x);
        y0 = std::min(y0, cm.y);
        y1 = std::max(y1, cm.y);
    }
    size.widthCm = x1 - x0;
    size.heightCm = y1 - y0;
    return size;
}

} // namespace rangefinder::ranging
