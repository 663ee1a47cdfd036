// SPDX-License-Identifier: Apache-2.0
// Control names, look-up and values, on their own and against the scripted device.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/camera/v4l2_controls.h"
#include "fake_v4l2.h"

namespace rangefinder::drivers {
namespace {

using ::testing::HasSubstr;

TEST(AControlName, IsTheLabelLowercasedWithUnderscoresAsV4l2CtlSpellsIt) {
    EXPECT_EQ(controlName("Exposure Time, Absolute"), "exposure_time_absolute");
    EXPECT_EQ(controlName("White Balance, Automatic"), "white_balance_automatic");
    EXPECT_EQ(controlName("  Gain (dB) "), "gain_db");
    EXPECT_EQ(controlName("Manual Mode"), "manual_mode");
}

class TheControlsOfADevice : public ::testing::Test {
protected:
    testing::FakeV4l2 sys;
    testing::FakeDevice& dev = sys.add("/dev/video0");
    int fd = -1;
    void SetUp() override {
        dev.controls = testing::uvcControls();
        fd = sys.open("/dev/video0", O_RDWR);
    }
    void TearDown() override { sys.close(fd); }
};

TEST_F(TheControlsOfADevice, AreListedWithRangesAndMenus) {
    auto list = listControls(sys, fd, "/dev/video0");
    ASSERT_TRUE(list) << list.error();
    ASSERT_EQ(list->size(), 5U);
    const ControlInfo* exposure = findControl(*list, {"exposure_time_absolute", 0, ""});
    ASSERT_TRUE(exposure);
    EXPECT_EQ(exposure->label, "Exposure Time, Absolute");
    EXPECT_EQ(exposure->minimum, 3);
    EXPECT_EQ(exposure->maximum, 2047);
    const ControlInfo* autoExposure = findControl(*list, {"auto_exposure", 0, ""});
    ASSERT_TRUE(autoExposure);
    using Entry = std::pair<std::int64_t, std::string>;
    EXPECT_THAT(autoExposure->menu, ::testing::ElementsAre(Entry{1, "manual_mode"},
                                                           Entry{3, "aperture_priority_mode"}));
}

TEST_F(TheControlsOfADevice, AreListedWithQueryctrlWhenTheDriverLacksTheExtendedQuery) {
    dev.extControls = false;
    auto list = listControls(sys, fd, "/dev/video0");
    ASSERT_TRUE(list);
    EXPECT_EQ(list->size(), 5U);
}

TEST_F(TheControlsOfADevice, AreFoundByTheNamesOlderKernelsGaveThem) {
    auto list = listControls(sys, fd, "/dev/video0");
    ASSERT_TRUE(list);
    EXPECT_EQ(findControl(*list, {"exposure_auto", 0, ""})->id, V4L2_CID_EXPOSURE_AUTO);
    EXPECT_EQ(findControl(*list, {"exposure_absolute", 0, ""})->id, V4L2_CID_EXPOSURE_ABSOLUTE);
    EXPECT_EQ(findControl(*list, {"white_balance_temperature_auto", 0, ""})->id,
              V4L2_CID_AUTO_WHITE_BALANCE);
    EXPECT_EQ(findControl(*list, {"", V4L2_CID_BRIGHTNESS, ""})->name, "brightness");
    EXPECT_EQ(findControl(*list, {"zoom_absolute", 0, ""}), nullptr);
}

TEST_F(TheControlsOfADevice, TakeMenuEntriesByNameAndClampNumbers) {
    auto list = listControls(sys, fd, "/dev/video0");
    ASSERT_TRUE(list);
    const ControlInfo& autoExposure = *findControl(*list, {"auto_exposure", 0, ""});
    EXPECT_EQ(controlValue(autoExposure, "aperture_priority_mode"), 3);
    EXPECT_EQ(controlValue(autoExposure, "Manual Mode"), 1);
    auto missing = controlValue(autoExposure, "shutter_priority_mode");
    ASSERT_FALSE(missing);
    EXPECT_THAT(missing.error(), HasSubstr("(manual_mode, aperture_priority_mode)"));
    EXPECT_FALSE(controlValue(autoExposure, "2")) << "2 is a hole in this menu";
    const ControlInfo& brightness = *findControl(*list, {"brightness", 0, ""});
    EXPECT_EQ(controlValue(brightness, "300"), 255);
    EXPECT_EQ(controlValue(brightness, "-5"), 0);
}

TEST_F(TheControlsOfADevice, RefuseToWriteAReadOnlyOne) {
    ControlInfo c;
    c.name = "pan_speed";
    c.flags = V4L2_CTRL_FLAG_READ_ONLY;
    EXPECT_EQ(controlValue(c, "1").error(), "pan_speed is read-only");
}

TEST_F(TheControlsOfADevice, AreAppliedInOrderAndEachFailureIsReportedAlone) {
    auto results = applyControls(sys, fd, "/dev/video0",
                                 {{"white_balance_automatic", 0, "0"},
                                  {"focus_absolute", 0, "10"},
                                  {"white_balance_temperature", 0, "5000"}});
    ASSERT_EQ(results.size(), 3U);
    EXPECT_EQ(results[0].value, 0);
    EXPECT_EQ(results[1].error, "/dev/video0: no control 'focus_absolute'");
    EXPECT_EQ(results[2].value, 5000);
    EXPECT_EQ(dev.control(V4L2_CID_WHITE_BALANCE_TEMPERATURE)->value, 5000);
}

TEST_F(TheControlsOfADevice, ReportTheDriversRefusal) {
    auto list = listControls(sys, fd, "/dev/video0");
    ASSERT_TRUE(list);
    dev.unplug();
    auto r = setControl(sys, fd, "/dev/video0", *findControl(*list, {"brightness", 0, ""}), 10);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), "/dev/video0: VIDIOC_S_EXT_CTRLS brightness: No such device");
}

} // namespace
} // namespace rangefinder::drivers
