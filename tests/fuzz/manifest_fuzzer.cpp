// SPDX-License-Identifier: Apache-2.0
// Fuzzes the dataset manifest reader (parseManifest, the text readManifest reads).
#include <cstring>
#include <sstream>

#include "drivers/camera/dataset.h"
#include "tests/fuzz/fuzz_support.h"

using namespace rangefinder;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in{std::string(fuzz::text(data, size))};
    const auto dataset = drivers::parseManifest(in, "/fuzz");
    if (!dataset) {
        // "DIR/manifest.csv:LINE: what", quoted as the other messages quote paths.
        fuzz::check(dataset.error().find("/fuzz/manifest.csv") != std::string::npos,
                    "error: " + dataset.error());
        return 0;
    }
    for (const auto& row : dataset->rows) {
        fuzz::check(!row.left.empty() && !row.right.empty(), "an empty path accepted");
        fuzz::check(std::strlen(row.left.c_str()) == row.left.size(), "a NUL in the left path");
        fuzz::check(std::strlen(row.right.c_str()) == row.right.size(), "a NUL in the right path");
        if (row.actualCm)
            fuzz::check(*row.actualCm >= drivers::kMinActualCm &&
                            *row.actualCm <= drivers::kMaxActualCm,
                        "actual_cm out of its range");
        fuzz::check(row.extra.size() + 2 <= dataset->columns.size(), "more cells than columns");
    }
    return 0;
}
