// SPDX-License-Identifier: Apache-2.0
// The appliance README's state diagram (app/appliance/states.dot) has exactly the states of the
// code.
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "app/appliance/appliance.h"

namespace rangefinder::appliance {
namespace {

// The node statements of a .dot file: lines `name [label=...]`.
std::set<std::string> nodesOf(const std::string& path) {
    std::ifstream in(path);
    std::set<std::string> nodes;
    const std::regex node(R"(^\s*([a-z_]+)\s*\[label=)");
    for (std::string line; std::getline(in, line);)
        if (std::smatch m; std::regex_search(line, m, node))
            nodes.insert(m[1]);
    return nodes;
}

TEST(TheStateDiagram, DrawsEveryStateOfTheApplianceAndNoOther) {
    std::set<std::string> states;
    for (int i = 0; i <= static_cast<int>(State::PoweringOff); ++i)
        states.insert(std::string(toString(static_cast<State>(i))));
    ASSERT_EQ(states.size(), 9u) << "a state was added: draw it in app/appliance/states.dot";
    EXPECT_EQ(nodesOf(RANGEFINDER_SOURCE_DIR "/app/appliance/states.dot"), states);
}

} // namespace
} // namespace rangefinder::appliance
