// SPDX-License-Identifier: Apache-2.0
// Settings -> driver objects.
#include "app/devices/devices.h"

#include <unistd.h>

#include "app/history/history.h"
#include "drivers/camera/libcamera_camera.h"
#include "drivers/camera/replay_camera.h"
#include "drivers/camera/v4l2_camera.h"
#include "drivers/gpio/gpio_button.h"
#include "drivers/gpio/gpiod_line.h"
#include "drivers/gpio/keyboard_button.h"
#include "drivers/gpio/socket_button.h"
#include "drivers/lcd/hd44780_lcd.h"
#include "drivers/lcd/terminal_display.h"

namespace rangefinder::devices {

core::PixelFormat frameFormat(const config::CameraSettings& camera) {
    return camera.format == config::PixelEncoding::Yuyv ? core::PixelFormat::Yuyv
                                                        : core::PixelFormat::Bgr;
}

namespace {

tl::expected<std::unique_ptr<drivers::FrameSource>, std::string>
makeCamera(const config::CameraSettings& c, core::Side side) {
    const std::string& device = side == core::Side::Left ? c.left : c.right;
    switch (c.source) {
    case config::CameraSource::Replay: {
        drivers::ReplaySettings s;
        s.dataset = c.dataset;
        s.side = side;
        s.fps = c.fps > 0 ? c.fps : 30;
        s.format = frameFormat(c);
        return std::make_unique<drivers::ReplayCamera>(s);
    }
    case config::CameraSource::Libcamera: {
        drivers::LibcameraSettings s;
        s.camera = device;
        s.width = c.width;
        s.height = c.height;
        s.fps = c.fps;
        if (c.exposure > 0)
            s.exposureUs = c.exposure * 100;
        if (c.whiteBalance > 0)
            s.colourTemperature = c.whiteBalance;
        s.retryInterval = std::chrono::milliseconds(c.retryMs);
        return drivers::makeLibcameraCamera(s);
    }
    case config::CameraSource::V4l2:
        break;
    }
    drivers::V4l2Settings s;
    s.device = device;
    s.width = c.width;
    s.height = c.height;
    s.fps = c.fps;
    s.format = c.format == config::PixelEncoding::Mjpeg ? drivers::CaptureFormat::Mjpeg
                                                        : drivers::CaptureFormat::Yuyv;
    if (c.input >= 0)
        s.input = static_cast<unsigned>(c.input);
    if (c.exposure > 0)
        s.exposure = c.exposure;
    if (c.whiteBalance > 0)
        s.whiteBalance = c.whiteBalance;
    s.retryInterval = std::chrono::milliseconds(c.retryMs);
    return std::make_unique<drivers::V4l2Camera>(s);
}

} // namespace

tl::expected<std::unique_ptr<drivers::StereoSource>, std::string>
makeStereo(const config::Config& config) {
    auto left = makeCamera(config.cameras, core::Side::Left);
    if (!left)
        return tl::unexpected(left.error());
    auto right = makeCamera(config.cameras, core::Side::Right);
    if (!right)
        return tl::unexpected(right.error());
    drivers::StereoSettings s;
    if (config.cameras.maxSkewMs > 0)
        s.pairing.maxSkew =
            std::chrono::microseconds(static_cast<std::int64_t>(config.cameras.maxSkewMs * 1000));
    if (config.cameras.fps > 0)
        s.pairing.nominalFps = config.cameras.fps;
    return std::make_unique<drivers::StereoSource>(std::move(*left), std::move(*right), s);
}

std::vector<std::unique_ptr<drivers::Button>> makeButtons(const config::Config& config) {
    const config::ButtonSettings& b = config.button;
    std::vector<std::unique_ptr<drivers::Button>> buttons;
    if (b.gpio) {
        drivers::GpioButtonConfig g;
        g.line.chip = b.chip;
        g.line.line = b.line;
        g.line.activeLow = b.activeLow;
        g.debounce = std::chrono::milliseconds(b.debounceMs);
        buttons.push_back(std::make_unique<drivers::GpioButton>(g));
    }
    if (b.socket) {
        drivers::SocketButtonConfig s;
        if (!b.socketPath.empty())
            s.path = b.socketPath;
        buttons.push_back(std::make_unique<drivers::SocketButton>(s));
    }
    if (b.keyboard && isatty(STDIN_FILENO))
        buttons.push_back(std::make_unique<drivers::KeyboardButton>());
    return buttons;
}

std::unique_ptr<drivers::CharDisplay> makeDisplay(const config::Config& config) {
    const config::LcdSettings& l = config.lcd;
    const ui::Layout layout = config.appliance.layout;
    switch (l.driver) {
    case config::DisplayDriver::None:
        return nullptr;
    case config::DisplayDriver::Terminal:
        return std::make_unique<drivers::TerminalDisplay>(
            drivers::TerminalDisplay::onStdout(layout.columns, layout.rows));
    case config::DisplayDriver::Hd44780:
        break;
    }
    drivers::Hd44780Config h;
    h.device = l.device;
    h.address = l.address;
    h.columns = layout.columns;
    h.rows = layout.rows;
    h.pins.rs = l.pins[0];
    h.pins.rw = l.pins[1];
    h.pins.en = l.pins[2];
    h.pins.backlight = l.pins[3];
    h.pins.data = {l.pins[4], l.pins[5], l.pins[6], l.pins[7]};
    h.pins.backlightActiveLow = l.backlightActiveLow;
    h.keepOpen = l.keepOpen;
    return std::make_unique<drivers::Hd44780Lcd>(h);
}

std::filesystem::path historyPath(const config::Config& config) {
    if (!config.history.path.empty())
        return config.history.path;
    return history::defaultPath();
}

std::filesystem::path recordDir(const config::Config& config) {
    if (!config.record.dir.empty())
        return config.record.dir;
    return history::defaultPath().parent_path() / "recordings"; // beside the history
}

} // namespace rangefinder::devices
