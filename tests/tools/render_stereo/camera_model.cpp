// SPDX-License-Identifier: Apache-2.0
// Camera presets, the distortion model in both directions, and parameter overrides.
#include "tests/tools/render_stereo/camera_model.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <map>

namespace rangefinder::render {

cv::Vec2d CameraModel::project(double x, double y) const {
    const double r2 = x * x + y * y;
    const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    return {fx * xd + cx, fy * yd + cy};
}

cv::Vec2d CameraModel::undistort(double u, double v) const {
    const double xd = (u - cx) / fx;
    const double yd = (v - cy) / fy;
    if (k1 == 0 && k2 == 0 && k3 == 0 && p1 == 0 && p2 == 0)
        return {xd, yd};
    // The fixed point x = (xd - tangential(x)) / radial(x) contracts quickly for the mild
    // distortion of webcams: it stops once a step moves the point by less than 1e-13 (a
    // ten-billionth of a pixel), at most 30 rounds.
    double x = xd, y = yd;
    for (int i = 0; i < 30; ++i) {
        const double r2 = x * x + y * y;
        const double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
        const double dx = 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
        const double dy = p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
        const double nx = (xd - dx) / radial, ny = (yd - dy) / radial;
        const bool converged = std::abs(nx - x) < 1e-13 && std::abs(ny - y) < 1e-13;
        x = nx;
        y = ny;
        if (converged)
            break;
    }
    return {x, y};
}

std::optional<CameraModel> cameraPreset(std::string_view name) {
    CameraModel c;
    if (name == "c270") {
        // fx = 562 px at 640x480 (59 degrees across): with an 8.2 cm disc, the focal length
        // at which our pipeline's areas match the thesis' Table 4.8 on average (fitted in
        // tests/data/README.md; the thesis' C270 figure of about 554 px gives areas 3 %
        // smaller). Mild barrel distortion.
        c.name = "c270";
        c.k1 = -0.04;
        c.k2 = 0.02;
        c.p1 = 0.0004;
        c.p2 = -0.0003;
        return c;
    }
    if (name == "usb5mp") {
        // The thesis' left camera in Exp. 3 and 5 saw the disc 1.55-1.98 times larger than
        // the C270: a longer focal length, a warmer white balance, a softer lens, more noise.
        c.name = "usb5mp";
        c.fx = c.fy = 735;
        c.cx = 322.0;
        c.cy = 236.5;
        c.k1 = -0.12;
        c.k2 = 0.08;
        c.p1 = -0.0010;
        c.p2 = 0.0008;
        c.blurSigmaPx = 1.1;
        c.gain = {1.14, 1.0, 0.86};
        c.exposure = 1.06;
        c.vignette = 0.5;
        c.readNoiseDn = 2.5;
        c.shotNoiseDn = 0.05;
        return c;
    }
    return std::nullopt;
}

std::optional<double> parseNumber(std::string_view text) {
    double value = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<cv::Vec3d> parseTriple(std::string_view text) {
    cv::Vec3d out;
    for (int i = 0; i < 3; ++i) {
        const auto slash = text.find('/');
        const auto v = parseNumber(text.substr(0, slash));
        if (!v || (i < 2) == (slash == std::string_view::npos))
            return std::nullopt;
        out[i] = *v;
        text = slash == std::string_view::npos ? std::string_view{} : text.substr(slash + 1);
    }
    return out;
}

std::optional<std::string> setCameraParameter(CameraModel& c, std::string_view assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string_view::npos)
        return "camera parameter '" + std::string(assignment) + "' is not key=value";
    const std::string key(assignment.substr(0, eq));
    const std::string_view text = assignment.substr(eq + 1);
    if (key == "gain") {
        const auto g = parseTriple(text);
        if (!g)
            return "camera parameter gain='" + std::string(text) + "' is not R/G/B";
        c.gain = *g;
        return std::nullopt;
    }
    const auto value = parseNumber(text);
    if (!value)
        return "camera parameter " + key + "='" + std::string(text) + "' is not a number";
    const std::map<std::string, std::function<void(double)>> setters{
        {"width", [&](double v) { c.width = static_cast<int>(v); }},
        {"height", [&](double v) { c.height = static_cast<int>(v); }},
        {"fx", [&](double v) { c.fx = v; }},
        {"fy", [&](double v) { c.fy = v; }},
        {"f", [&](double v) { c.fx = c.fy = v; }},
        {"cx", [&](double v) { c.cx = v; }},
        {"cy", [&](double v) { c.cy = v; }},
        {"k1", [&](double v) { c.k1 = v; }},
        {"k2", [&](double v) { c.k2 = v; }},
        {"k3", [&](double v) { c.k3 = v; }},
        {"p1", [&](double v) { c.p1 = v; }},
        {"p2", [&](double v) { c.p2 = v; }},
        {"blur", [&](double v) { c.blurSigmaPx = v; }},
        {"exposure", [&](double v) { c.exposure = v; }},
        {"vignette", [&](double v) { c.vignette = v; }},
        {"read_noise", [&](double v) { c.readNoiseDn = v; }},
        {"shot_noise", [&](double v) { c.shotNoiseDn = v; }},
        {"jpeg", [&](double v) { c.jpegQuality = static_cast<int>(v); }},
    };
    const auto it = setters.find(key);
    if (it == setters.end())
        return "unknown camera parameter '" + key +
               "' (width height f fx fy cx cy k1 k2 k3 p1 p2 blur gain exposure vignette "
               "read_noise shot_noise jpeg)";
    it->second(*value);
    if (c.width <= 0 || c.height <= 0 || c.width > 8192 || c.height > 8192 || c.fx <= 0 ||
        c.fy <= 0 || c.blurSigmaPx < 0 || c.exposure <= 0 || c.vignette < 0 || c.vignette > 1 ||
        c.readNoiseDn < 0 || c.shotNoiseDn < 0 || c.jpegQuality < 0 || c.jpegQuality > 100)
        return "camera parameter " + key + "=" + std::string(text) + " is out of range";
    return std::nullopt;
}

} // namespace rangefinder::render
