// SPDX-License-Identifier: Apache-2.0
// GpioButton: drains the line's edges through the Debouncer and keeps the settle timer armed.
#include "drivers/gpio/gpio_button.h"

#include "base/log/log.h"
#include "drivers/gpio/synthetic_press.h"

namespace rangefinder::drivers {

GpioButton::GpioButton(GpioButtonConfig config)
    : GpioButton(std::make_unique<GpiodLine>(std::move(config.line)), config.debounce) {}

GpioButton::GpioButton(std::unique_ptr<LineSource> line, std::chrono::nanoseconds debounce)
    : line_(std::move(line)), debouncer_(debounce) {}

std::string GpioButton::name() const {
    return "gpio " + line_->name();
}

tl::expected<void, DeviceError> GpioButton::open() {
    open_ = false;
    auto fail = [this](DeviceError e) -> tl::expected<void, DeviceError> {
        e.message = name() + ": " + e.message;
        log::get(log::Category::Button)->error("{}", e.message);
        return tl::unexpected(std::move(e));
    };
    if (auto r = line_->open(); !r)
        return fail(r.error());
    if (auto r = poller_.open(); !r)
        return fail(r.error());
    if (auto r = timer_.open(); !r)
        return fail(r.error());
    if (auto r = poller_.add(line_->fd()); !r)
        return fail(r.error());
    if (auto r = poller_.add(timer_.fd()); !r)
        return fail(r.error());
    const auto level = line_->active();
    if (!level)
        return fail(level.error());
    debouncer_.reset(*level, core::monotonicNow());
    open_ = true;
    log::get(log::Category::Button)
        ->info("{}: ready, debounce {} ms, {}", name(), core::inMilliseconds(debouncer_.window()),
               *level ? "pressed" : "released");
    return {};
}

int GpioButton::fd() const {
    return open_ ? poller_.fd() : -1;
}

tl::expected<std::vector<core::ButtonEvent>, DeviceError> GpioButton::read() {
    if (!open_)
        return tl::unexpected(DeviceError{DeviceError::Kind::Failed, 0, name() + ": not open"});
    // Time is taken before draining, so an edge queued meanwhile cannot be overtaken by a
    // level accepted as stable.
    const std::chrono::nanoseconds now = core::monotonicNow();
    timer_.consume();
    const auto edges = line_->read();
    if (!edges) {
        log::get(log::Category::Button)->warn("{}", edges.error().message);
        return tl::unexpected(edges.error());
    }
    std::vector<core::ButtonEvent> out;
    for (const LineEdge& e : *edges)
        debouncer_.edge(e, out);
    debouncer_.settle(now, out);
    if (const auto deadline = debouncer_.deadline())
        timer_.armAt(*deadline);
    else
        timer_.disarm();
    if (!edges->empty())
        log::get(log::Category::Button)
            ->trace("{}: {} raw edges -> {} debounced", name(), edges->size(), out.size());
    return out;
}

} // namespace rangefinder::drivers
