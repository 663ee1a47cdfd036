// SPDX-License-Identifier: Apache-2.0
// Ray casting, supersampling and the sensor model of the stereo scene renderer.
#include "tests/tools/render_stereo/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgcodecs.hpp>

namespace rangefinder::render {
namespace {

struct Hit {
    int object = -1; // index into scene.objects; objects.size() for the background
    int region = 0;
    Rgb albedo;
    Vec3 point, normal;

    bool samePatch(const Hit& other) const {
        return object == other.object && region == other.region;
    }
};

// The nearest surface along origin + t * dir (t > 0).
Hit trace(const Scene& scene, const Vec3& origin, const Vec3& dir) {
    Hit best;
    double bestT = std::numeric_limits<double>::infinity();
    auto tryObject = [&](const SceneObject& o, int index) {
        const Vec3 n(o.pose.rotation(0, 2), o.pose.rotation(1, 2), o.pose.rotation(2, 2));
        const double denom = n.dot(dir);
        if (std::abs(denom) < 1e-15)
            return;
        const double t = n.dot(o.pose.position - origin) / denom;
        if (!(t > 0) || t >= bestT)
            return;
        const Vec3 p = origin + t * dir;
        const Vec3 local = o.pose.rotation.t() * (p - o.pose.position);
        const std::optional<Surface> s = o.shape->at(local[0], local[1]);
        if (!s)
            return;
        bestT = t;
        best = {index, s->region, s->albedo, p, n};
    };
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
        tryObject(scene.objects[i], static_cast<int>(i));
    if (best.object < 0 && scene.background.shape)
        tryObject(scene.background, static_cast<int>(scene.objects.size()));
    return best;
}

class Caster {
public:
    Caster(const Scene& scene, const CameraModel& camera, const Pose& pose)
        : scene_(scene), camera_(camera), pose_(pose) {}

    // The surface seen through distorted pixel position (u, v).
    Hit at(double u, double v) const { return along(camera_.undistort(u, v)); }

    // The surface seen along the ray through normalized, undistorted image point xy.
    Hit along(const cv::Vec2d& xy) const {
        const Vec3 dir = pose_.rotation * Vec3(xy[0], xy[1], 1);
        return trace(scene_, pose_.position, dir);
    }

    Rgb shade(const Hit& hit) const {
        if (hit.object < 0)
            return {0, 0, 0};
        return hit.albedo.mul(scene_.light.colour) * scene_.light.irradiance(hit.point, hit.normal);
    }

