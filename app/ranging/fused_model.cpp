// SPDX-License-Identifier: Apache-2.0
// Inverse-variance fusion of distance methods, and the models of a calibration profile.
#include "app/ranging/fused_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "app/ranging/area_cubic_model.h"
#include "app/ranging/area_pinhole_model.h"
#include "app/ranging/stereo_model.h"

namespace rangefinder::ranging {
namespace {

// A fit's RMS residual as its relative uncertainty, but never zero: a perfect fit to a
// handful of pairs says little about the next one.
double floorUncertainty(const FitResiduals& r) {
    return std::max(r.rmsPct / 100, 1e-4);
}

// The weighted mean of `used` (weights 1 / sigma^2) into `e`, its sigma widened by the Birge
// ratio when they scatter more than their sigmas say.
void combineByVariance(const std::vector<const MethodEstimate*>& used, Estimate& e) {
    double sumW = 0, sumWd = 0;
    for (const MethodEstimate* m : used) {
        const double w = 1 / (m->uncertaintyCm * m->uncertaintyCm);
        sumW += w;
        sumWd += w * m->distanceCm;
        e.method += (e.method.empty() ? "" : "+") + m->method;
    }
    const double d = sumWd / sumW;
    double chi2 = 0;
    for (const MethodEstimate* m : used)
        chi2 += std::pow((m->distanceCm - d) / m->uncertaintyCm, 2);
    const double birge = used.size() > 1 ? std::sqrt(chi2 / double(used.size() - 1)) : 1.0;
    e.distanceCm = d;
    e.uncertaintyCm = std::max(1.0, birge) / std::sqrt(sumW);
}

// A pinhole part's tilt correction: with a stereo calibration, and its edge fit when there is one.
std::optional<TiltCorrection> tiltCorrection(const std::optional<StereoCalibration>& stereo,
                                             const std::optional<FittedPinhole>& edge) {
    if (!stereo)
        return std::nullopt;
    TiltCorrection t{*stereo, std::nullopt, 0};
    if (edge) {
        t.edgeFit = edge->fit;
        t.edgeRelativeUncertainty = floorUncertainty(edge->residuals);
    }
    return t;
}

} // namespace

FusedModel::FusedModel(std::vector<FusionPart> parts, std::string name,
                       std::optional<cv::Size> imageSize, ConsistencyRule rule, double maxTiltDeg,
                       std::optional<StereoCalibration> rig)
    : parts_(std::move(parts)), name_(std::move(name)), imageSize_(imageSize), rule_(rule),
      maxTiltDeg_(maxTiltDeg), rig_(std::move(rig)) {}

DistanceRange FusedModel::span() const {
    DistanceRange s{0, 0};
    bool first = true;
    for (const FusionPart& p : parts_) {
        const DistanceRange ps = p.model->span();
        s = first ? ps : DistanceRange{std::min(s.minCm, ps.minCm), std::max(s.maxCm, ps.maxCm)};
        first = false;
    }
    return s;
}

bool FusedModel::usesAreasOnly() const {
    return std::all_of(parts_.begin(), parts_.end(),
                       [](const FusionPart& p) { return p.model->usesAreasOnly(); });
}

const CameraIntrinsics* FusedModel::intrinsics(core::Side side) const {
    for (const FusionPart& p : parts_)
        if (const CameraIntrinsics* i = p.model->intrinsics(side))
            return i;
    return nullptr;
}

std::optional<std::string> FusedModel::frameSizeError(cv::Size size) const {
    if (imageSize_ && *imageSize_ != size)
        return "the area calibration is for " + std::to_string(imageSize_->width) + "x" +
               std::to_string(imageSize_->height) + " frames, these are " +
               std::to_string(size.width) + "x" + std::to_string(size.height);
    for (const FusionPart& p : parts_)
        if (auto error = p.model->frameSizeError(size))
            return error;
    return std::nullopt;
}

Estimate FusedModel::estimate(const vision::Blob& left, const vision::Blob& right) const {
    Estimate e;
    bool partsConsistent = true;
    std::vector<double> tilts; // each part's view of the disc's tilt
    std::vector<int> groups;   // of each method: the area parts are one, each other part its own
    const bool discs = left.round && right.round;
    const std::optional<PairTilt> tilt =
        rig_ ? std::optional(discs ? pairTilt(left, right, *rig_) : PairTilt{}) : std::nullopt;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
        const FusionPart& p = parts_[i];
        if (p.discOnly && !discs)
            continue;
        const Estimate part =
            tilt ? p.model->estimateWithTilt(left, right, *tilt) : p.model->estimate(left, right);
        partsConsistent = partsConsistent && part.consistent;
        e.leftCm = e.leftCm ? e.leftCm : part.leftCm;
        e.rightCm = e.rightCm ? e.rightCm : part.rightCm;
        if (part.tiltDeg)
            tilts.push_back(*part.tiltDeg);
        for (const MethodEstimate& m : part.methods)
            if (std::isfinite(m.uncertaintyCm) && m.uncertaintyCm > 0) {
                e.methods.push_back(m);
                groups.push_back(p.discOnly ? -1 : static_cast<int>(i));
            }
    }
    if (!tilts.empty()) {
        e.tiltDeg = std::accumulate(tilts.begin(), tilts.end(), 0.0) / double(tilts.size());
        e.tooTilted = *e.tiltDeg > maxTiltDeg_;
    }
    if (e.methods.empty())
        return e;
    // Every method is tested, also one outside its span (with its extrapolation term): the
    // agreeing majority is what is right, and of it the methods inside their spans (all of it
    // when none is) are combined.
    const ConsistencyVerdict verdict = rule_.check(e.methods, groups);
    e.consistent = partsConsistent && verdict.consistent;
    std::vector<const MethodEstimate*> used;
    if (verdict.consistent) {
        for (const std::size_t i : verdict.kept)
            used.push_back(&e.methods[i]);
        for (const std::size_t i : verdict.dropped)
            e.dropped.push_back(e.methods[i].method);
    } else {
        for (const MethodEstimate& m : e.methods)
            used.push_back(&m);
    }
    e.inSpan = std::any_of(used.begin(), used.end(), [](const auto* m) { return m->inSpan; });
    if (e.inSpan)
        std::erase_if(used, [](const auto* m) { return !m->inSpan; });
    combineByVariance(used, e);
    return e;
}

