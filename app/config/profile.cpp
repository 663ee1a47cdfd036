// SPDX-License-Identifier: Apache-2.0
// Reading and writing calibration profiles (toml++), and choosing the distance model.
#include "app/config/profile.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <unistd.h>

#include "app/config/toml_reader.h"
#include "app/ranging/area_cubic_model.h"
#include "app/ranging/fused_model.h"
#include "base/core/errno_text.h"
#include "base/core/regular_file.h"

namespace rangefinder::config {
namespace {

std::string array(std::initializer_list<double> values) {
    std::string s = "[";
    for (const double v : values)
        s += (s.size() > 1 ? ", " : "") + formatNumber(v);
    return s + "]";
}

std::string quoted(const std::string& s) {
    std::ostringstream out;
    out << toml::value<std::string>(s);
    return out.str();
}

// Strict reading of the tables: every key present, of its type and range, none unknown.
class Reader {
public:
    explicit Reader(TomlReader& toml) : toml_(toml) {}

    const toml::table* table(const toml::table& parent, const std::string& path,
                             const std::string& key) {
        known(parent, path, key);
        const toml::node* node = parent.get(key);
        if (!node) {
            fail(parent, join(path, key), "missing table");
            return nullptr;
        }
        if (!node->is_table()) {
            fail(*node, join(path, key), "expected a table");
            return nullptr;
        }
        return node->as_table();
    }

    // A table that may be missing (nullptr then, no error).
    const toml::table* optionalTable(const toml::table& parent, const std::string& path,
                                     const std::string& key) {
        return parent.get(key) ? table(parent, path, key) : nullptr;
    }

    double real(const toml::table& t, const std::string& path, const std::string& key, double lo,
                double hi) {
        const toml::node* node = get(t, path, key);
        if (!node)
            return 0;
        const auto v = TomlReader::number(*node);
        if (!v || !std::isfinite(*v)) {
            fail(*node, join(path, key), "expected a number");
            return 0;
        }
        if (*v < lo || *v > hi) {
            fail(*node, join(path, key),
                 formatNumber(*v) + " is outside " + formatNumber(lo) + ".." + formatNumber(hi));
            return std::clamp(*v, lo, hi); // refused; clamped so a caller's cast stays defined
        }
        return *v;
    }

    std::vector<double> reals(const toml::table& t, const std::string& path, const std::string& key,
                              std::size_t count) {
        const toml::node* node = get(t, path, key);
        if (!node)
            return std::vector<double>(count, 0);
        return toml_.numbers(*node, join(path, key), count).value_or(std::vector<double>(count, 0));
    }

    std::string text(const toml::table& t, const std::string& path, const std::string& key) {
        const toml::node* node = get(t, path, key);
        return node ? toml_.text(*node, join(path, key)).value_or("") : std::string();
    }

    cv::Size size(const toml::table& t, const std::string& path, const std::string& key) {
        const toml::node* node = get(t, path, key); // missing: get() said so
        const auto v = node ? toml_.numbers(*node, join(path, key), 2) : std::nullopt;
        if (!v)
            return {};
        for (const double x : *v)
            if (x < 1 || x > 16384 || x != std::floor(x)) {
                fail(*node, join(path, key), "expected two whole numbers 1..16384");
                return {};
            }
        return {static_cast<int>((*v)[0]), static_cast<int>((*v)[1])};
    }

    ranging::DistanceRange span(const toml::table& t, const std::string& path) {
        const std::vector<double> v = reals(t, path, "span_cm", 2);
        if (!error() && !(v[0] > 0 && v[0] < v[1]))
            fail(*t.get("span_cm"), join(path, "span_cm"),
                 "expected [nearest, farthest] cm, 0 < nearest < farthest");
        return {v[0], v[1]};
    }

    // Keys of `t` that nothing asked for.
    void checkUnknown(const toml::table& t, const std::string& path) {
        for (const auto& [k, node] : t) {
            const std::string key = join(path, std::string(k.str()));
            if (!known_.count(key))
                fail(node, key, "unknown key");
        }
    }

