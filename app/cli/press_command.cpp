// SPDX-License-Identifier: Apache-2.0
// `rangefinder press [--long]`: presses the trigger of a running daemon through its control socket.
#include <memory>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "drivers/gpio/control_socket.h"

namespace rangefinder::cli {
namespace {

struct PressOptions {
    bool longPress = false;
    std::string socket = drivers::defaultControlSocketPath();
    int timeoutMs = 2000;
};

int press(const PressOptions& opt, Streams io) {
    const auto kind = opt.longPress ? drivers::PressKind::Long : drivers::PressKind::Short;
    const auto sent =
        drivers::sendPress(opt.socket, kind, std::chrono::milliseconds(opt.timeoutMs));
    if (!sent) {
        io.err << "rangefinder press: " << sent.error().message << "\n";
        using Kind = drivers::PressError::Kind;
        const Kind k = sent.error().kind;
        return k == Kind::NoAnswer || k == Kind::Refused ? kNotOk : kBadInput;
    }
    io.out << (opt.longPress ? "long press" : "press") << " acknowledged by " << opt.socket << "\n";
    return kMeasured;
}

} // namespace

void addPressCommand(CLI::App& app, Action& action) {
    auto opt = std::make_shared<PressOptions>();
    CLI::App* cmd =
        app.add_subcommand("press", "Press the trigger of the running daemon (control socket)");
    cmd->add_flag("--long", opt->longPress, "A long press (held 1.5 s)");
    cmd->add_option("--socket", opt->socket, "The daemon's control socket")->capture_default_str();
    cmd->add_option("--timeout-ms", opt->timeoutMs, "How long to wait for the acknowledgement")
        ->check(CLI::Range(1, 60000))
        ->capture_default_str();
    cmd->footer("Exit codes: 0 acknowledged, 1 no answer or refused, 2 no daemon listening, "
                "permission denied or bad usage.");
    cmd->callback([opt, &action] { action = [opt](Streams io) { return press(*opt, io); }; });
}

} // namespace rangefinder::cli
