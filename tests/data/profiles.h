// SPDX-License-Identifier: Apache-2.0
// The two rigs' calibration profiles, made once per test binary with the CLI as a user would.
#pragma once

#include <filesystem>
#include <iostream>
#include <tuple>

#include <gtest/gtest.h>

#include "app/config/profile.h"
#include "tests/data/data_support.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::datatest {

// c270: `calibrate` on calib and `calibrate-stereo` on chess_c270; mixed: on calib_mixed and
// chess_mixed.
class Profiles {
public:
    static const Profiles& get() {
        static const Profiles p;
        return p;
    }
    test::TempDir dir; // first: the paths below are in it
    std::filesystem::path c270, mixed;

private:
    Profiles() : c270(dir / "c270.toml"), mixed(dir / "mixed.toml") {
        for (const auto& [calib, chess, out] : {std::tuple{"calib", "chess_c270", &c270},
                                                std::tuple{"calib_mixed", "chess_mixed", &mixed}}) {
            const auto area = runCli({"calibrate", "--dataset", dataDir(calib).string(), "--out",
                                      out->string(), "--no-plot"});
            EXPECT_EQ(area.code, 0) << area.err;
            std::cout << area.out;
            const auto stereo =
                runCli({"calibrate-stereo", "--dataset", dataDir(chess).string(), "--board", "9x6",
                        "--square-mm", "25", "--out", out->string()});
            EXPECT_EQ(stereo.code, 0) << stereo.err;
            std::cout << stereo.out;
        }
    }
};

inline config::Profile profile(const std::filesystem::path& path) {
    auto p = config::readProfile(path);
    EXPECT_TRUE(p) << (p ? "" : p.error());
    return p ? *p : config::Profile{};
}

} // namespace rangefinder::datatest
