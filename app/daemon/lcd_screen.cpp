// SPDX-License-Identifier: Apache-2.0
// LCD updates with logged, retried errors.
#include "app/daemon/lcd_screen.h"

#include "base/log/log.h"
#include "ui/glyphs.h"

namespace rangefinder::daemon {

bool LcdScreen::open() {
    if (auto r = display_.open(); !r) {
        report(r.error().message);
        return false;
    }
    for (const ui::Glyph& g : ui::glyphs())
        if (auto r = display_.defineGlyph(g.code, g.rows, g.fallback); !r) {
            report(r.error().message);
            return false;
        }
    opened_ = true;
    return true;
}

void LcdScreen::show(const ui::Lines& lines) {
    lines_ = lines;
    write();
}

void LcdScreen::retry() {
    if (failing_ || !opened_)
        write();
}

bool LcdScreen::write() {
    if (!opened_ && !open())
        return false;
    if (auto r = display_.show(lines_); !r) {
        report(r.error().message);
        return false;
    }
    if (failing_)
        log::get(log::Category::Lcd)->info("{}: display works again", display_.name());
    failing_ = false;
    return true;
}

void LcdScreen::report(const std::string& error) {
    ++errors_;
    const core::Time now = core::monotonicNow();
    // The first error of a spell, then at most one a minute: a dead LCD must not flood.
    if (!failing_ || !lastReport_ || now - *lastReport_ > std::chrono::minutes(1)) {
        log::get(log::Category::Lcd)
            ->error("LCD/I2C error: {} ({} so far; retrying)", error, errors_);
        lastReport_ = now;
    }
    failing_ = true;
}

} // namespace rangefinder::daemon
