// SPDX-License-Identifier: Apache-2.0
// Fuzzes the settings loader: config::parse, and what it writes back (effective) read again.
#include <cmath>

#include "app/config/config.h"
#include "app/config/profile.h"
#include "app/ranging/polynomial.h"
#include "base/log/log.h"
#include "tests/fuzz/fuzz_support.h"

using namespace rangefinder;

namespace {

// A disc of `area` px, as the detector reports one.
vision::Blob disc(double area) {
    vision::Blob b;
    b.area = area;
    b.centroid = {320, 240};
    b.roundness = 0.95;
    b.round = true;
    return b;
}

// Settings without a profile make the model of their cubic: it is made (the loader refused
// what it could not make), and each camera's distance it gives is in front of the rig and a
// root of that cubic at the camera's area.
void checkModel(const config::Config& settings) {
    const auto model = config::makeModel(settings);
    if (!model)
        fuzz::broken("accepted settings make no model: " + model.error());
    const ranging::Cubic cubic{settings.ranging.cubic};
    const auto estimate = (*model)->estimate(disc(13466), disc(13100));
    for (const auto& [cm, area] :
         {std::pair{estimate.leftCm, 13466.0}, {estimate.rightCm, 13100.0}}) {
        if (!cm)
            continue;
        const double x = *cm;
        fuzz::check(std::isfinite(x) && x > 0, "a distance of " + std::to_string(x) + " cm");
        double scale = area; // the size of the terms, for the rounding of a root
        for (int i = 0; i < 4; ++i)
            scale += std::abs(cubic.c[i] * std::pow(x, i));
        fuzz::check(std::abs(cubic(x) - area) <= 1e-6 * scale,
                    std::to_string(x) + " cm is no root of the settings' cubic at " +
                        std::to_string(area) + " px");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool quiet = log::configure(log::Sink::Stderr, "off");
    (void)quiet;
    const auto settings = config::parse(fuzz::text(data, size), "fuzz.toml");
    if (!settings) {
        // Bad settings are one line naming the file (exit 78's message).
        fuzz::check(settings.error().starts_with("fuzz.toml:"), "error: " + settings.error());
        return 0;
    }
    // Accepted settings written back as TOML (stored with every reading) read back the same.
    const std::string written = config::effective(*settings);
    const auto reread = config::parse(written, "effective.toml");
    if (!reread)
        fuzz::broken("effective() is refused: " + reread.error() + "\n" + written);
    fuzz::check(config::effective(*reread) == written, "effective() changed on reading back");
    if (settings->ranging.profile.empty()) // a profile is a file: the profile harness has it
        checkModel(*settings);
    return 0;
}
