// Range checks for the vision settings, naming the config key that is wrong.
#include "app/vision/settings.h"

#include <sstream>

namespace rangefinder::vision {
namespace {

std::optional<std::string> checkRange(const char* key, double value, double lo, double hi) {
    if (value >= lo && value <= hi)
        return std::nullopt;
    std::ostringstream out;
    out << key << ": " << value << " is outside " << lo << ".." << hi;
    return out.str();
}

} // namespace

std::optional<std::string> validate(const VisionSettings& s) {
    const RedThreshold& r = s.red;
    const struct {
        const char* key;
        double value, lo, hi;
    } ranges[] = {
        {"vision.hue_low_min", double(r.hueLowMin), 0, 179},
        {"vision.hue_low_max", double(r.hueLowMax), 0, 179},
        {"vision.hue_high_min", double(r.hueHighMin), 0, 179},
        {"vision.hue_high_max", double(r.hueHighMax), 0, 179},
        {"vision.sat_min", double(r.satMin), 0, 255},
        {"vision.sat_max", double(r.satMax), 0, 255},
        {"vision.val_min", double(r.valMin), 0, 255},
        {"vision.val_max", double(r.valMax), 0, 255},
        {"vision.erode_iterations", double(s.erodeIterations), 0, 20},
        {"vision.erode_kernel_size", double(s.erodeKernelSize), 1, 15},
        {"vision.min_area_px", s.minAreaPx, 1, 1e8},
        {"vision.min_roundness", s.minRoundness, 0, 1},
        {"vision.border_margin_px", double(s.borderMarginPx), 0, 100},
    };
    for (const auto& range : ranges)
        if (auto error = checkRange(range.key, range.value, range.lo, range.hi))
            return error;
    if (r.hueLowMin > r.hueLowMax)
        return "vision.hue_low_min: greater than vision.hue_low_max";
    if (r.hueHighMin > r.hueHighMax)
        return "vision.hue_high_min: greater than vision.hue_high_max";
    if (r.satMin > r.satMax)
        return "vision.sat_min: greater than vision.sat_max";
    if (r.valMin > r.valMax)
        return "vision.val_min: greater than vision.val_max";
    if (s.erodeKernelSize % 2 == 0)
        return "vision.erode_kernel_size: must be odd";
    return std::nullopt;
}

} // namespace rangefinder::vision
