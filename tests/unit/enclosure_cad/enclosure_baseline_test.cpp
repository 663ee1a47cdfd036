// SPDX-License-Identifier: Apache-2.0
// The body's camera bar (enclosure_cad/parameters.scad) holds the cameras at the software's default
// baseline.
#include <fstream>
#include <istream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/ranging/rig.h"

namespace {

const std::string kParameters =
    std::string(RANGEFINDER_SOURCE_DIR) + "/enclosure_cad/parameters.scad";

// The numbers assigned to `name` at the start of a line (`name = 80;`), `//` comments ignored.
std::vector<double> scadAssignments(std::istream& in, const std::string& name) {
    const std::regex assignment("^\\s*" + name + "\\s*=\\s*([-+]?[0-9]*\\.?[0-9]+)\\s*;");
    std::vector<double> values;
    std::string line;
    while (std::getline(in, line)) {
        line = line.substr(0, line.find("//"));
        std::smatch match;
        if (std::regex_search(line, match, assignment)) {
            values.push_back(std::stod(match[1].str()));
        }
    }
    return values;
}

std::vector<double> parameter(const std::string& name) {
    std::ifstream file(kParameters);
    EXPECT_TRUE(file.good()) << "cannot read " << kParameters;
    return scadAssignments(file, name);
}

} // namespace

TEST(AScadAssignmentReader, FindsTheValueAndSkipsCommentsAndLongerNames) {
    std::istringstream scad("camera_baseline_x = 3;\n"
                            "// camera_baseline = 1;\n"
                            "  camera_baseline = 80.5; // mm\n"
                            "y = camera_baseline;\n");
    EXPECT_EQ(scadAssignments(scad, "camera_baseline"), std::vector<double>{80.5});
}

TEST(TheEnclosureParameters, NameTheCameraBaselineOnce) {
    EXPECT_EQ(parameter("camera_baseline").size(), 1u);
}

TEST(TheEnclosureParameters, HoldTheCamerasAtTheSoftwaresDefaultBaseline) {
    const auto baseline = parameter("camera_baseline");
    ASSERT_EQ(baseline.size(), 1u);
    EXPECT_DOUBLE_EQ(baseline.front(), rangefinder::ranging::kDefaultRig.baselineMm)
        << "enclosure_cad/parameters.scad and app/ranging/rig.h disagree on the camera baseline";
}
