// SPDX-License-Identifier: Apache-2.0
// The libcamera backend for CSI camera modules, behind FrameSource (built when libcamera is found).
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "drivers/camera/frame_source.h"

namespace rangefinder::drivers {

struct LibcameraSettings {
    std::string camera; // a libcamera camera id (list-cameras prints them); empty: the first
    int width = 640;    // the pipeline must give exactly this size
    int height = 480;
    double fps = 30; // FrameDurationLimits; 0 leaves the pipeline's default
    unsigned buffers = 4;
    // Fixed exposure and white balance when set (AeEnable/ExposureTime in microseconds,
    // AwbEnable/ColourTemperature in kelvin); controls a pipeline lacks are logged and skipped.
    std::optional<int> exposureUs;
    std::optional<int> colourTemperature;
    std::chrono::milliseconds retryInterval{1000};
};

struct LibcameraInfo {
    std::string id;    // what LibcameraSettings::camera takes
    std::string model; // the sensor or camera model, when the pipeline says
};

// Whether this build has the libcamera backend (RANGEFINDER_WITH_LIBCAMERA), and its version.
bool libcameraAvailable();
std::string libcameraVersion();

// A FrameSource on a libcamera camera: BGR frames (libcamera's RGB888, which is B,G,R in
// memory), or YUYV / decoded MJPEG where the pipeline offers only those (UVC cameras seen
// through libcamera). Same contract as V4l2Camera: the constructor touches nothing, a
// disconnected camera is Lost and reopened from next(). An error when the build lacks libcamera.
tl::expected<std::unique_ptr<FrameSource>, std::string>
makeLibcameraCamera(const LibcameraSettings& settings);

// The cameras libcamera sees now; an error when the build lacks it or it cannot start.
tl::expected<std::vector<LibcameraInfo>, std::string> listLibcameraCameras();

} // namespace rangefinder::drivers
