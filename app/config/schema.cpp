// SPDX-License-Identifier: Apache-2.0
// The one description of every setting: key, field, range and meaning.
#include "app/config/schema.h"

namespace rangefinder::config {

void describe(Config& c, Binder& b) {
    b.section("vision", "Finding the red disc in each frame (thesis ch. 3.4). Hue is OpenCV's "
                        "0..179, S and V 0..255.\nRed wraps around hue 0: two bands.");
    vision::VisionSettings& v = c.vision;
    b.integer("hue_low_min", v.red.hueLowMin, 0, 179, "lower red band, first hue");
    b.integer("hue_low_max", v.red.hueLowMax, 0, 179, "lower red band, last hue");
    b.integer("hue_high_min", v.red.hueHighMin, 0, 179, "upper red band, first hue");
    b.integer("hue_high_max", v.red.hueHighMax, 0, 179, "upper red band, last hue");
    b.integer("sat_min", v.red.satMin, 0, 255, "least saturation that counts as red");
    b.integer("sat_max", v.red.satMax, 0, 255, "most saturation that counts as red");
    b.integer("val_min", v.red.valMin, 0, 255,
              "least brightness: darker, noise decides hue and saturation");
    b.integer("val_max", v.red.valMax, 0, 255, "most brightness (brighter is glare)");
    b.integer("erode_iterations", v.erodeIterations, 0, 20, "erosions of the red mask");
    b.integer("erode_kernel_size", v.erodeKernelSize, 1, 15, "odd size of the erosion square");
    b.number("min_area_px", v.minAreaPx, 1, 1e8, "smallest blob that can be the target, pixels");
    b.number("min_roundness", v.minRoundness, 0, 1,
             "4*pi*area/hull perimeter^2 a blob needs to be the disc (square: 0.79)");
    b.integer("border_margin_px", v.borderMarginPx, 0, 100,
              "a blob this close to the edge is cut off");
    b.enumeration("target_shape", v.targetShape,
                  Choices<vision::TargetShape>{{"disc", vision::TargetShape::Disc},
                                               {"any", vision::TargetShape::Any}},
                  "disc: only a round target is measured; any: any red object (size, stereo "
                  "only)");
    b.boolean("subpixel_edge", v.subpixelEdge,
              "fit the target's sub-pixel edge (stereo centres, object size)");

    b.section("ranging", "From the two blob areas to a distance: area = c0 + c1 x + c2 x^2 + "
                         "c3 x^3 (x in cm, thesis eq. 3.2).");
    b.numbers("cubic",
              {&c.ranging.cubic[0], &c.ranging.cubic[1], &c.ranging.cubic[2], &c.ranging.cubic[3]},
              "[c0, c1, c2, c3] of the area cubic");
    b.number("span_min_cm", c.ranging.span.minCm, 0, 10000,
             "nearest calibrated distance (below: \"<25 cm\")");
    b.number("span_max_cm", c.ranging.span.maxCm, 0, 10000,
             "farthest calibrated distance (above: \">50 cm\")");
    b.text("profile", c.ranging.profile,
           "calibration profile from `rangefinder calibrate` / `calibrate-stereo` (relative to\n"
           "this file); empty: the cubic and span above");
    b.enumeration("area_fit", c.ranging.areaFit,
                  Choices<ranging::AreaFit>{{"pinhole", ranging::AreaFit::Pinhole},
                                            {"cubic", ranging::AreaFit::Cubic},
                                            {"centre_cubic", ranging::AreaFit::CentreCubic}},
                  "with a profile: the area model, per camera (pinhole, cubic) or of the mean "
                  "area");
    b.enumeration("methods", c.ranging.methods,
                  Choices<ranging::Methods>{{"all", ranging::Methods::All},
                                            {"area", ranging::Methods::Area},
                                            {"stereo", ranging::Methods::Stereo}},
                  "with a profile: the methods fused by their variances");
    b.number("consistency_sigma", c.ranging.consistencySigma, 0.5, 100,
             "two cameras' (or methods') distances further apart than this many combined sigmas\n"
             "disagree: a method the majority disagrees with is left out, and without a\n"
             "majority the reading is \"inconsistent\"");
    b.number("max_tilt_deg", c.ranging.maxTiltDeg, 0, ranging::kMaxTiltDegLimit,
             "with a profile that has a stereo calibration: a disc turned further than this from\n"
             "facing the rig (degrees) is measured but \"too_tilted\", not \"ok\"");

    appliance::ApplianceSettings& a = c.appliance;
    b.section("measure", "What a press of the trigger does.");
    b.size("pairs_per_reading", a.pairsPerReading, 1, 1000,
           "stereo pairs averaged into one reading (the thesis took 10)");
    b.enumeration("capture", a.capture,
                  Choices<appliance::Capture>{{"ring", appliance::Capture::Ring},
                                              {"after_press", appliance::Capture::AfterPress}},
                  "ring: the pairs seen while aiming (instant); after_press: the next pairs");
    b.duration("ring_max_age_ms", a.ringMaxAge, 1, 60000,
               "pairs older than this at the press are not used");
    b.duration("timeout_ms", a.measureTimeout, 1, 60000, "longest wait for pairs after a press");
    b.duration("long_press_ms", a.gestures.longPress, 100, 10000,
               "hold this long to toggle continuous mode");
    b.duration("very_long_press_ms", a.gestures.veryLongPress, 1000, 60000,
               "hold this long to power off");
    b.duration("continuous_refresh_ms", a.continuousRefresh, 10, 10000,
               "how often continuous mode redraws the reading");
    b.size("continuous_window", a.continuousWindow, 1, 1000, "pairs averaged by continuous mode");
    b.boolean("record", a.record, "save the frames of every reading as a dataset");

    b.section("power", "Battery care.");
    b.duration("idle_timeout_s", a.idleTimeout, 0, 86400,
               "stop the cameras after this long without a press (0: never)");
    b.duration("splash_ms", a.splashTime, 0, 10000, "how long the version is shown at start");

    b.section("display", "What the LCD shows.");
    b.integer("columns", a.layout.columns, 8, 40, "characters per line (16 or 20)");
    b.integer("rows", a.layout.rows, 1, 4, "lines (2 or 4)");
    b.enumeration("units", a.units,
                  Choices<ui::Units>{{"cm", ui::Units::Centimetres}, {"in", ui::Units::Inches}},
                  "distance units");
    b.enumeration("uncertainty", a.uncertainty,
                  Choices<ui::Uncertainty>{{"standard_error", ui::Uncertainty::StandardError},
                                           {"three_sigma", ui::Uncertainty::ThreeSigma}},
                  "the +- shown: s/sqrt(n) or 3 s/sqrt(n)");

    b.section("history", "Where readings are stored (SQLite).");
    b.text("path", c.history.path,
           "database file; empty: $STATE_DIRECTORY/history.db or /var/lib/rangefinder/history.db");
    b.duration("retry_s", c.history.retry, 1, 3600,
               "retry unsaved readings (disk full) this often");

    b.section("record", "Recorded frames (datasets in the manifest.csv format).");
    b.text("dir", c.record.dir, "folder for recordings; empty: $STATE_DIRECTORY/recordings");

    CameraSettings& cam = c.cameras;
    b.section("cameras", "The two cameras (left and right as seen from behind the device).");
    b.enumeration("source", cam.source,
                  Choices<CameraSource>{{"v4l2", CameraSource::V4l2},
                                        {"libcamera", CameraSource::Libcamera},
                                        {"replay", CameraSource::Replay}},
                  "v4l2: USB (UVC) cameras; libcamera: CSI modules; replay: a recorded dataset");
    b.text("left", cam.left,
           "left camera: /dev/videoN, /dev/v4l/by-id/..., /dev/v4l/by-path/..., a udev link\n"
           "or usb:PORT (see `rangefinder list-cameras`); libcamera: its id");
    b.text("right", cam.right, "right camera, as left");
    b.text("dataset", cam.dataset, "replay: the dataset folder (manifest.csv) to play");
    b.integer("width", cam.width, 160, 4096, "frame width the model was calibrated on");
    b.integer("height", cam.height, 120, 4096, "frame height");
    b.number("fps", cam.fps, 0, 240, "frame rate asked of the cameras (0: the driver's)");
    b.enumeration(
        "format", cam.format,
        Choices<PixelEncoding>{{"yuyv", PixelEncoding::Yuyv}, {"mjpeg", PixelEncoding::Mjpeg}},
        "pixel format; yuyv falls back to mjpeg when USB bandwidth is short\n"
        "(replay: yuyv plays the images packed as YUYV, mjpeg as the decoded BGR)");
    b.integer("input", cam.input, -1, 64, "V4L2 input to select first (-1: leave it)");
    b.integer("exposure", cam.exposure, 0, 100000,
              "fixed exposure (UVC: 100 us units); 0: automatic");
    b.integer("white_balance", cam.whiteBalance, 0, 10000, "fixed white balance, K; 0: auto");
    b.number("max_skew_ms", cam.maxSkewMs, 0, 1000,
             "most time between the two frames of a pair (0: half a frame period)");
    b.integer("retry_ms", cam.retryMs, 50, 60000, "how often a lost camera is reopened");

    ButtonSettings& btn = c.button;
    b.section("button", "The trigger.");
    b.boolean("gpio", btn.gpio, "read the trigger from a GPIO line (libgpiod)");
    b.text("chip", btn.chip, "GPIO chip name, path or label; empty: the Pi header's chip");
    b.text("line", btn.line, "line offset (BCM number) or name");
    b.boolean("active_low", btn.activeLow, "pressed pulls the line to ground (pull-up on)");
    b.integer("debounce_ms", btn.debounceMs, 0, 500, "software debounce");
    b.boolean("keyboard", btn.keyboard, "also take space/Enter (l: long) on the terminal");
    b.boolean("socket", btn.socket, "accept `rangefinder press` on the control socket");
    b.text("socket_path", btn.socketPath, "control socket; empty: $RUNTIME_DIRECTORY/control.sock");

    LcdSettings& lcd = c.lcd;
    b.section("lcd", "The character display.");
    b.enumeration("driver", lcd.driver,
                  Choices<DisplayDriver>{{"hd44780", DisplayDriver::Hd44780},
                                         {"terminal", DisplayDriver::Terminal},
                                         {"none", DisplayDriver::None}},
                  "hd44780: I2C LCD (PCF8574 backpack); terminal: draw it on stdout");
    b.text("device", lcd.device, "I2C bus");
    b.integer("address", lcd.address, 0x03, 0x77, "I2C address (0x27; PCF8574A: 0x3F)");
    b.integers("pins", lcd.pins, 0, 7, "PCF8574 bits of RS, RW, EN, backlight, D4, D5, D6, D7");
    b.boolean("backlight_active_low", lcd.backlightActiveLow, "backlight on when its bit is 0");
    b.boolean("keep_open", lcd.keepOpen, "keep the I2C bus open between updates");

    b.section("service", "Running under systemd.");
    b.integer("stall_s", c.service.stallS, 1, 600,
              "a capture thread silent this long withholds the watchdog keep-alive");

    telemetry::MqttSettings& m = c.mqtt;
    b.section("mqtt", "Readings to an MQTT broker (off by default): every committed reading, "
                      "at least once, oldest first.\nThe password is never here: password_file, "
                      "or the systemd credential mqtt-password.");
    b.boolean("enabled", m.enabled, "publish readings (the unit needs its MQTT drop-in)");
    b.text("host", m.host, "broker host name or address");
    b.integer("port", m.port, 1, 65535, "broker port (TLS: usually 8883)");
    b.text("socket", m.socket, "a broker's unix socket on this machine, instead of host and port");
    b.text("device", m.device,
           "the <device> in the topics; empty: rf-<12 hex digits> derived from /etc/machine-id");
    b.text("client_id", m.clientId, "MQTT client id; empty: the device");
    b.text("username", m.username, "user name at the broker; empty: none");
    b.text("password_file", m.passwordFile,
           "file holding the password; empty: $CREDENTIALS_DIRECTORY/mqtt-password if any");
    b.text("ca_file", m.caFile,
           "TLS: the CA certificate (PEM) the broker's must chain to; "
           "empty: no TLS");
    b.text("cert_file", m.certFile, "TLS: a client certificate (PEM), with key_file");
    b.text("key_file", m.keyFile, "TLS: the client certificate's key (PEM)");
    b.duration("keepalive_s", m.keepAlive, 5, 3600, "MQTT keep-alive");
    b.text("topic_prefix", m.topicPrefix, "topics are <prefix>/<device>/reading and /status");
    b.boolean("discovery", m.discovery, "publish Home Assistant MQTT discovery (retained)");
    b.text("discovery_prefix", m.discoveryPrefix, "Home Assistant's discovery prefix");
    b.integer("rate", m.rate, 1, 10000, "readings per second at most while a backlog drains");
    b.integer("in_flight", m.inFlight, 1, 1000, "QoS 1 messages awaiting PUBACK at most");
    b.duration("retry_min_s", m.retryMin, 1, 3600, "first wait before reconnecting (doubles)");
    b.duration("retry_max_s", m.retryMax, 1, 86400, "longest wait before reconnecting");
    b.duration("connect_timeout_s", m.connectTimeout, 1, 600,
               "a broker that has not answered the connect by then is dropped and retried");

    b.section("log", "Logging.");
    b.text("levels", c.log.levels,
           "level, or per category: \"warn,Camera=debug\" (RANGEFINDER_LOG overrides)");
}

} // namespace rangefinder::config
