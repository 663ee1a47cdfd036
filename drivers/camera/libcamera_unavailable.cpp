// SPDX-License-Identifier: Apache-2.0
// The libcamera entry points of a build without libcamera: they say so.
#include "drivers/camera/libcamera_camera.h"

namespace rangefinder::drivers {
namespace {

constexpr const char* kMissing =
    "this rangefinder was built without libcamera (RANGEFINDER_WITH_LIBCAMERA=OFF or "
    "libcamera-dev not found)";

} // namespace

bool libcameraAvailable() {
    return false;
}
std::string libcameraVersion() {
    return {};
}

tl::expected<std::unique_ptr<FrameSource>, std::string>
makeLibcameraCamera(const LibcameraSettings&) {
    return tl::unexpected(std::string(kMissing));
}

tl::expected<std::vector<LibcameraInfo>, std::string> listLibcameraCameras() {
    return tl::unexpected(std::string(kMissing));
}

} // namespace rangefinder::drivers