    void fail(const toml::node& node, const std::string& key, const std::string& what) {
        toml_.fail(node, key, what);
    }
    const std::optional<std::string>& error() const { return toml_.error(); }

private:
    static std::string join(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }
    void known(const toml::table&, const std::string& path, const std::string& key) {
        known_.insert(join(path, key));
    }
    const toml::node* get(const toml::table& t, const std::string& path, const std::string& key) {
        known(t, path, key);
        const toml::node* node = t.get(key);
        if (!node)
            fail(t, join(path, key), "missing");
        return node;
    }

    TomlReader& toml_;
    std::set<std::string> known_;
};

ranging::FitResiduals residuals(Reader& r, const toml::table& t, const std::string& path) {
    ranging::FitResiduals f;
    f.n = static_cast<std::size_t>(r.real(t, path, "n", 1, 1e9));
    f.rmsCm = r.real(t, path, "rms_cm", 0, 1e6);
    f.rmsPct = r.real(t, path, "rms_pct", 0, 1e6);
    f.maxPct = r.real(t, path, "max_pct", 0, 1e6);
    return f;
}

ranging::FittedPinhole readPinhole(Reader& r, const toml::table& t, const std::string& path) {
    ranging::FittedPinhole fitted;
    fitted.fit.focalPxCm = r.real(t, path, "focal_px_cm", 1e-9, 1e9);
    fitted.fit.edgeLossPx = r.real(t, path, "edge_loss_px", -1e6, 1e6);
    fitted.residuals = residuals(r, t, path);
    r.checkUnknown(t, path);
    return fitted;
}

std::optional<ranging::AreaCalibration> readArea(Reader& r, const toml::table& root) {
    const toml::table* a = r.table(root, "", "area");
    if (!a)
        return std::nullopt;
    ranging::AreaCalibration cal;
    cal.dataset = r.text(*a, "area", "dataset");
    cal.imageSize = r.size(*a, "area", "image_size");
    cal.span = r.span(*a, "area");
    cal.pairs = static_cast<std::size_t>(r.real(*a, "area", "pairs", 1, 1e9));
    cal.distances = static_cast<std::size_t>(r.real(*a, "area", "distances", 1, 1e9));
    for (const auto& [name, fitted] : {std::pair{"pinhole_left", &cal.pinholeLeft},
                                       std::pair{"pinhole_right", &cal.pinholeRight}})
        if (const toml::table* t = r.table(*a, "area", name))
            *fitted = readPinhole(r, *t, std::string("area.") + name);
    // Optional: profiles made before the edge fits (or without edges) have none.
    for (const auto& [name, fitted] :
         {std::pair{"edge_left", &cal.edgeLeft}, std::pair{"edge_right", &cal.edgeRight}})
        if (const toml::table* t = r.optionalTable(*a, "area", name))
            *fitted = readPinhole(r, *t, std::string("area.") + name);
    for (const auto& [name, fitted] :
         {std::pair{"cubic_centre", &cal.cubicCentre}, std::pair{"cubic_left", &cal.cubicLeft},
          std::pair{"cubic_right", &cal.cubicRight}}) {
        const std::string path = std::string("area.") + name;
        if (const toml::table* t = r.table(*a, "area", name)) {
            const std::vector<double> c = r.reals(*t, path, "coefficients", 4);
            std::copy(c.begin(), c.end(), fitted->cubic.c.begin());
            fitted->residuals = residuals(r, *t, path);
            r.checkUnknown(*t, path);
        }
    }
    r.checkUnknown(*a, "area");
    return cal;
}

void readCamera(Reader& r, const toml::table& t, const std::string& path,
                ranging::CameraIntrinsics& c) {
    const std::vector<double> f = r.reals(t, path, "focal_px", 2);
    const std::vector<double> centre = r.reals(t, path, "centre_px", 2);
    const std::vector<double> d = r.reals(t, path, "distortion", 5);
    const std::vector<double> sigma = r.reals(t, path, "sigma_px", 4);
    c.rmsPx = r.real(t, path, "rms_px", 0, 1e3);
    if (!r.error() && !(f[0] > 0 && f[1] > 0))
        r.fail(*t.get("focal_px"), path + ".focal_px", "focal lengths must be positive");
    c.matrix = cv::Matx33d(f[0], 0, centre[0], 0, f[1], centre[1], 0, 0, 1);
    for (int i = 0; i < 5; ++i)
        c.distortion[i] = d[i];
    for (int i = 0; i < 4; ++i)
        c.sigma[i] = sigma[i];
    r.checkUnknown(t, path);
}

std::optional<ranging::StereoCalibration> readStereo(Reader& r, const toml::table& root) {
    const toml::table* s = r.table(root, "", "stereo");
    if (!s)
        return std::nullopt;
    ranging::StereoCalibration cal;
    cal.dataset = r.text(*s, "stereo", "dataset");
    cal.pattern = r.size(*s, "stereo", "board");
    cal.squareMm = r.real(*s, "stereo", "square_mm", 1e-6, 1e6);
    cal.imageSize = r.size(*s, "stereo", "image_size");
    cal.views = static_cast<int>(r.real(*s, "stereo", "views", 1, 1e6));
    cal.rmsStereoPx = r.real(*s, "stereo", "rms_stereo_px", 0, 1e3);
    cal.maxTiltDeg = r.real(*s, "stereo", "max_tilt_deg", 0, 90);
    cal.span = r.span(*s, "stereo");
    const std::vector<double> rot = r.reals(*s, "stereo", "rotation", 9);
    const std::vector<double> t = r.reals(*s, "stereo", "translation_mm", 3);
    const double baseline = r.real(*s, "stereo", "baseline_mm", 1e-6, 1e6);
    for (int i = 0; i < 9; ++i)
        cal.rotation.val[i] = rot[i];
    cal.translationMm = {t[0], t[1], t[2]};
    if (!r.error()) {
        const double offOrthonormal =
            cv::norm(cal.rotation.t() * cal.rotation - cv::Matx33d::eye());
        if (!(offOrthonormal < 1e-6) || !(cv::determinant(cal.rotation) > 0))
            r.fail(*s->get("rotation"), "stereo.rotation", "not a rotation matrix");
        else if (!(std::abs(cal.baselineMm() - baseline) <= 1e-6 * baseline))
            r.fail(*s->get("baseline_mm"), "stereo.baseline_mm",
                   "is not the length of translation_mm (" + formatNumber(cal.baselineMm()) + ")");
    }
    if (const toml::table* c = r.table(*s, "stereo", "left"))
        readCamera(r, *c, "stereo.left", cal.left);
    if (const toml::table* c = r.table(*s, "stereo", "right"))
        readCamera(r, *c, "stereo.right", cal.right);
    r.checkUnknown(*s, "stereo");
    return cal;
}

void writeResiduals(std::ostream& out, const ranging::FitResiduals& f) {
    out << "n = " << f.n << "\nrms_cm = " << formatNumber(f.rmsCm)
        << "\nrms_pct = " << formatNumber(f.rmsPct) << "\nmax_pct = " << formatNumber(f.maxPct)
        << "\n";
}

void writeCamera(std::ostream& out, const std::string& name, const ranging::CameraIntrinsics& c) {
    out << "\n[stereo." << name << "]\n"
        << "focal_px = " << array({c.fx(), c.fy()}) << "\n"
        << "centre_px = " << array({c.cx(), c.cy()}) << "\n"
        << "# k1, k2, p1, p2, k3 (OpenCV's model)\n"
        << "distortion = "
        << array({c.distortion[0], c.distortion[1], c.distortion[2], c.distortion[3],
                  c.distortion[4]})
        << "\n"
        << "# one standard deviation of fx, fy, cx, cy\n"
        << "sigma_px = " << array({c.sigma[0], c.sigma[1], c.sigma[2], c.sigma[3]}) << "\n"
        << "rms_px = " << formatNumber(c.rmsPx) << "\n";
}

template <typename Part>
tl::expected<Profile, std::string> update(const std::filesystem::path& path, const Part& part) {
    Profile profile;
    std::error_code ec;
    if (auto why = core::notRegularFile(path))
        return tl::unexpected("cannot write " + path.string() + ": it " + *why);
    if (std::filesystem::exists(path, ec)) {
        auto existing = readProfile(path);
        if (!existing)
            return tl::unexpected("cannot update " + path.string() +
                                  " (remove it or write another file): " + existing.error());
        profile = std::move(*existing);
    }
    if constexpr (std::is_same_v<Part, ranging::AreaCalibration>)
        profile.area = part;
    else
        profile.stereo = part;
    if (profile.area && profile.stereo && profile.area->imageSize != profile.stereo->imageSize)
        return tl::unexpected(path.string() + " holds a calibration for other frames (" +
                              std::to_string(profile.area->imageSize.width) + "x" +
                              std::to_string(profile.area->imageSize.height) + " and " +
                              std::to_string(profile.stereo->imageSize.width) + "x" +
                              std::to_string(profile.stereo->imageSize.height) +
                              "): one profile is for one frame size");
    const std::filesystem::path temp = path.string() + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << profileText(profile);
        out.flush();
        if (!out) {
            const std::string why = core::errnoText(errno);
            std::filesystem::remove(temp, ec);
            return tl::unexpected("cannot write " + temp.string() + ": " + why);
        }
    }
    std::filesystem::rename(temp, path, ec);
    if (ec) {
        std::filesystem::remove(temp, ec);
        return tl::unexpected("cannot write " + path.string() + ": " + ec.message());
    }
    return profile;
}

} // namespace

