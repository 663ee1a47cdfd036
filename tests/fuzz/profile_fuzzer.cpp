// SPDX-License-Identifier: Apache-2.0
// Fuzzes the profile loader: parseProfile, profileText read back, and the model it makes.
#include <cmath>

#include "app/config/profile.h"
#include "app/ranging/fused_model.h"
#include "base/log/log.h"
#include "tests/fuzz/fuzz_support.h"

using namespace rangefinder;

namespace {

// A disc of `area` px around (cx, 240), as the detector reports one.
vision::Blob disc(double area, double cx) {
    vision::Blob b;
    b.area = area;
    b.centroid = {cx, 240};
    const int r = static_cast<int>(std::sqrt(area / M_PI));
    b.box = {static_cast<int>(cx) - r, 240 - r, 2 * r, 2 * r};
    b.roundness = 0.95;
    b.round = true;
    b.outline = {{b.box.x, 240},
                 {static_cast<int>(cx), b.box.y},
                 {b.box.x + b.box.width, 240},
                 {static_cast<int>(cx), b.box.y + b.box.height}};
    return b;
}

// A distance is a finite number of centimetres in front of the rig.
void checkDistance(std::optional<double> cm, const std::string& what) {
    if (cm)
        fuzz::check(std::isfinite(*cm) && *cm > 0, what + ": " + std::to_string(*cm) + " cm");
}

// The model measures the disc: every distance it gives (the reading's, each camera's, each
// method's) is one, and when a method answered the reading has a distance.
void measureWith(const config::Profile& profile) {
    auto model = ranging::makeCalibratedModel(profile.area, profile.stereo);
    if (!model)
        return;
    const auto estimate = (*model)->estimate(disc(13466, 340), disc(13100, 300));
    checkDistance(estimate.distanceCm, "the distance");
    checkDistance(estimate.leftCm, "the left camera's distance");
    checkDistance(estimate.rightCm, "the right camera's distance");
    for (const ranging::MethodEstimate& m : estimate.methods)
        checkDistance(m.distanceCm, m.method + "'s distance");
    fuzz::check(estimate.methods.empty() || estimate.distanceCm,
                "no distance, though " + std::to_string(estimate.methods.size()) +
                    " method(s) answered");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool quiet = log::configure(log::Sink::Stderr, "off");
    (void)quiet;
    const auto profile = config::parseProfile(fuzz::text(data, size), "fuzz-profile.toml");
    if (!profile) {
        fuzz::check(profile.error().starts_with("fuzz-profile.toml:"), "error: " + profile.error());
        return 0;
    }
    // What `calibrate` would write of it reads back to the same text.
    const std::string written = config::profileText(*profile);
    const auto reread = config::parseProfile(written, "written.toml");
    if (!reread)
        fuzz::broken("profileText() is refused: " + reread.error() + "\n" + written);
    fuzz::check(config::profileText(*reread) == written, "profileText() changed on reading back");
    measureWith(*profile);
    return 0;
}
