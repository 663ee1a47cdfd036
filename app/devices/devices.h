// SPDX-License-Identifier: Apache-2.0
// The devices the settings ask for: the camera pair, the trigger sources, and the display.
// Shared by the daemon and `rangefinder record`, so both open the devices the same way.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "app/config/config.h"
#include "base/core/pixel_format.h"
#include "drivers/camera/stereo_source.h"
#include "drivers/gpio/button.h"
#include "drivers/lcd/char_display.h"

namespace rangefinder::devices {

// Both cameras (V4L2, libcamera or a replayed dataset) behind one StereoSource; nothing is
// opened until it starts.
tl::expected<std::unique_ptr<drivers::StereoSource>, std::string>
makeStereo(const config::Config& config);

// The format the cameras are asked to hand frames out in: YUYV as captured, else BGR (MJPEG
// decoded). A V4L2 camera that falls back to MJPEG hands out BGR all the same.
core::PixelFormat frameFormat(const config::CameraSettings& camera);

// The GPIO line, the control socket and (when asked and stdin is a terminal) the keyboard.
std::vector<std::unique_ptr<drivers::Button>> makeButtons(const config::Config& config);

// The HD44780 on I2C, the terminal stand-in, or nothing.
std::unique_ptr<drivers::CharDisplay> makeDisplay(const config::Config& config);

// Where the history and recordings go: the setting, else $STATE_DIRECTORY (systemd's
// StateDirectory=), else /var/lib/rangefinder.
std::filesystem::path historyPath(const config::Config& config);
std::filesystem::path recordDir(const config::Config& config);

} // namespace rangefinder::devices
