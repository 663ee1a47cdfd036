// SPDX-License-Identifier: Apache-2.0
// Camera names resolved through a /dev and /sys tree built by the test.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/camera/device_path.h"
#include "fake_v4l2.h"

namespace rangefinder::drivers {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Two UVC cameras (capture node index 0 and metadata node index 1 each) on ports 1-1.2 and
// 1-1.3 behind a hub, and a platform device with no USB port.
class DeviceNames : public ::testing::Test {
protected:
    fs::path root = testing::testFolder();
    DevicePaths paths{root / "dev", root / "sys"};

    void node(const std::string& name, const std::string& device, int index) {
        std::ofstream(paths.dev / name).put('\0');
        const fs::path devices = paths.sys / "devices" / device;
        fs::create_directories(devices);
        const fs::path entry = paths.sys / "class" / "video4linux" / name;
        fs::create_directories(entry);
        fs::create_directory_symlink(devices, entry / "device");
        std::ofstream(entry / "index") << index << "\n";
    }
    void SetUp() override {
        fs::create_directories(paths.dev / "v4l" / "by-id");
        fs::create_directories(paths.dev / "v4l" / "by-path");
        const std::string hub = "pci0000:00/0000:00:14.0/usb1/1-1/";
        node("video2", hub + "1-1.2/1-1.2:1.0", 0);
        node("video3", hub + "1-1.2/1-1.2:1.0", 1);
        node("video10", hub + "1-1.3/1-1.3:1.0", 0);
        node("video11", hub + "1-1.3/1-1.3:1.0", 1);
        node("video0", "platform/vivid.0", 0);
        fs::create_symlink("../../video2", paths.dev / "v4l" / "by-id" / "usb-Cam_A-video-index0");
        fs::create_symlink("../../video3", paths.dev / "v4l" / "by-id" / "usb-Cam_A-video-index1");
        fs::create_symlink("../../video2", paths.dev / "v4l" / "by-path" /
                                               "pci-0000:00:14.0-usb-0:1.2:1.0-video-index0");
        fs::create_symlink("../../video9", paths.dev / "v4l" / "by-id" / "usb-Gone-video-index0");
    }
    void TearDown() override { fs::remove_all(root); }
    std::string dev(const std::string& name) { return (paths.dev / name).string(); }
};

TEST_F(DeviceNames, ResolveAUsbPortToTheCaptureNodeOfTheCameraThere) {
    EXPECT_EQ(resolveDevice("usb:1-1.2", paths), dev("video2"));
    EXPECT_EQ(resolveDevice("usb:1-1.3", paths), dev("video10"));
}

TEST_F(DeviceNames, SayWhenNoCameraIsOnThePort) {
    auto r = resolveDevice("usb:1-1.4", paths);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), "usb:1-1.4: no video device on USB port 1-1.4");
    EXPECT_FALSE(resolveDevice("usb:1-1", paths)) << "the hub is not a camera's port";
}

TEST_F(DeviceNames, RefuseAMalformedPort) {
    auto r = resolveDevice("usb:left", paths);
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error(), HasSubstr("not a USB port name"));
}

TEST_F(DeviceNames, FollowByIdAndByPathLinksToTheirNode) {
    EXPECT_EQ(resolveDevice(dev("v4l/by-id/usb-Cam_A-video-index0"), paths),
              fs::canonical(dev("video2")).string());
    EXPECT_EQ(resolveDevice(dev("v4l/by-path/pci-0000:00:14.0-usb-0:1.2:1.0-video-index0"), paths),
              fs::canonical(dev("video2")).string());
}

TEST_F(DeviceNames, SayALinkIsDangling) {
    auto r = resolveDevice(dev("v4l/by-id/usb-Gone-video-index0"), paths);
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error(), HasSubstr("link to a device that is not there"));
}

TEST_F(DeviceNames, PassAPlainNodeThrough) {
    EXPECT_EQ(resolveDevice("/dev/video7", paths), "/dev/video7");
}

TEST_F(DeviceNames, ListEveryStableNameOfANode) {
    const StableNames names = stableNames(dev("video2"), paths);
    EXPECT_THAT(names.byId, ElementsAre(dev("v4l/by-id/usb-Cam_A-video-index0")));
    EXPECT_THAT(names.byPath,
                ElementsAre(dev("v4l/by-path/pci-0000:00:14.0-usb-0:1.2:1.0-video-index0")));
    EXPECT_EQ(names.usbPort, "usb:1-1.2");
    const StableNames vivid = stableNames(dev("video0"), paths);
    EXPECT_TRUE(vivid.byId.empty());
    EXPECT_EQ(vivid.usbPort, "");
}

TEST_F(DeviceNames, ListTheVideoNodesInNumberOrder) {
    std::ofstream(paths.dev / "video-not-a-node").put('\0');
    EXPECT_THAT(videoNodes(paths), ElementsAre(dev("video0"), dev("video2"), dev("video3"),
                                               dev("video10"), dev("video11")));
}

TEST_F(DeviceNames, ListNothingWhereThereIsNoDevFolder) {
    EXPECT_TRUE(videoNodes({root / "nowhere", root / "sys"}).empty());
}

} // namespace
} // namespace rangefinder::drivers
