// SPDX-License-Identifier: Apache-2.0
// The demo's one press and the soak's presses, on the daemon's event loop.
#include "app/daemon/scripted_press.h"

#include <iostream>

#include "base/log/log.h"
#include "ui/glyphs.h"

namespace rangefinder::daemon {
namespace {

using namespace std::chrono_literals;

// The screen as a person would read it, glyphs as their UTF-8 fallbacks.
void printScreen(const ui::Lines& lines) {
    for (const std::string& line : lines) {
        std::string text;
        for (const char c : line) {
            std::string cell(1, c);
            for (const ui::Glyph& g : ui::glyphs())
                if (g.code == c)
                    cell = std::string(g.fallback);
            text += cell;
        }
        std::cout << "|" << text << "|\n";
    }
    std::cout.flush();
}

} // namespace

tl::expected<void, std::string> PressOnce::start() {
    const config::Config& s = daemon_.settings();
    const double fps = s.cameras.fps > 0 ? s.cameras.fps : 30;
    aimed_ = std::chrono::duration_cast<core::Time>(
        std::chrono::duration<double>(double(s.appliance.pairsPerReading) / fps));
    giveUp_ = core::monotonicNow() + 30s;
    return daemon_.loop().every("press-once", 50ms, [this] { step(); });
}

void PressOnce::step() {
    const core::Time now = core::monotonicNow();
    const appliance::Appliance& app = daemon_.appliance();
    if (!pressed_ && app.state() == appliance::State::Ready) {
        readySince_ = readySince_.value_or(now);
        if (now - *readySince_ >= aimed_ + 200ms) { // the ring holds a reading's pairs
            daemon_.press(100ms);
            pressed_ = true;
        }
    } else if (pressed_ && app.state() == appliance::State::Showing) {
        if (daemon_.settings().lcd.driver != config::DisplayDriver::Terminal) // drawn already
            printScreen(app.screen());
        result_ = 0;
        daemon_.loop().exit(0);
        return;
    }
    if (now > giveUp_) {
        log::get(log::Category::Appliance)
            ->error("no reading within 30 s (state {})", toString(app.state()));
        daemon_.loop().exit(1);
    }
}

tl::expected<void, std::string> Soak::start() {
    return daemon_.loop().every("soak", every_, [this] {
        const appliance::State state = daemon_.appliance().state();
        if (state == appliance::State::Ready || state == appliance::State::Showing)
            daemon_.press(50ms);
    });
}

} // namespace rangefinder::daemon
