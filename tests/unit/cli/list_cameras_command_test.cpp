// SPDX-License-Identifier: Apache-2.0
// `rangefinder list-cameras`: what a person (or a script, with --json) reads.
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli/cli.h"
#include "app/cli/list_cameras_command.h"
#include "drivers/camera/device_path.h"

namespace rangefinder::cli {
namespace {

using ::testing::HasSubstr;

drivers::CameraInfo webcam() {
    drivers::CameraInfo c;
    c.node = "/dev/video2";
    c.names.byId = {"/dev/v4l/by-id/usb-046d_0825_AB12-video-index0"};
    c.names.byPath = {"/dev/v4l/by-path/pci-0000:00:14.0-usb-0:1.2:1.0-video-index0"};
    c.names.usbPort = "usb:1-1.2";
    c.driver = "uvcvideo";
    c.card = "UVC Camera (046d:0825)";
    c.bus = "usb-0000:00:14.0-1.2";
    c.current = "YUYV 640x480";
    c.formats = {{"YUYV", "YUYV 4:2:2", false, {{640, 480, {30, 15}}, {320, 240, {30}}}, ""},
                 {"MJPG", "Motion-JPEG", true, {{1280, 720, {30}}}, ""}};
    return c;
}

TEST(ListCameras, SaysNoCamerasFoundAndSucceedsWhenThereAreNone) {
    std::ostringstream out, err;
    EXPECT_EQ(writeCameraList({out, err}, false, {}), kMeasured);
    EXPECT_EQ(out.str(), "no cameras found\n");
}

TEST(ListCameras, ShowsEachCamerasStableNamesDriverAndFormats) {
    std::ostringstream out, err;
    ASSERT_EQ(writeCameraList({out, err}, false, {webcam()}), kMeasured);
    EXPECT_EQ(out.str(), "/dev/video2  UVC Camera (046d:0825) (uvcvideo)  usb-0000:00:14.0-1.2\n"
                         "  by-id:   /dev/v4l/by-id/usb-046d_0825_AB12-video-index0\n"
                         "  by-path: /dev/v4l/by-path/pci-0000:00:14.0-usb-0:1.2:1.0-video-index0\n"
                         "  port:    usb:1-1.2\n"
                         "  current: YUYV 640x480\n"
                         "  YUYV (YUYV 4:2:2): 640x480 (30, 15 fps), 320x240 (30 fps)\n"
                         "  MJPG (Motion-JPEG, compressed): 1280x720 (30 fps)\n");
}

TEST(ListCameras, AddsTheCamerasLibcameraSees) {
    std::ostringstream out, err;
    ASSERT_EQ(
        writeCameraList({out, err}, false, {}, {{"/base/soc/i2c0mux/i2c@1/imx219@10", "imx219"}}),
        kMeasured);
    EXPECT_EQ(out.str(), "libcamera: /base/soc/i2c0mux/i2c@1/imx219@10  imx219\n");
}

TEST(ListCameras, WritesOneJsonObjectPerCamera) {
    std::ostringstream out, err;
    auto second = webcam();
    second.node = "/dev/video4";
    second.names = {};
    ASSERT_EQ(writeCameraList({out, err}, true, {webcam(), second}), kMeasured);
    std::istringstream lines(out.str());
    std::string line;
    std::vector<nlohmann::json> objects;
    while (std::getline(lines, line))
        objects.push_back(nlohmann::json::parse(line));
    ASSERT_EQ(objects.size(), 2U);
    EXPECT_EQ(objects[0]["node"], "/dev/video2");
    EXPECT_EQ(objects[0]["usb_port"], "usb:1-1.2");
    EXPECT_EQ(objects[0]["by_id"][0], "/dev/v4l/by-id/usb-046d_0825_AB12-video-index0");
    EXPECT_EQ(objects[0]["formats"][0]["sizes"][0]["fps"][1], 15.0);
    EXPECT_TRUE(objects[1]["usb_port"].is_null());
}

TEST(ListCameras, RunsOnThisMachine) {
    std::ostringstream out, err;
    const char* argv[] = {"rangefinder", "list-cameras"};
    EXPECT_EQ(run(2, argv, out, err), kMeasured) << err.str();
    if (drivers::videoNodes().empty())
        EXPECT_EQ(out.str(), "no cameras found\n");
    else
        EXPECT_THAT(out.str(), ::testing::AnyOf(HasSubstr("/dev/video"), HasSubstr("no cameras")));
}

} // namespace
} // namespace rangefinder::cli
