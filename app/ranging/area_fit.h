// SPDX-License-Identifier: Apache-2.0
// Fitting the area models to pairs at known distances: the thesis' cubic by least squares
// (its Fig. 3.16) and the pinhole model, per camera and for the virtual centre camera.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>
#include <tl/expected.hpp>

#include "app/ranging/area_pinhole_model.h"
#include "app/ranging/model.h"
#include "app/ranging/polynomial.h"

namespace rangefinder::ranging {

// One calibration pair: both blob areas at a known distance, and the areas of the ellipses
// fitted to both sub-pixel edges (edgeArea; 0 without an edge).
struct AreaSample {
    double distanceCm = 0;
    double leftArea = 0, rightArea = 0;
    double leftEdgeArea = 0, rightEdgeArea = 0;
};

// How far a fit's distances are from the known ones over its own samples (thesis eq. 3.3).
struct FitResiduals {
    std::size_t n = 0;
    double rmsCm = 0;  // RMS of (model - actual)
    double rmsPct = 0; // RMS of the error in percent: the fit's relative uncertainty
    double maxPct = 0; // largest |error|, percent
};

// Residuals of predicted distances (nullopt: the model had no answer, counted as an error)
// against the actual ones; nullopt when a prediction is missing.
std::optional<FitResiduals> residualsOf(std::span<const double> actualCm,
                                        std::span<const std::optional<double>> predictedCm);

// Least-squares cubic area(x) through (x_i, area_i) (x scaled for conditioning). Needs four
// distinct x.
tl::expected<Cubic, std::string> fitCubic(std::span<const double> xs, std::span<const double> ys);

// Least squares of sqrt(area / pi) = F (1 / d) - e, linear in 1 / d. Needs two distinct d.
tl::expected<PinholeFit, std::string> fitPinhole(std::span<const double> distancesCm,
                                                 std::span<const double> areas);

struct FittedCubic {
    Cubic cubic;
    FitResiduals residuals;
};

struct FittedPinhole {
    PinholeFit fit;
    FitResiduals residuals;
};

// Every area fit of one calibration set, as a profile records it.
struct AreaCalibration {
    std::string dataset; // where the pairs came from, for the record
    cv::Size imageSize;
    DistanceRange span;    // the nearest and farthest calibration distances
    std::size_t pairs = 0; // pairs fitted
    std::size_t distances = 0;
    FittedPinhole pinholeLeft, pinholeRight;
    FittedCubic cubicCentre, cubicLeft, cubicRight;
    // The pinhole model of the edge's ellipse area, per camera, when every pair had an edge:
    // what a tilted disc is ranged from (AreaPinholeModel, docs/method.md 6b).
    std::optional<FittedPinhole> edgeLeft, edgeRight;
};

// Fits every model to the samples; an error saying what is missing when there are too few
// distances or a fit fails (no positive focal length: areas that grow with distance).
tl::expected<AreaCalibration, std::string> calibrateAreas(std::span<const AreaSample> samples,
                                                          cv::Size imageSize);

} // namespace rangefinder::ranging
