// SPDX-License-Identifier: Apache-2.0
// Shapes, light, colours and the object spec parser of the renderer's scene.
#include "tests/tools/render_stereo/scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace rangefinder::render {

Mat3 rotationDeg(double yawDeg, double pitchDeg, double rollDeg) {
    const double k = std::numbers::pi / 180;
    const double cy = std::cos(yawDeg * k), sy = std::sin(yawDeg * k);
    const double cp = std::cos(pitchDeg * k), sp = std::sin(pitchDeg * k);
    const double cr = std::cos(rollDeg * k), sr = std::sin(rollDeg * k);
    const Mat3 ry(cy, 0, sy, 0, 1, 0, -sy, 0, cy);
    const Mat3 rx(1, 0, 0, 0, cp, -sp, 0, sp, cp);
    const Mat3 rz(cr, -sr, 0, sr, cr, 0, 0, 0, 1);
    return ry * rx * rz;
}

std::optional<Surface> Disc::at(double u, double v) const {
    if (u * u + v * v > radius_ * radius_)
        return std::nullopt;
    return Surface{0, albedo_};
}

std::optional<Surface> Rectangle::at(double u, double v) const {
    if (std::abs(u) > halfW_ || std::abs(v) > halfH_)
        return std::nullopt;
    return Surface{0, albedo_};
}

Chessboard::Chessboard(int cols, int rows, double squareMm, double marginMm, Rgb dark, Rgb light)
    : cols_(cols), rows_(rows), square_(squareMm), margin_(marginMm), dark_(dark), light_(light) {}

std::optional<Surface> Chessboard::at(double u, double v) const {
    const double halfW = 0.5 * square_ * (cols_ + 1), halfH = 0.5 * square_ * (rows_ + 1);
    if (std::abs(u) > halfW + margin_ || std::abs(v) > halfH + margin_)
        return std::nullopt;
    if (std::abs(u) >= halfW || std::abs(v) >= halfH)
        return Surface{0, light_}; // the margin
    const int i = std::min(cols_, static_cast<int>(std::floor((u + halfW) / square_)));
    const int j = std::min(rows_, static_cast<int>(std::floor((v + halfH) / square_)));
    return Surface{1 + j * (cols_ + 1) + i, (i + j) % 2 == 0 ? dark_ : light_};
}

cv::Vec2d Chessboard::innerCorner(int c, int r) const {
    return {(c + 1 - 0.5 * (cols_ + 1)) * square_, (r + 1 - 0.5 * (rows_ + 1)) * square_};
}

double Lighting::irradiance(const Vec3& point, const Vec3& normal) const {
    const double falloff = 1 + (gradientPerM[0] * point[0] + gradientPerM[1] * point[1]) / 1000.0;
    return level * std::max(0.0, falloff) * std::abs(normal[2]);
}

namespace {

// The Planckian locus' CIE 1931 (x, y) at `kelvin` (Kim et al., US patent 7024034, 1667-25000 K).
cv::Vec2d planckianXy(double kelvin) {
    const double t = kelvin, t2 = t * t, t3 = t2 * t;
    const double x = t <= 4000 ? -0.2661239e9 / t3 - 0.2343589e6 / t2 + 0.8776956e3 / t + 0.179910
                               : -3.0258469e9 / t3 + 2.1070379e6 / t2 + 0.2226347e3 / t + 0.240390;
    const double x2 = x * x, x3 = x2 * x;
    const double y = t <= 2222   ? -1.1063814 * x3 - 1.34811020 * x2 + 2.18555832 * x - 0.20219683
                     : t <= 4000 ? -0.9549476 * x3 - 1.37418593 * x2 + 2.09137015 * x - 0.16748867
                                 : 3.0817580 * x3 - 5.87338670 * x2 + 3.75112997 * x - 0.37001483;
    return {x, y};
}

// Linear sRGB (D65) of the chromaticity (x, y) at luminance Y = 1.
Rgb linearRgbOfXy(const cv::Vec2d& xy) {
    const cv::Vec3d xyz(xy[0] / xy[1], 1, (1 - xy[0] - xy[1]) / xy[1]);
    const cv::Matx33d toRgb(3.2406, -1.5372, -0.4986, -0.9689, 1.8758, 0.0415, 0.0557, -0.2040,
                            1.0570);
    return toRgb * xyz;
}

} // namespace

Rgb lampColour(double kelvin, double balancedKelvin) {
    const Rgb lamp = linearRgbOfXy(planckianXy(kelvin));
    const Rgb white = linearRgbOfXy(planckianXy(balancedKelvin));
    const Rgb tint(lamp[0] / white[0], lamp[1] / white[1], lamp[2] / white[2]);
    return tint * (1 / (0.2126 * tint[0] + 0.7152 * tint[1] + 0.0722 * tint[2]));
}