tl::expected<std::unique_ptr<DistanceModel>, std::string>
makeCalibratedModel(const std::optional<AreaCalibration>& area,
                    const std::optional<StereoCalibration>& stereo, AreaFit fit, Methods methods,
                    ConsistencyRule rule, double maxTiltDeg) {
    std::vector<FusionPart> parts;
    std::optional<cv::Size> imageSize;
    if (methods != Methods::Stereo) {
        if (!area) {
            if (methods == Methods::Area)
                return tl::unexpected(
                    std::string("the profile has no area fits (run rangefinder calibrate on it)"));
        } else {
            imageSize = area->imageSize;
            auto add = [&](std::unique_ptr<DistanceModel> m) {
                parts.push_back({std::move(m), true});
            };
            switch (fit) {
            case AreaFit::Pinhole:
                for (const auto& [f, edge, source, name] :
                     {std::tuple{&area->pinholeLeft, &area->edgeLeft, AreaSource::Left,
                                 "pinhole_left"},
                      std::tuple{&area->pinholeRight, &area->edgeRight, AreaSource::Right,
                                 "pinhole_right"}})
                    add(std::make_unique<AreaPinholeModel>(f->fit, area->span, name, source,
                                                           floorUncertainty(f->residuals),
                                                           tiltCorrection(stereo, *edge)));
                break;
            case AreaFit::Cubic:
                for (const auto& [f, source, name] :
                     {std::tuple{&area->cubicLeft, AreaSource::Left, "cubic_left"},
                      std::tuple{&area->cubicRight, AreaSource::Right, "cubic_right"}})
                    add(std::make_unique<AreaCubicModel>(f->cubic, area->span, name, source,
                                                         floorUncertainty(f->residuals)));
                break;
            case AreaFit::CentreCubic:
                add(std::make_unique<AreaCubicModel>(
                    area->cubicCentre.cubic, area->span, "cubic_centre", AreaSource::Centre,
                    floorUncertainty(area->cubicCentre.residuals), rule));
                break;
            }
        }
    }
    if (methods != Methods::Area) {
        if (stereo)
            parts.push_back({std::make_unique<StereoModel>(*stereo), false});
        else if (methods == Methods::Stereo)
            return tl::unexpected(std::string(
                "the profile has no stereo calibration (run rangefinder calibrate-stereo on it)"));
    }
    if (parts.empty())
        return tl::unexpected(
            std::string("the profile has neither area fits nor a stereo calibration"));
    return std::make_unique<FusedModel>(std::move(parts), "fused", imageSize, rule, maxTiltDeg,
                                        stereo);
}

} // namespace rangefinder::ranging
