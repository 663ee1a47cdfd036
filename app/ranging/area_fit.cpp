// SPDX-License-Identifier: Apache-2.0
// Linear least squares for the area models and their residuals in distance.
#include "app/ranging/area_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <opencv2/core.hpp>

#include "app/ranging/area_cubic_model.h"
#include "app/ranging/statistics.h"

namespace rangefinder::ranging {
namespace {

std::size_t distinct(std::span<const double> xs) {
    return std::set<double>(xs.begin(), xs.end()).size();
}

} // namespace

std::optional<FitResiduals> residualsOf(std::span<const double> actualCm,
                                        std::span<const std::optional<double>> predictedCm) {
    FitResiduals r;
    double sumCm = 0, sumPct = 0;
    for (std::size_t i = 0; i < actualCm.size() && i < predictedCm.size(); ++i) {
        if (!predictedCm[i])
            return std::nullopt;
        const double d = *predictedCm[i] - actualCm[i];
        const double pct = errorPercent(*predictedCm[i], actualCm[i]);
        sumCm += d * d;
        sumPct += pct * pct;
        r.maxPct = std::max(r.maxPct, std::abs(pct));
        ++r.n;
    }
    if (r.n == 0)
        return std::nullopt;
    r.rmsCm = std::sqrt(sumCm / double(r.n));
    r.rmsPct = std::sqrt(sumPct / double(r.n));
    return r;
}

tl::expected<Cubic, std::string> fitCubic(std::span<const double> xs, std::span<const double> ys) {
    if (xs.size() != ys.size() || distinct(xs) < 4)
        return tl::unexpected(std::string("a cubic needs pairs at four or more distances"));
    double scale = 0;
    for (const double x : xs)
        scale = std::max(scale, std::abs(x));
    cv::Mat a(static_cast<int>(xs.size()), 4, CV_64F), b(static_cast<int>(xs.size()), 1, CV_64F);
    for (int i = 0; i < a.rows; ++i) {
        const double u = xs[i] / scale;
        for (int k = 0; k < 4; ++k)
            a.at<double>(i, k) = std::pow(u, k);
        b.at<double>(i) = ys[i];
    }
    cv::Mat c;
    if (!cv::solve(a, b, c, cv::DECOMP_QR))
        return tl::unexpected(std::string("the cubic's least-squares system is singular"));
    Cubic cubic;
    for (int k = 0; k < 4; ++k)
        cubic.c[k] = c.at<double>(k) / std::pow(scale, k);
    return cubic;
}

tl::expected<PinholeFit, std::string> fitPinhole(std::span<const double> distancesCm,
                                                 std::span<const double> areas) {
    if (distancesCm.size() != areas.size() || distinct(distancesCm) < 2)
        return tl::unexpected(
            std::string("the pinhole model needs pairs at two or more distances"));
    // r = F u - e with u = 1 / d: ordinary least squares of a straight line.
    double su = 0, sr = 0, suu = 0, sur = 0;
    const auto n = static_cast<double>(areas.size());
    for (std::size_t i = 0; i < areas.size(); ++i) {
        if (!(distancesCm[i] > 0) || !(areas[i] > 0))
            return tl::unexpected(std::string("distances and areas must be positive"));
        const double u = 1 / distancesCm[i], r = std::sqrt(areas[i] / std::numbers::pi);
        su += u;
        sr += r;
        suu += u * u;
        sur += u * r;
    }
    const double det = n * suu - su * su;
    PinholeFit fit;
    fit.focalPxCm = (n * sur - su * sr) / det;
    fit.edgeLossPx = -(sr - fit.focalPxCm * su) / n;
    if (!(fit.focalPxCm > 0) || !std::isfinite(fit.edgeLossPx))
        return tl::unexpected(std::string(
            "the areas do not shrink with distance: no positive focal length fits them"));
    return fit;
}

namespace {

// The edge pinhole fits of both cameras, when every sample has both edges.
std::optional<std::string> fitEdges(std::span<const AreaSample> samples,
                                    const std::vector<double>& d, AreaCalibration& cal) {
    std::vector<double> areas[2];
    for (const AreaSample& s : samples) {
        if (!(s.leftEdgeArea > 0) || !(s.rightEdgeArea > 0))
            return std::nullopt; // no edges (subpixel_edge off): the blob areas only
        areas[0].push_back(s.leftEdgeArea);
        areas[1].push_back(s.rightEdgeArea);
    }
    std::optional<FittedPinhole>* out[2] = {&cal.edgeLeft, &cal.edgeRight};
    const char* names[2] = {"edge_left", "edge_right"};
    for (int i = 0; i < 2; ++i) {
        auto fit = fitPinhole(d, areas[i]);
        if (!fit)
            return std::string(names[i]) + ": " + fit.error();
        std::vector<std::optional<double>> predicted;
        for (const double a : areas[i])
            predicted.push_back(fit->distanceFor(a));
        const auto res = residualsOf(d, predicted);
        if (!res)
            return std::string(names[i]) + ": the fit has no distance for some calibration pair";
        *out[i] = FittedPinhole{*fit, *res};
    }
    return std::nullopt;
}

} // namespace

tl::expected<AreaCalibration, std::string> calibrateAreas(std::span<const AreaSample> samples,
                                                          cv::Size imageSize) {
    std::vector<double> d, left, right, centre;
    for (const AreaSample& s : samples) {
        d.push_back(s.distanceCm);
        left.push_back(s.leftArea);
        right.push_back(s.rightArea);
        centre.push_back(0.5 * (s.leftArea + s.rightArea));
    }
    AreaCalibration cal;
    cal.imageSize = imageSize;
    cal.pairs = samples.size();
    cal.distances = distinct(d);
    if (cal.distances < 4)
        return tl::unexpected("pairs at " + std::to_string(cal.distances) +
                              " distance(s): calibrating needs four or more distances");
    cal.span = {*std::min_element(d.begin(), d.end()), *std::max_element(d.begin(), d.end())};

    auto residuals = [&](const DistanceModel& model) -> tl::expected<FitResiduals, std::string> {
        std::vector<std::optional<double>> predicted;
        for (const AreaSample& s : samples) {
            vision::Blob l, r;
            l.area = s.leftArea;
            r.area = s.rightArea;
            predicted.push_back(model.distanceCm(l, r));
        }
        auto res = residualsOf(d, predicted);
        if (!res)
            return tl::unexpected(std::string(model.name()) +
                                  ": the fit has no distance for some calibration pair");
        return *res;
    };
    auto pinhole = [&](const std::vector<double>& areas, AreaSource source,
                       FittedPinhole& out) -> std::optional<std::string> {
        auto fit = fitPinhole(d, areas);
        if (!fit)
            return "pinhole_" + std::string(toString(source)) + ": " + fit.error();
        out.fit = *fit;
        auto res = residuals(AreaPinholeModel(*fit, cal.span, "pinhole", source, 0));
        if (!res)
            return res.error();
        out.residuals = *res;
        return std::nullopt;
    };
    auto cubic = [&](const std::vector<double>& areas, AreaSource source,
                     FittedCubic& out) -> std::optional<std::string> {
        auto fit = fitCubic(d, areas);
        if (!fit)
            return "cubic_" + std::string(toString(source)) + ": " + fit.error();
        out.cubic = *fit;
        auto res = residuals(AreaCubicModel(*fit, cal.span, "cubic", source, 0));
        if (!res)
            return res.error();
        out.residuals = *res;
        return std::nullopt;
    };
    if (auto error = fitEdges(samples, d, cal))
        return tl::unexpected(*error);
    for (auto error : {pinhole(left, AreaSource::Left, cal.pinholeLeft),
                       pinhole(right, AreaSource::Right, cal.pinholeRight),
                       cubic(centre, AreaSource::Centre, cal.cubicCentre),
                       cubic(left, AreaSource::Left, cal.cubicLeft),
                       cubic(right, AreaSource::Right, cal.cubicRight)})
        if (error)
            return tl::unexpected(*error);
    return cal;
}

} // namespace rangefinder::ranging
