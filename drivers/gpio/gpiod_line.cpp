// SPDX-License-Identifier: Apache-2.0
// GpiodLine: finds the chip and line, requests both-edge events with bias and active-low, reads
// them.
#include "drivers/gpio/gpiod_line.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <exception>
#include <system_error>

#include <gpiod.hpp>

namespace rangefinder::drivers {

struct GpiodLine::Handles {
    gpiod::chip chip;
    gpiod::line line;
};

namespace {

// Chip labels of the Raspberry Pi's 40-pin header GPIOs: Pi 5, Pi 4, Pi 3 and earlier.
constexpr std::array<const char*, 3> kPiHeaderLabels{"pinctrl-rp1", "pinctrl-bcm2711",
                                                     "pinctrl-bcm2835"};

bool isNumber(const std::string& s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

gpiod::chip openPiHeaderChip() {
    for (const char* label : kPiHeaderLabels) {
        try {
            return gpiod::chip(label, gpiod::chip::OPEN_BY_LABEL);
        } catch (const std::system_error&) {
            // not this Pi
        }
    }
    return gpiod::chip("gpiochip0", gpiod::chip::OPEN_BY_NAME);
}

std::bitset<32> requestFlags(const GpioLineConfig& c) {
    std::bitset<32> flags;
    if (c.activeLow)
        flags |= gpiod::line_request::FLAG_ACTIVE_LOW;
    switch (c.bias) {
    case Bias::AsIs:
        break;
    case Bias::Disable:
        flags |= gpiod::line_request::FLAG_BIAS_DISABLE;
        break;
    case Bias::PullUp:
        flags |= gpiod::line_request::FLAG_BIAS_PULL_UP;
        break;
    case Bias::PullDown:
        flags |= gpiod::line_request::FLAG_BIAS_PULL_DOWN;
        break;
    }
    return flags;
}

// libgpiod's C++ bindings throw std::system_error with the errno of the failed call.
DeviceError fromException(const std::exception& e, const std::string& doing) {
    const auto* system = dynamic_cast<const std::system_error*>(&e);
    const int errnum = system ? system->code().value() : 0;
    return deviceError(errnum, doing + e.what());
}

} // namespace

DeviceError GpiodLine::notOpen() const {
    return {DeviceError::Kind::Failed, 0, name_ + ": not open"};
}

GpiodLine::GpiodLine(GpioLineConfig config)
    : config_(std::move(config)),
      name_((config_.chip.empty() ? std::string("pi") : config_.chip) + ":" + config_.line) {}

GpiodLine::~GpiodLine() = default;

std::string GpiodLine::name() const {
    return name_;
}

tl::expected<void, DeviceError> GpiodLine::open() {
    handles_.reset();
    auto h = std::make_unique<Handles>();
    try {
        if (config_.chip.empty() && !isNumber(config_.line)) {
            h->line = gpiod::find_line(config_.line);
            if (!h->line)
                return tl::unexpected(
                    DeviceError{DeviceError::Kind::Missing, 0,
                                "no GPIO line named '" + config_.line + "' on any chip"});
            h->chip = h->line.get_chip();
        } else {
            h->chip = config_.chip.empty() ? openPiHeaderChip() : gpiod::chip(config_.chip);
            if (isNumber(config_.line)) {
                const unsigned long offset = std::stoul(config_.line);
                if (offset >= h->chip.num_lines())
                    return tl::unexpected(DeviceError{DeviceError::Kind::Invalid, 0,
                                                      h->chip.name() + " has " +
                                                          std::to_string(h->chip.num_lines()) +
                                                          " lines, no offset " + config_.line});
                h->line = h->chip.get_line(static_cast<unsigned>(offset));
            } else {
                h->line = h->chip.find_line(config_.line);
                if (!h->line)
                    return tl::unexpected(DeviceError{DeviceError::Kind::Missing, 0,
                                                      "no GPIO line named '" + config_.line +
                                                          "' on " + h->chip.name() + " (" +
                                                          h->chip.label() + ")"});
            }
        }
        name_ = h->chip.name() + ":" + std::to_string(h->line.offset());
        if (!h->line.name().empty())
            name_ += " (" + h->line.name() + ")";
        if (h->line.is_used())
            return tl::unexpected(
                DeviceError{DeviceError::Kind::Busy, EBUSY,
                            name_ + " is in use by '" + h->line.consumer() + "'"});
        h->line.request(
            {config_.consumer, gpiod::line_request::EVENT_BOTH_EDGES, requestFlags(config_)});
    } catch (const std::exception& e) {
        return tl::unexpected(fromException(e, name_ + ": "));
    }
    handles_ = std::move(h);
    return {};
}

int GpiodLine::fd() const {
    if (!handles_)
        return -1;
    try {
        return handles_->line.event_get_fd();
    } catch (const std::exception&) {
        return -1;
    }
}

tl::expected<bool, DeviceError> GpiodLine::active() {
    if (!handles_)
        return tl::unexpected(notOpen());
    try {
        return handles_->line.get_value() != 0;
    } catch (const std::exception& e) {
        return tl::unexpected(fromException(e, name_ + ": reading the level: "));
    }
}

tl::expected<std::vector<LineEdge>, DeviceError> GpiodLine::read() {
    if (!handles_)
        return tl::unexpected(notOpen());
    std::vector<LineEdge> edges;
    try {
        // event_read blocks on an empty queue, so wait with a zero timeout first; bounded,
        // so a line chattering faster than this drains cannot hold the caller forever.
        for (int batch = 0; batch < 64 && handles_->line.event_wait(std::chrono::nanoseconds(0));
             ++batch) {
            for (const gpiod::line_event& e : handles_->line.event_read_multiple())
                // With active-low the kernel reports logical edges: rising = became active.
                edges.push_back({e.event_type == gpiod::line_event::RISING_EDGE, e.timestamp});
        }
    } catch (const std::exception& e) {
        return tl::unexpected(fromException(e, name_ + ": reading events: "));
    }
    return edges;
}

} // namespace rangefinder::drivers
