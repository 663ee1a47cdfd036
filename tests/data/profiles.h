// SPDX-License-Identifier: Apache-2.0
// The two rigs' calibration profiles, each made on first use with the CLI as a user would.
#pragma once

#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "app/config/profile.h"
#include "tests/data/data_support.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::datatest {

// c270: `calibrate` on calib and `calibrate-stereo` on chess_c270; mixed: on calib_mixed and
// chess_mixed. Each is made on first use, once per test binary (each ctest case is a process of
// its own, so a test that needs one rig does not pay for the other's 2-3 s of CPU).
class Profiles {
public:
    static const std::filesystem::path& c270() {
        static const Profiles p("calib", "chess_c270", "c270.toml");
        return p.path_;
    }
    static const std::filesystem::path& mixed() {
        static const Profiles p("calib_mixed", "chess_mixed", "mixed.toml");
        return p.path_;
    }

private:
    Profiles(const char* calib, const char* chess, const char* name) : path_(dir_ / name) {
        const auto area = runCli({"calibrate", "--dataset", dataDir(calib).string(), "--out",
                                  path_.string(), "--no-plot"});
        EXPECT_EQ(area.code, 0) << area.err;
        std::cout << area.out;
        const auto stereo =
            runCli({"calibrate-stereo", "--dataset", dataDir(chess).string(), "--board", "9x6",
                    "--square-mm", "25", "--out", path_.string()});
        EXPECT_EQ(stereo.code, 0) << stereo.err;
        std::cout << stereo.out;
    }
    test::TempDir dir_; // first: path_ is in it
    std::filesystem::path path_;
};

inline config::Profile profile(const std::filesystem::path& path) {
    auto p = config::readProfile(path);
    EXPECT_TRUE(p) << (p ? "" : p.error());
    return p ? *p : config::Profile{};
}

} // namespace rangefinder::datatest