std::optional<cv::Vec3d> srgbColour(std::string_view name) {
    static const std::map<std::string_view, cv::Vec3d> named{
        {"ruby", {134, 26, 34}},    // RAL 3003 ruby red
        {"paper", {236, 233, 222}}, // off-white printer paper
        {"orange", {218, 110, 0}},  // RAL 2000 yellow orange
        {"black", {25, 25, 25}},    {"white", {245, 245, 245}},
    };
    if (const auto it = named.find(name); it != named.end())
        return it->second;
    const auto c = parseTriple(name);
    if (!c || std::any_of(c->val, c->val + 3, [](double v) { return v < 0 || v > 255; }))
        return std::nullopt;
    return c;
}

Rgb linearFromSrgb(const cv::Vec3d& srgb255) {
    Rgb out;
    for (int i = 0; i < 3; ++i) {
        const double c = srgb255[i] / 255.0;
        out[i] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    }
    return out;
}

SceneObject paperBackground(double zMm, Rgb albedo) {
    return {"background", Pose{{0, 0, zMm}, Mat3::eye()}, std::make_shared<Fill>(albedo)};
}

tl::expected<SceneObject, std::string> parseObject(std::string_view spec) {
    auto fail = [&](const std::string& why) {
        return tl::unexpected("object '" + std::string(spec) + "': " + why);
    };
    const auto colon = spec.find(':');
    const std::string kind(spec.substr(0, colon));
    std::map<std::string, std::string> keys;
    if (colon != std::string_view::npos) {
        std::string_view rest = spec.substr(colon + 1);
        while (!rest.empty()) {
            const auto comma = rest.find(',');
            const std::string_view item = rest.substr(0, comma);
            const auto eq = item.find('=');
            if (eq == std::string_view::npos)
                return fail("'" + std::string(item) + "' is not key=value");
            keys[std::string(item.substr(0, eq))] = std::string(item.substr(eq + 1));
            rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
        }
    }
    std::map<std::string, double> numbers{
        {"x", 0},  {"y", 0},  {"z", 350},  {"yaw", 0},  {"pitch", 0},   {"roll", 0},   {"d", 82},
        {"w", 80}, {"h", 80}, {"cols", 9}, {"rows", 6}, {"square", 25}, {"margin", 20}};
    std::string colour = "ruby", dark = "black", light = "white";
    for (const auto& [key, text] : keys) {
        if (key == "colour" || key == "color" || key == "dark" || key == "light") {
            (key == "dark" ? dark : key == "light" ? light : colour) = text;
            continue;
        }
        if (!numbers.contains(key))
            return fail("unknown key '" + key +
                        "' (x y z yaw pitch roll d w h colour; chess: cols rows square margin "
                        "dark light)");
        const auto v = parseNumber(text);
        if (!v)
            return fail(key + "='" + text + "' is not a number");
        numbers[key] = *v;
    }
    std::optional<Rgb> albedos[3];
    const std::string* names[3] = {&colour, &dark, &light};
    for (int i = 0; i < 3; ++i) {
        const auto srgb = srgbColour(*names[i]);
        if (!srgb)
            return fail("unknown colour '" + *names[i] +
                        "' (ruby paper orange black white or R/G/B)");
        albedos[i] = linearFromSrgb(*srgb);
    }
    const Rgb albedo = *albedos[0];
    SceneObject object;
    object.label = kind;
    object.pose.position = {numbers["x"], numbers["y"], numbers["z"]};
    object.pose.rotation = rotationDeg(numbers["yaw"], numbers["pitch"], numbers["roll"]);
    if (numbers["z"] <= 0)
        return fail("z must be in front of the rig (> 0 mm)");
    if (kind == "disc") {
        if (numbers["d"] <= 0)
            return fail("d must be positive");
        object.shape = std::make_shared<Disc>(numbers["d"], albedo);
    } else if (kind == "rect") {
        if (numbers["w"] <= 0 || numbers["h"] <= 0)
            return fail("w and h must be positive");
        object.shape = std::make_shared<Rectangle>(numbers["w"], numbers["h"], albedo);
    } else if (kind == "chess") {
        const double cols = numbers["cols"], rows = numbers["rows"];
        if (cols < 2 || rows < 2 || cols > 50 || rows > 50 || cols != std::floor(cols) ||
            rows != std::floor(rows))
            return fail("cols and rows must be whole numbers of inner corners, 2..50");
        if (numbers["square"] <= 0 || numbers["margin"] < 0)
            return fail("square must be positive and margin not negative");
        object.shape = std::make_shared<Chessboard>(static_cast<int>(cols), static_cast<int>(rows),
                                                    numbers["square"], numbers["margin"],
                                                    *albedos[1], *albedos[2]);
    } else {
        return fail("unknown kind '" + kind + "' (disc, rect, chess)");
    }
    return object;
}

} // namespace rangefinder::render
