// SPDX-License-Identifier: Apache-2.0
// listV4l2Cameras over a built /dev and /sys tree whose nodes the scripted kernel answers.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/camera/camera_list.h"
#include "fake_v4l2.h"

namespace rangefinder::drivers {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;

class TheCameraList : public ::testing::Test {
protected:
    fs::path root = testing::testFolder();
    DevicePaths paths{root / "dev", root / "sys"};
    testing::FakeV4l2 sys;

    testing::FakeDevice& node(const std::string& name) {
        std::ofstream(paths.dev / name).put('\0');
        return sys.add((paths.dev / name).string());
    }
    void SetUp() override {
        fs::create_directories(paths.dev / "v4l" / "by-id");
        const fs::path usb = paths.sys / "devices/pci0000:00/0000:00:14.0/usb1/1-1/1-1.2/1-1.2:1.0";
        fs::create_directories(usb);
        fs::create_directories(paths.sys / "class/video4linux/video0");
        fs::create_directory_symlink(usb, paths.sys / "class/video4linux/video0/device");
        fs::create_symlink("../../video0", paths.dev / "v4l/by-id/usb-Fake_Camera-video-index0");
    }
    void TearDown() override { fs::remove_all(root); }
};

TEST_F(TheCameraList, IsEmptyOnAMachineWithoutCameras) {
    EXPECT_TRUE(listV4l2Cameras(sys, paths).empty());
}

TEST_F(TheCameraList, DescribesACaptureNodeWithItsNamesFormatsSizesAndRates) {
    testing::FakeDevice& cam = node("video0");
    cam.card = "HD Webcam C270";
    cam.format = {640, 480, V4L2_PIX_FMT_YUYV, 0, 1280, 614400, 0, 0, 0, 0, 0, 0};
    const auto cameras = listV4l2Cameras(sys, paths);
    ASSERT_EQ(cameras.size(), 1U);
    const CameraInfo& c = cameras[0];
    EXPECT_EQ(c.node, (paths.dev / "video0").string());
    EXPECT_THAT(c.names.byId,
                ElementsAre((paths.dev / "v4l/by-id/usb-Fake_Camera-video-index0").string()));
    EXPECT_EQ(c.names.usbPort, "usb:1-1.2");
    EXPECT_EQ(c.driver, "uvcvideo");
    EXPECT_EQ(c.card, "HD Webcam C270");
    EXPECT_EQ(c.bus, "usb-0000:00:14.0-1.2");
    EXPECT_EQ(c.current, "YUYV 640x480");
    ASSERT_EQ(c.formats.size(), 2U);
    EXPECT_EQ(c.formats[0].fourcc, "YUYV");
    EXPECT_FALSE(c.formats[0].compressed);
    EXPECT_EQ(c.formats[1].fourcc, "MJPG");
    EXPECT_TRUE(c.formats[1].compressed);
    ASSERT_EQ(c.formats[0].sizes.size(), 2U);
    EXPECT_EQ(c.formats[0].sizes[0].width, 640);
    EXPECT_THAT(c.formats[0].sizes[0].fps, ElementsAre(30.0, 15.0));
    EXPECT_EQ(sys.openFds(), 0);
    EXPECT_EQ(cam.opens, 1);
    EXPECT_EQ(std::count(cam.calls.begin(), cam.calls.end(), "S_FMT"), 0) << "changes nothing";
}

TEST_F(TheCameraList, LeavesOutMetadataAndOutputNodes) {
    node("video0");
    node("video1").caps = V4L2_CAP_META_CAPTURE | V4L2_CAP_STREAMING;
    node("video2").caps = V4L2_CAP_VIDEO_OUTPUT | V4L2_CAP_STREAMING; // vivid's output node
    const auto cameras = listV4l2Cameras(sys, paths);
    ASSERT_EQ(cameras.size(), 1U);
    EXPECT_EQ(cameras[0].node, (paths.dev / "video0").string());
}

TEST_F(TheCameraList, ListsANodeItCannotOpenWithTheReason) {
    node("video0").present = false;
    const auto cameras = listV4l2Cameras(sys, paths);
    ASSERT_EQ(cameras.size(), 1U);
    EXPECT_EQ(cameras[0].error,
              (paths.dev / "video0").string() + ": open: No such file or directory");
}

} // namespace
} // namespace rangefinder::drivers
