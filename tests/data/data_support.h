// SPDX-License-Identifier: Apache-2.0
// Shared helpers of the recorded-frame tests: dataset paths, the CLI in-process, measuring.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/cli/cli.h"
#include "app/cli/measure_dataset.h"
#include "app/ranging/area_cubic_model.h"
#include "tests/unit/cli/run_cli.h"

namespace rangefinder::datatest {

// The committed frames, or those of RANGEFINDER_DATA_DIR: the same sets re-rendered with other
// seeds (`DATA_DIR=DIR SEED_OFFSET=K tests/tools/make_datasets.sh`), which is how the gates'
// margins were chosen (tests/data/README.md).
inline std::filesystem::path dataDir(const std::string& name = {}) {
    const char* other = std::getenv("RANGEFINDER_DATA_DIR");
    const bool set = other != nullptr && *other != 0;
    return std::filesystem::path(set ? other : RANGEFINDER_TEST_DATA_DIR) / name;
}

// `rangefinder ARGS...` run in this process, exactly as main() would run it.
inline cli::Outcome runCli(std::initializer_list<std::string> args) {
    return cli::rangefinder(std::vector<std::string>(args));
}

// Every pair of a committed dataset, measured with the thesis' cubic (once per test binary).
inline const cli::MeasuredDataset& measure(const std::string& name) {
    static std::map<std::string, cli::MeasuredDataset> cache;
    if (const auto it = cache.find(name); it != cache.end())
        return it->second;
    const ranging::AreaCubicModel model;
    auto measured = cli::measureDataset(dataDir(name), model);
    if (!measured) {
        ADD_FAILURE() << measured.error();
        static const cli::MeasuredDataset empty;
        return empty;
    }
    return cache.emplace(name, std::move(*measured)).first->second;
}

} // namespace rangefinder::datatest
