// SPDX-License-Identifier: Apache-2.0
// `rangefinder config`: print the documented example settings, or check a settings file.
#include <memory>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/config/config.h"
#include "app/config/profile.h"
#include "app/telemetry/unit_dropin.h"

namespace rangefinder::cli {
namespace {

struct ConfigOptions {
    bool example = false;
    std::string check;
    std::string mqttUnit;
};

// The unit's drop-in for the broker the settings name.
int printMqttUnit(const std::string& path, Streams io) {
    auto c = config::load(path);
    if (!c) {
        io.err << "rangefinder config: " << c.error() << "\n";
        return kBadConfig;
    }
    if (!c->mqtt.enabled) {
        io.err << "rangefinder config: " << path
               << ": [mqtt] enabled is false: the service needs no network\n";
        return kBadInput;
    }
    telemetry::BrokerAddresses broker;
    if (c->mqtt.socket.empty()) {
        auto found = telemetry::brokerAddresses(c->mqtt.host);
        if (!found) {
            io.err << "rangefinder config: " << path << ": " << found.error() << "\n";
            return kBadInput;
        }
        broker = *found;
    }
    io.out << telemetry::unitDropIn(c->mqtt, broker);
    return kMeasured;
}

int runConfig(const ConfigOptions& opt, Streams io) {
    if (!opt.mqttUnit.empty())
        return printMqttUnit(opt.mqttUnit, io);
    if (opt.example) {
        io.out << config::example();
        return kMeasured;
    }
    auto c = config::load(opt.check);
    if (!c) {
        io.err << "rangefinder config: " << c.error() << "\n";
        return kBadConfig;
    }
    if (auto model = config::makeModel(*c); !model) { // the profile it names, read and checked
        io.err << "rangefinder config: " << model.error() << "\n";
        return kBadConfig;
    }
    io.out << opt.check << ": ok\n";
    return kMeasured;
}

} // namespace

tl::expected<config::Config, std::string> loadConfigOption(const std::string& path) {
    if (path.empty())
        return config::Config{};
    return config::load(path);
}

void addConfigCommand(CLI::App& app, Action& action) {
    auto opt = std::make_shared<ConfigOptions>();
    CLI::App* cmd = app.add_subcommand("config", "Print the example settings or check a file");
    auto* example = cmd->add_flag("--example", opt->example,
                                  "Print every setting with its meaning and default");
    auto* check = cmd->add_option("--check", opt->check, "Check a settings file (TOML)");
    auto* unit = cmd->add_option("--mqtt-unit", opt->mqttUnit,
                                 "Print the systemd drop-in that lets the service reach the "
                                 "[mqtt] broker of this settings file, and nothing else");
    example->excludes(check);
    unit->excludes(example)->excludes(check);
    cmd->require_option(1);
    cmd->footer("Exit codes: 0 ok, 2 usage (or --mqtt-unit with MQTT off or a host that does "
                "not resolve), 78 the file has a bad setting (file:line: key).");
    cmd->callback([opt, &action] { action = [opt](Streams io) { return runConfig(*opt, io); }; });
}

} // namespace rangefinder::cli