    // Lens vignetting along a ray: 1 - v (1 - cos^4 of the field angle).
    double vignette(const cv::Vec2d& xy) const {
        const double cos2 = 1 / (1 + xy[0] * xy[0] + xy[1] * xy[1]);
        return 1 - camera_.vignette * (1 - cos2 * cos2);
    }

private:
    const Scene& scene_;
    const CameraModel& camera_;
    const Pose& pose_;
};

double srgbEncode(double linear) {
    linear = std::clamp(linear, 0.0, 1.0);
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
}

// A separable Gaussian of sigma pixels with replicated borders, in double precision and a
// fixed summation order, so the result does not depend on the CPU's vector unit.
void blur(cv::Mat& image, double sigma) {
    if (sigma <= 0)
        return;
    const int radius = static_cast<int>(std::ceil(3 * sigma));
    std::vector<double> kernel(2 * radius + 1);
    double sum = 0;
    for (int i = -radius; i <= radius; ++i)
        sum += kernel[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
    for (double& k : kernel)
        k /= sum;
    const int w = image.cols, h = image.rows;
    cv::Mat tmp(h, w, CV_64FC3);
    for (int y = 0; y < h; ++y) {
        const auto* src = image.ptr<cv::Vec3d>(y);
        auto* dst = tmp.ptr<cv::Vec3d>(y);
        for (int x = 0; x < w; ++x) {
            cv::Vec3d acc(0, 0, 0);
            for (int i = -radius; i <= radius; ++i)
                acc += kernel[i + radius] * src[std::clamp(x + i, 0, w - 1)];
            dst[x] = acc;
        }
    }
    for (int y = 0; y < h; ++y) {
        auto* dst = image.ptr<cv::Vec3d>(y);
        for (int x = 0; x < w; ++x) {
            cv::Vec3d acc(0, 0, 0);
            for (int i = -radius; i <= radius; ++i)
                acc += kernel[i + radius] * tmp.ptr<cv::Vec3d>(std::clamp(y + i, 0, h - 1))[x];
            dst[x] = acc;
        }
    }
}

} // namespace

cv::Mat renderRadiance(const Scene& scene, const CameraModel& camera, const Pose& cameraPose,
                       const RenderOptions& options) {
    const Caster cast(scene, camera, cameraPose);
    const int w = camera.width, h = camera.height;
    const int n = std::max(1, options.supersample);

    // What each pixel corner sees; a pixel with four equal corners is one patch.
    std::vector<Hit> corners(static_cast<std::size_t>(w + 1) * (h + 1));
    for (int y = 0; y <= h; ++y)
        for (int x = 0; x <= w; ++x)
            corners[static_cast<std::size_t>(y) * (w + 1) + x] = cast.at(x - 0.5, y - 0.5);

    cv::Mat radiance(h, w, CV_64FC3);
    for (int y = 0; y < h; ++y) {
        auto* row = radiance.ptr<cv::Vec3d>(y);
        for (int x = 0; x < w; ++x) {
            const auto corner = [&](int dx, int dy) -> const Hit& {
                return corners[static_cast<std::size_t>(y + dy) * (w + 1) + x + dx];
            };
            const bool uniform = corner(0, 0).samePatch(corner(1, 0)) &&
                                 corner(0, 0).samePatch(corner(0, 1)) &&
                                 corner(0, 0).samePatch(corner(1, 1));
            const cv::Vec2d centre = camera.undistort(x, y);
            Rgb value;
            if (uniform && !options.supersampleAll) {
                value = cast.shade(cast.along(centre));
            } else {
                Rgb acc(0, 0, 0);
                for (int sy = 0; sy < n; ++sy)
                    for (int sx = 0; sx < n; ++sx)
                        acc +=
                            cast.shade(cast.at(x - 0.5 + (sx + 0.5) / n, y - 0.5 + (sy + 0.5) / n));
                value = acc * (1.0 / (n * n));
            }
            row[x] = value * cast.vignette(centre);
        }
    }
    return radiance;
}

cv::Mat renderCoverage(const Scene& scene, const CameraModel& camera, const Pose& cameraPose,
                       std::string_view label, int supersample) {
    const Caster cast(scene, camera, cameraPose);
    const int n = std::max(1, supersample);
    cv::Mat coverage(camera.height, camera.width, CV_64FC1);
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            int inside = 0;
            for (int sy = 0; sy < n; ++sy)
                for (int sx = 0; sx < n; ++sx) {
                    const Hit hit = cast.at(x - 0.5 + (sx + 0.5) / n, y - 0.5 + (sy + 0.5) / n);
                    inside += hit.object >= 0 &&
                              hit.object < static_cast<int>(scene.objects.size()) &&
                              scene.objects[hit.object].label == label;
                }
            coverage.at<double>(y, x) = static_cast<double>(inside) / (n * n);
        }
    return coverage;
}

cv::Mat expose(const cv::Mat& radiance, const CameraModel& camera, Prng& noise) {
    cv::Mat lin = radiance.clone();
    const Rgb gain = camera.gain * camera.exposure;
    for (int y = 0; y < lin.rows; ++y) {
        auto* row = lin.ptr<cv::Vec3d>(y);
        for (int x = 0; x < lin.cols; ++x)
            row[x] = row[x].mul(gain);
    }
    blur(lin, camera.blurSigmaPx);
    cv::Mat bgr(lin.rows, lin.cols, CV_8UC3);
    for (int y = 0; y < lin.rows; ++y) {
        const auto* src = lin.ptr<cv::Vec3d>(y);
        auto* dst = bgr.ptr<cv::Vec3b>(y);
        for (int x = 0; x < lin.cols; ++x)
            for (int c = 0; c < 3; ++c) {
                double v = 255 * srgbEncode(src[x][c]);
                const double sigma =
                    std::sqrt(camera.readNoiseDn * camera.readNoiseDn + camera.shotNoiseDn * v);
                v += sigma * noise.normal();
                dst[x][2 - c] = static_cast<unsigned char>(std::clamp(std::round(v), 0.0, 255.0));
            }
    }
    return bgr;
}

std::optional<std::string> writeFrame(const std::filesystem::path& path, const cv::Mat& bgr,
                                      int jpegQuality) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    const bool jpeg = ext == ".jpg" || ext == ".jpeg";
    if (!jpeg && ext != ".png")
        return path.string() + ": the extension must be .png, .jpg or .jpeg";
    const int quality = jpegQuality > 0 ? jpegQuality : 90;
    const std::vector<int> jpegParams{cv::IMWRITE_JPEG_QUALITY, quality, cv::IMWRITE_JPEG_OPTIMIZE,
                                      1};
    cv::Mat frame = bgr;
    try {
        if (!jpeg && jpegQuality > 0) {
            std::vector<unsigned char> bytes;
            cv::imencode(".jpg", bgr, bytes, jpegParams);
            frame = cv::imdecode(bytes, cv::IMREAD_COLOR);
        }
        const bool written =
            jpeg ? cv::imwrite(path.string(), frame, jpegParams)
                 : cv::imwrite(path.string(), frame, {cv::IMWRITE_PNG_COMPRESSION, 9});
        if (!written)
            return path.string() + ": cannot write the image";
    } catch (const cv::Exception& e) {
        return path.string() + ": cannot write the image: " + e.what();
    }
    return std::nullopt;
}

} // namespace rangefinder::render
