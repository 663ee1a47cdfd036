// SPDX-License-Identifier: Apache-2.0
// Rendering one camera's view of a scene: exact ray/plane geometry, supersampled at edges,
// then the sensor (blur, white balance, noise, tone curve, 8 bits, optional JPEG).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <opencv2/core/mat.hpp>

#include "tests/tools/render_stereo/camera_model.h"
#include "tests/tools/render_stereo/prng.h"
#include "tests/tools/render_stereo/scene.h"

namespace rangefinder::render {

struct RenderOptions {
    // A pixel whose four corners see different patches (an edge) is sampled on an N x N grid.
    int supersample = 8;
    // Sample every pixel on the grid, not only edges: slow, for checking the shortcut (which
    // can miss a feature smaller than a pixel that touches none of its corners).
    bool supersampleAll = false;
};

// The image the lens forms: linear RGB radiance per pixel (CV_64FC3, R G B order), including
// the lens' vignetting but nothing of the sensor.
cv::Mat renderRadiance(const Scene& scene, const CameraModel& camera, const Pose& cameraPose,
                       const RenderOptions& options = {});

// Ground truth for tests: the fraction of each pixel (CV_64FC1) covered by the object with
// `label`, sampled on an N x N grid in every pixel.
cv::Mat renderCoverage(const Scene& scene, const CameraModel& camera, const Pose& cameraPose,
                       std::string_view label, int supersample);

// The sensor and ISP: exposure and white balance, optical blur, tone curve (sRGB), noise and
// 8-bit quantization. Returns BGR CV_8UC3, as cv::imread would.
cv::Mat expose(const cv::Mat& radiance, const CameraModel& camera, Prng& noise);

// Writes a frame: PNG (compression 9) or JPEG (optimized Huffman tables) by the extension.
// A JPEG is written at `jpegQuality` (90 when 0). A PNG of a camera with jpegQuality > 0 is
// first passed through JPEG in memory, as a camera streaming MJPEG would deliver it.
std::optional<std::string> writeFrame(const std::filesystem::path& path, const cv::Mat& bgr,
                                      int jpegQuality);

} // namespace rangefinder::render
