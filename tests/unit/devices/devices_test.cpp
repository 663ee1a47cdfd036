// SPDX-License-Identifier: Apache-2.0
// Tests of the device wiring: the settings -> the camera pair, the triggers, the display, and
// where the history and recordings go.
#include <cstdlib>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "app/devices/devices.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::devices {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

// Sets an environment variable for a scope, restoring what was there.
class Env {
public:
    Env(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name))
            old_ = old;
        value ? ::setenv(name, value, 1) : ::unsetenv(name);
    }
    ~Env() { old_ ? ::setenv(name_, old_->c_str(), 1) : ::unsetenv(name_); }

private:
    const char* name_;
    std::optional<std::string> old_;
};

TEST(TheDeviceWiring, ReplaysTheDatasetTheSettingsNameAsTheCameraPair) {
    config::Config c;
    c.cameras.source = config::CameraSource::Replay;
    c.cameras.dataset = RANGEFINDER_TEST_DATA_DIR "/sample";
    auto stereo = makeStereo(c);
    ASSERT_TRUE(stereo) << stereo.error();
    ASSERT_TRUE((*stereo)->start());
    auto pair = (*stereo)->next(2s);
    ASSERT_TRUE(pair) << pair.error().message;
    EXPECT_EQ(pair->left.image.size(), cv::Size(640, 480));
    EXPECT_EQ(pair->right.image.size(), cv::Size(640, 480));
    (*stereo)->stop();
}

TEST(TheDeviceWiring, OpensNoV4l2CameraBeforeTheStartAndThenNamesTheMissingOne) {
    config::Config c;
    c.cameras.left = "/dev/rangefinder-test-no-such-left";
    c.cameras.right = "/dev/rangefinder-test-no-such-right";
    auto stereo = makeStereo(c); // touches nothing
    ASSERT_TRUE(stereo) << stereo.error();
    auto started = (*stereo)->start();
    ASSERT_FALSE(started);
    EXPECT_THAT(started.error().message, HasSubstr("/dev/rangefinder-test-no-such-"));
    (*stereo)->stop();
}

TEST(TheDeviceWiring, GivesTheTriggersTheSettingsAskFor) {
    test::TempDir dir;
    config::Config c;
    c.button.chip = "gpiochip-test";
    c.button.line = "17";
    c.button.socketPath = (dir / "control.sock").string();
    c.button.keyboard = true;
    const auto buttons = makeButtons(c);
    // The keyboard only when stdin is a terminal (never under ctest).
    ASSERT_EQ(buttons.size(), isatty(STDIN_FILENO) ? 3u : 2u);
    EXPECT_THAT(buttons[0]->name(), HasSubstr("gpio"));
    EXPECT_EQ(buttons[1]->name(), "socket " + (dir / "control.sock").string());
    c.button.gpio = false;
    c.button.socket = false;
    c.button.keyboard = false;
    EXPECT_TRUE(makeButtons(c).empty());
}

TEST(TheDeviceWiring, GivesTheDisplayTheSettingsAskForAtTheLayoutsSize) {
    config::Config c;
    c.appliance.layout = ui::Layout{20, 4};
    c.lcd.device = "/dev/i2c-7";
    c.lcd.address = 0x3f;
    auto lcd = makeDisplay(c);
    ASSERT_TRUE(lcd);
    EXPECT_EQ(lcd->name(), "hd44780 /dev/i2c-7 0x3F");
    EXPECT_EQ(lcd->columns(), 20);
    EXPECT_EQ(lcd->rows(), 4);
    c.lcd.driver = config::DisplayDriver::Terminal;
    auto terminal = makeDisplay(c);
    ASSERT_TRUE(terminal);
    EXPECT_EQ(terminal->columns(), 20);
    c.lcd.driver = config::DisplayDriver::None;
    EXPECT_FALSE(makeDisplay(c));
}

TEST(TheDeviceWiring, PutsTheStateWhereTheSettingsSayElseInTheStateDirectory) {
    config::Config c;
    {
        Env state("STATE_DIRECTORY", "/var/lib/rf-test:/var/lib/other");
        EXPECT_EQ(historyPath(c), "/var/lib/rf-test/history.db");
        EXPECT_EQ(recordDir(c), "/var/lib/rf-test/recordings");
    }
    {
        Env state("STATE_DIRECTORY", nullptr);
        EXPECT_EQ(historyPath(c), "/var/lib/rangefinder/history.db");
        EXPECT_EQ(recordDir(c), "/var/lib/rangefinder/recordings");
        c.history.path = "/tmp/h.db";
        c.record.dir = "/tmp/rec";
        EXPECT_EQ(historyPath(c), "/tmp/h.db");
        EXPECT_EQ(recordDir(c), "/tmp/rec");
    }
}

} // namespace
} // namespace rangefinder::devices
