// SPDX-License-Identifier: Apache-2.0
// KeyboardButton: the desktop stand-in for the trigger, a key pressed in the terminal.
#pragma once

#include <string>

#include <termios.h>
#include <unistd.h>

#include "drivers/gpio/button.h"
#include "drivers/gpio/synthetic_press.h"

namespace rangefinder::drivers {

struct KeyboardButtonConfig {
    int fd = STDIN_FILENO;           // a terminal
    std::string pressKeys = " \r\n"; // space or Enter: a short press
    std::string longKeys = "lL";     // a long press
};

// Puts the terminal in non-canonical mode without echo (each key arrives at once and does
// not garble a TerminalDisplay) and restores it when destroyed. Signals stay on, so Ctrl-C
// still interrupts; a main that exits through its signal handler restores the terminal.
// A terminal reports no key release, so each key is a whole press (SyntheticPress).
class KeyboardButton final : public Button {
public:
    explicit KeyboardButton(KeyboardButtonConfig config = {});
    ~KeyboardButton() override;
    KeyboardButton(const KeyboardButton&) = delete;
    KeyboardButton& operator=(const KeyboardButton&) = delete;

    std::string name() const override { return "keyboard"; }
    tl::expected<void, DeviceError> open() override;
    int fd() const override { return raw_ ? config_.fd : -1; }
    tl::expected<std::vector<core::ButtonEvent>, DeviceError> read() override;

private:
    void restore();

    KeyboardButtonConfig config_;
    termios saved_{};
    bool raw_ = false;
    SyntheticPress press_;
};

} // namespace rangefinder::drivers
