// SPDX-License-Identifier: Apache-2.0
// Fuzzes the settings loader: config::parse, and what it writes back (effective) read again.
#include "app/config/config.h"
#include "app/config/profile.h"
#include "base/log/log.h"
#include "tests/fuzz/fuzz_support.h"

using namespace rangefinder;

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
        (void)config::makeModel(*settings);
    return 0;
}
