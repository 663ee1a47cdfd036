// SPDX-License-Identifier: Apache-2.0
// The libcamera backend as far as a machine without a CSI camera can show it, in both builds.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/camera/libcamera_camera.h"

namespace rangefinder::drivers {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;

TEST(TheLibcameraBackend, SaysWhetherThisBuildHasIt) {
    auto camera = makeLibcameraCamera({});
    if (libcameraAvailable()) {
        ASSERT_TRUE(camera);
        EXPECT_THAT(libcameraVersion(), ::testing::MatchesRegex("[0-9]+\\.[0-9]+\\.[0-9]+"));
    } else {
        ASSERT_FALSE(camera);
        EXPECT_THAT(camera.error(), HasSubstr("built without libcamera"));
        EXPECT_THAT(listLibcameraCameras().error(), HasSubstr("built without libcamera"));
    }
}

TEST(TheLibcameraBackend, ReportsACameraItCannotSeeAsLostAndKeepsTrying) {
    if (!libcameraAvailable())
        GTEST_SKIP() << "built without libcamera";
    LibcameraSettings s;
    s.camera = "/base/soc/i2c0mux/i2c@1/imx219@10";
    s.retryInterval = 0ms;
    auto made = makeLibcameraCamera(s);
    ASSERT_TRUE(made);
    FrameSource& camera = **made;
    EXPECT_FALSE(camera.streaming()) << "the constructor touches nothing";
    EXPECT_EQ(camera.name(), "libcamera:/base/soc/i2c0mux/i2c@1/imx219@10");
    auto cameras = listLibcameraCameras();
    ASSERT_TRUE(cameras) << cameras.error();
    bool present = false;
    for (const LibcameraInfo& c : *cameras)
        present = present || c.id == s.camera;
    if (present)
        GTEST_SKIP() << "this machine has that camera";
    auto r = camera.open();
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().kind, FrameErrorKind::Lost);
    EXPECT_THAT(r.error().message, HasSubstr("no such libcamera camera"));
    auto n = camera.next(10ms);
    ASSERT_FALSE(n);
    EXPECT_EQ(n.error().kind, FrameErrorKind::Lost);
    camera.close();
    EXPECT_EQ(camera.next(10ms).error().kind, FrameErrorKind::Failed);
}

} // namespace
} // namespace rangefinder::drivers