tl::expected<Profile, std::string> parseProfile(std::string_view text, const std::string& source) {
    TomlReader toml(source);
    const std::optional<toml::table> parsed = toml.parse(text);
    if (!parsed)
        return tl::unexpected(*toml.error());
    const toml::table& root = *parsed;
    Reader r(toml);
    Profile p;
    if (root.contains("area"))
        p.area = readArea(r, root);
    if (root.contains("stereo"))
        p.stereo = readStereo(r, root);
    r.checkUnknown(root, "");
    if (!r.error() && !p.area && !p.stereo)
        return tl::unexpected(source +
                              ":1: neither [area] nor [stereo]: not a calibration profile");
    if (!r.error() && p.area && p.stereo && p.area->imageSize != p.stereo->imageSize)
        r.fail(*root.get("stereo"), "stereo.image_size",
               "differs from area.image_size: the two parts are for different cameras");
    if (r.error())
        return tl::unexpected(*r.error());
    return p;
}

tl::expected<Profile, std::string> readProfile(const std::filesystem::path& path) {
    return readText(path).and_then(
        [&](const std::string& text) { return parseProfile(text, path.string()); });
}

std::string profileText(const Profile& p) {
    std::ostringstream out;
    out << "# rangefinder calibration profile. `rangefinder calibrate` writes the [area] tables,\n"
           "# `rangefinder calibrate-stereo` the [stereo] ones; each replaces only its own.\n";
    if (const auto& a = p.area) {
        out << "\n# Blob area against distance, fitted on pairs at known distances.\n[area]\n"
            << "dataset = " << quoted(a->dataset) << "\n"
            << "image_size = [" << a->imageSize.width << ", " << a->imageSize.height << "]\n"
            << "# the calibrated span: nearest and farthest calibration distance\n"
            << "span_cm = " << array({a->span.minCm, a->span.maxCm}) << "\n"
            << "pairs = " << a->pairs << "\ndistances = " << a->distances << "\n";
        for (const auto& [name, f] :
             {std::pair{"pinhole_left", &a->pinholeLeft},
              std::pair{"pinhole_right", &a->pinholeRight},
              std::pair{"edge_left", a->edgeLeft ? &*a->edgeLeft : nullptr},
              std::pair{"edge_right", a->edgeRight ? &*a->edgeRight : nullptr}}) {
            if (!f)
                continue;
            out << "\n# "
                << (f == &a->pinholeLeft || f == &a->pinholeRight ? "area" : "edge ellipse area")
                << " = pi * (focal_px_cm / d - edge_loss_px)^2; residuals of d over the "
                   "calibration pairs\n[area."
                << name << "]\nfocal_px_cm = " << formatNumber(f->fit.focalPxCm)
                << "\nedge_loss_px = " << formatNumber(f->fit.edgeLossPx) << "\n";
            writeResiduals(out, f->residuals);
        }
        for (const auto& [name, f] :
             {std::pair{"cubic_centre", &a->cubicCentre}, std::pair{"cubic_left", &a->cubicLeft},
              std::pair{"cubic_right", &a->cubicRight}}) {
            out << "\n# area = c0 + c1 d + c2 d^2 + c3 d^3 (the thesis' eq. 3.2, refitted)\n[area."
                << name << "]\ncoefficients = "
                << array({f->cubic.c[0], f->cubic.c[1], f->cubic.c[2], f->cubic.c[3]}) << "\n";
            writeResiduals(out, f->residuals);
        }
    }
    if (const auto& s = p.stereo) {
        const auto& r = s->rotation;
        const auto& t = s->translationMm;
        out << "\n# The stereo rig from chessboard views: a left-camera point X is\n"
               "# rotation * X + translation_mm in the right camera's frame.\n[stereo]\n"
            << "dataset = " << quoted(s->dataset) << "\n"
            << "board = [" << s->pattern.width << ", " << s->pattern.height << "]\n"
            << "square_mm = " << formatNumber(s->squareMm) << "\n"
            << "image_size = [" << s->imageSize.width << ", " << s->imageSize.height << "]\n"
            << "views = " << s->views << "\n"
            << "rms_stereo_px = " << formatNumber(s->rmsStereoPx) << "\n"
            << "max_tilt_deg = " << formatNumber(s->maxTiltDeg) << "\n"
            << "baseline_mm = " << formatNumber(s->baselineMm()) << "\n"
            << "# trusted from 10 cm to where 0.1 px of disparity is 2 % of the distance\n"
            << "span_cm = " << array({s->span.minCm, s->span.maxCm}) << "\n"
            << "rotation = "
            << array({r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1),
                      r(2, 2)})
            << "\n"
            << "translation_mm = " << array({t[0], t[1], t[2]}) << "\n";
        writeCamera(out, "left", s->left);
        writeCamera(out, "right", s->right);
    }
    return out.str();
}

