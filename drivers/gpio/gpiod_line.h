// SPDX-License-Identifier: Apache-2.0
// GpiodLine: one GPIO line requested through libgpiod 1.6 for both-edge events.
#pragma once

#include <memory>
#include <string>

#include "drivers/gpio/line_source.h"

namespace rangefinder::drivers {

enum class Bias { AsIs, Disable, PullUp, PullDown };

struct GpioLineConfig {
    // "" = the Raspberry Pi's header chip, found by label (pinctrl-rp1, pinctrl-bcm2711,
    // pinctrl-bcm2835), else gpiochip0. Otherwise what libgpiod's lookup takes: a name
    // ("gpiochip0"), a path ("/dev/gpiochip0"), a number ("0") or a chip label.
    std::string chip;
    // An offset ("17" = BCM GPIO17 on the Pi's chip) or a line name ("GPIO17"). A name
    // with no chip given is looked up on every chip.
    std::string line = "17";
    bool activeLow = true; // the button pulls the line to ground
    Bias bias = Bias::PullUp;
    std::string consumer = "rangefinder";
};

// The thin libgpiod adapter behind GpioButton: no logic beyond translating calls, every
// libgpiod exception turned into an error message. Proved against gpio-sim by the kernel rig.
class GpiodLine final : public LineSource {
public:
    explicit GpiodLine(GpioLineConfig config);
    ~GpiodLine() override;
    GpiodLine(const GpiodLine&) = delete;
    GpiodLine& operator=(const GpiodLine&) = delete;

    std::string name() const override;
    tl::expected<void, DeviceError> open() override;
    int fd() const override;
    tl::expected<bool, DeviceError> active() override;
    tl::expected<std::vector<LineEdge>, DeviceError> read() override;

private:
    DeviceError notOpen() const;
    struct Handles;
    GpioLineConfig config_;
    std::string name_;
    std::unique_ptr<Handles> handles_;
};

} // namespace rangefinder::drivers
