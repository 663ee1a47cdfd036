// SPDX-License-Identifier: Apache-2.0
// KeyboardButton: non-canonical terminal input, each configured key a synthetic press.
#include "drivers/gpio/keyboard_button.h"

#include <array>
#include <cerrno>
#include <optional>

#include <poll.h>

#include "base/core/errno_text.h"
#include "base/log/log.h"

namespace rangefinder::drivers {

KeyboardButton::KeyboardButton(KeyboardButtonConfig config) : config_(std::move(config)) {}

KeyboardButton::~KeyboardButton() {
    restore();
}

void KeyboardButton::restore() {
    if (raw_)
        ::tcsetattr(config_.fd, TCSANOW, &saved_);
    raw_ = false;
}

tl::expected<void, DeviceError> KeyboardButton::open() {
    restore();
    if (!::isatty(config_.fd))
        return tl::unexpected(DeviceError{DeviceError::Kind::Invalid, ENOTTY,
                                          "keyboard button: fd " + std::to_string(config_.fd) +
                                              " is not a terminal"});
    if (::tcgetattr(config_.fd, &saved_) != 0)
        return tl::unexpected(deviceError(errno, std::string("keyboard button: tcgetattr: ") +
                                                     core::errnoText(errno)));
    termios raw = saved_;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
    // read() returns at once with what is there, so the fd itself stays blocking (it is
    // shared with the shell, which would inherit O_NONBLOCK).
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    if (::tcsetattr(config_.fd, TCSANOW, &raw) != 0)
        return tl::unexpected(deviceError(errno, std::string("keyboard button: tcsetattr: ") +
                                                     core::errnoText(errno)));
    raw_ = true;
    log::get(log::Category::Button)->info("keyboard: space or Enter presses, 'l' presses long");
    return {};
}

tl::expected<std::vector<core::ButtonEvent>, DeviceError> KeyboardButton::read() {
    if (!raw_)
        return tl::unexpected(
            DeviceError{DeviceError::Kind::Failed, 0, "keyboard button: not open"});
    std::vector<core::ButtonEvent> out;
    while (true) {
        pollfd p{config_.fd, POLLIN, 0};
        if (::poll(&p, 1, 0) <= 0)
            break;
        if (p.revents & (POLLHUP | POLLERR | POLLNVAL))
            return tl::unexpected(
                DeviceError{DeviceError::Kind::Gone, 0, "keyboard button: the terminal hung up"});
        std::array<char, 64> keys{};
        const ssize_t n = ::read(config_.fd, keys.data(), keys.size());
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            return tl::unexpected(deviceError(errno, std::string("keyboard button: read: ") +
                                                         core::errnoText(errno)));
        if (n == 0)
            break;
        for (ssize_t i = 0; i < n; ++i) {
            const char key = keys[static_cast<std::size_t>(i)];
            std::optional<PressKind> kind;
            if (config_.pressKeys.find(key) != std::string::npos)
                kind = PressKind::Short;
            else if (config_.longKeys.find(key) != std::string::npos)
                kind = PressKind::Long;
            if (kind) {
                const auto edges = press_.next(*kind, core::monotonicNow());
                out.insert(out.end(), edges.begin(), edges.end());
            }
        }
    }
    return out;
}

} // namespace rangefinder::drivers