tl::expected<Profile, std::string> updateProfile(const std::filesystem::path& path,
                                                 const ranging::AreaCalibration& part) {
    return update(path, part);
}

tl::expected<Profile, std::string> updateProfile(const std::filesystem::path& path,
                                                 const ranging::StereoCalibration& part) {
    return update(path, part);
}

namespace {

// "FILE:LINE: ranging.profile: ", the line found in the settings' own text.
std::string profileWhere(const Config& config) {
    std::string where = config.source.empty() ? std::string("settings") : config.source.string();
    if (const auto doc = TomlReader(where).parse(config.text))
        if (const toml::node* node = (*doc)["ranging"]["profile"].node())
            where += ":" + std::to_string(node->source().begin.line);
    return where + ": ranging.profile: ";
}

} // namespace

tl::expected<std::unique_ptr<ranging::DistanceModel>, std::string> makeModel(const Config& config) {
    const RangingSettings& r = config.ranging;
    const std::string where = profileWhere(config);
    if (r.profile.empty()) {
        if (r.methods != ranging::Methods::All)
            return tl::unexpected(where + "ranging.methods other than \"all\" needs a profile");
        return std::make_unique<ranging::AreaCubicModel>(
            ranging::Cubic{r.cubic}, r.span, "thesis_cubic", ranging::AreaSource::Centre,
            ranging::kThesisRelativeUncertainty, ranging::ConsistencyRule{r.consistencySigma});
    }
    std::filesystem::path path = r.profile;
    if (path.is_relative() && !config.source.empty())
        path = config.source.parent_path() / path;
    auto profile = readProfile(path);
    if (!profile)
        return tl::unexpected(where + profile.error());
    auto model =
        ranging::makeCalibratedModel(profile->area, profile->stereo, r.areaFit, r.methods,
                                     ranging::ConsistencyRule{r.consistencySigma}, r.maxTiltDeg);
    if (!model)
        return tl::unexpected(where + path.string() + ": " + model.error());
    return std::move(*model);
}

} // namespace rangefinder::config
