// SPDX-License-Identifier: Apache-2.0
// Every setting of rangefinder in one struct, read from a TOML file with file:line errors.
#pragma once

#include <array>
#include <chrono>
#include <filesystem>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "app/appliance/settings.h"
#include "app/ranging/area_cubic_model.h"
#include "app/ranging/fused_model.h"
#include "app/telemetry/settings.h"
#include "app/vision/settings.h"

namespace rangefinder::config {

inline constexpr const char* kDefaultPath = "/etc/rangefinder/rangefinder.toml";

struct RangingSettings {
    ranging::DistanceRange span;                           // the calibrated range, cm
    std::array<double, 4> cubic = ranging::kThesisCubic.c; // area(x) = c0 + c1 x + c2 x^2 + c3 x^3
    std::string profile; // a calibration profile (TOML); empty: the cubic above
    ranging::AreaFit areaFit = ranging::AreaFit::Pinhole;        // with a profile: which area fit
    ranging::Methods methods = ranging::Methods::All;            // with a profile: which methods
    double consistencySigma = ranging::kDefaultConsistencySigma; // ranging/consistency.h
    double maxTiltDeg = ranging::kDefaultMaxTiltDeg;             // ranging/disc_pose.h
};

struct HistorySettings {
    std::string path; // empty: $STATE_DIRECTORY/history.db, else /var/lib/rangefinder/history.db
    std::chrono::seconds retry{30}; // unsaved readings (disk full) are retried this often
};

struct RecordSettings {
    std::string dir; // empty: $STATE_DIRECTORY/recordings
};

enum class CameraSource { V4l2, Libcamera, Replay };
enum class PixelEncoding { Yuyv, Mjpeg };

struct CameraSettings {
    CameraSource source = CameraSource::V4l2;
    // V4L2: /dev/videoN, a /dev/v4l/by-id or by-path link, a udev link or "usb:1-1.2";
    // libcamera: a camera id (empty: the first). Replay: unused.
    std::string left = "/dev/rangefinder/left";
    std::string right = "/dev/rangefinder/right";
    std::string dataset; // replay: the dataset folder both columns are played from
    int width = 640;
    int height = 480;
    double fps = 30;
    PixelEncoding format = PixelEncoding::Yuyv;
    int input = -1;       // VIDIOC_S_INPUT before the format (-1: leave it)
    int exposure = 0;     // fixed exposure in the driver's unit (UVC: 100 us); 0: automatic
    int whiteBalance = 0; // fixed white balance in kelvin; 0: automatic
    double maxSkewMs = 0; // largest time between the frames of a pair; 0: half a period
    int retryMs = 1000;   // a lost camera is reopened this often
};

struct ButtonSettings {
    bool gpio = true;        // the trigger on a GPIO line (libgpiod)
    std::string chip;        // name, path or label; empty: the Raspberry Pi header's chip
    std::string line = "17"; // offset (BCM number) or line name
    bool activeLow = true;   // pressed pulls the line to ground (pull-up enabled)
    int debounceMs = 20;
    bool keyboard = false;  // also space/Enter on the terminal (desktop)
    bool socket = true;     // `rangefinder press` through the control socket
    std::string socketPath; // empty: $RUNTIME_DIRECTORY/control.sock or /run/rangefinder/...
};

enum class DisplayDriver { Hd44780, Terminal, None };

struct LcdSettings {
    DisplayDriver driver = DisplayDriver::Hd44780;
    std::string device = "/dev/i2c-1";
    int address = 0x27;
    // PCF8574 port bits: RS, RW, EN, backlight, D4, D5, D6, D7.
    std::array<int, 8> pins{0, 1, 2, 3, 4, 5, 6, 7};
    bool backlightActiveLow = false;
    bool keepOpen = false;
};

struct ServiceSettings {
    int stallS = 5; // a capture thread silent this long withholds the watchdog keep-alive
};

struct LogSettings {
    std::string levels = "info"; // spdlog syntax: "info" or "warn,Camera=debug"
};

struct Config {
    vision::VisionSettings vision;
    RangingSettings ranging;
    appliance::ApplianceSettings appliance;
    HistorySettings history;
    RecordSettings record;
    LogSettings log;
    CameraSettings cameras;
    ButtonSettings button;
    LcdSettings lcd;
    ServiceSettings service;
    telemetry::MqttSettings mqtt;

    std::filesystem::path source; // the file it came from (empty: defaults)
    std::string text;             // the file's text, stored with each reading
};

// Parses `text` (named `source` in messages). Errors are one line each:
// "SOURCE:LINE: KEY: what is wrong" — a TOML syntax error, an unknown key (with the
// nearest known one), a wrong type or a value out of range.
[[nodiscard]] tl::expected<Config, std::string> parse(std::string_view text,
                                                      const std::string& source);

// A whole file's bytes; the error names the file and says why (strerror).
[[nodiscard]] tl::expected<std::string, std::string> readText(const std::filesystem::path& path);

// The shortest TOML number that reads back as exactly `v` (settings and profiles write it).
std::string formatNumber(double v);

// Reads and parses a file; a missing or unreadable file is an error naming it.
[[nodiscard]] tl::expected<Config, std::string> load(const std::filesystem::path& path);

// The documented example: every key, its meaning and its default. The installed
// rangefinder.toml is exactly this text (a test checks it).
std::string example();

// Every setting of `config` as TOML, in the example's layout: the configuration a reading
// was made with (stored with it), whatever file, defaults or overrides it came from.
std::string effective(const Config& config);

} // namespace rangefinder::config
