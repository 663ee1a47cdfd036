// SPDX-License-Identifier: Apache-2.0
// Consistency checks of the vision settings, naming the config key that is wrong.
#include "app/vision/settings.h"

namespace rangefinder::vision {
std::optional<std::string> validate(const VisionSettings& s) {
    const RedThreshold& r = s.red;
    if (r.hueLowMin > r.hueLowMax)
        return "vision.hue_low_min: greater than vision.hue_low_max";
    if (r.hueHighMin > r.hueHighMax)
        return "vision.hue_high_min: greater than vision.hue_high_max";
    if (r.satMin > r.satMax)
        return "vision.sat_min: greater than vision.sat_max";
    if (r.valMin > r.valMax)
        return "vision.val_min: greater than vision.val_max";
    if (s.erodeKernelSize < 1 || s.erodeKernelSize % 2 == 0)
        return "vision.erode_kernel_size: must be odd";
    if (s.erodeIterations < 0)
        return "vision.erode_iterations: must not be negative";
    return std::nullopt;
}

} // namespace rangefinder::vision
