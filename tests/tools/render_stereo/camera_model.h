// SPDX-License-Identifier: Apache-2.0
// A camera as the renderer models it: pinhole intrinsics, lens distortion and sensor behaviour.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <opencv2/core/matx.hpp>

namespace rangefinder::render {

// Linear-light RGB, each channel nominally 0..1.
using Rgb = cv::Vec3d;

struct CameraModel {
    std::string name = "c270";
    // Intrinsics in pixels; pixel (0,0)'s centre is at (0,0), as in OpenCV.
    int width = 640;
    int height = 480;
    double fx = 562, fy = 562;
    double cx = 319.5, cy = 239.5;
    // OpenCV's distortion model (Brown-Conrady): radial k1 k2 k3, tangential p1 p2.
    double k1 = 0, k2 = 0, k3 = 0, p1 = 0, p2 = 0;
    // Sensor and ISP.
    double blurSigmaPx = 0.6;  // optical blur: a Gaussian of this sigma, in pixels
    Rgb gain{1, 1, 1};         // white balance: linear gain per channel (R, G, B)
    double exposure = 1.0;     // overall linear gain
    double vignette = 0.3;     // 0: none; 1: the full cos^4 fall-off
    double readNoiseDn = 1.2;  // Gaussian noise, in 8-bit steps
    double shotNoiseDn = 0.02; // signal-dependent noise: variance += shot * value (8-bit)
    int jpegQuality = 0;       // >0: the frame passes through JPEG at this quality (MJPEG)

    // The normalized, undistorted image-plane point (x, y) (a ray (x, y, 1)) for a distorted
    // pixel position, by fixed-point iteration of the distortion model.
    cv::Vec2d undistort(double u, double v) const;
    // The pixel position of a normalized, undistorted point (x, y).
    cv::Vec2d project(double x, double y) const;
};

// "c270" (a Logitech C270 at 640x480, about 60 degrees across) or "usb5mp" (the thesis'
// "Standard USB Camera 5MP": narrower, warmer, noisier, softer). nullopt for another name.
std::optional<CameraModel> cameraPreset(std::string_view name);

// A finite number that is the whole of `text`; nullopt otherwise.
std::optional<double> parseNumber(std::string_view text);

// Three numbers written "a/b/c" (a gain, a colour); nullopt unless exactly three finite ones.
std::optional<cv::Vec3d> parseTriple(std::string_view text);

// Sets one parameter from text, "fx=560" or "gain=1.1/1/0.9"; an error message on failure.
std::optional<std::string> setCameraParameter(CameraModel& camera, std::string_view assignment);

} // namespace rangefinder::render
