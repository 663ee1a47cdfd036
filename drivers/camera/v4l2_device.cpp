// SPDX-License-Identifier: Apache-2.0
// The V4L2 ioctl helpers: error messages, fourcc names and the format enumerations.
#include "drivers/camera/v4l2_device.h"

#include <cerrno>

#include "base/core/errno_text.h"

namespace rangefinder::drivers {

std::string sysMessage(std::string_view node, std::string_view what, int err) {
    std::string m(node);
    m += ": ";
    m += what;
    m += ": ";
    m += core::errnoText(err);
    return m;
}

tl::expected<void, SysError> v4l2Ioctl(Sys& sys, int fd, unsigned long request, void* arg,
                                       std::string_view requestName, std::string_view node) {
    int r;
    do {
        r = sys.ioctl(fd, request, arg);
    } while (r == -1 && errno == EINTR);
    if (r == -1) {
        const int err = errno;
        return tl::unexpected(SysError{err, sysMessage(node, requestName, err)});
    }
    return {};
}

std::string fourccName(std::uint32_t fourcc) {
    // Bit 31 marks the big-endian variant of a format (v4l2_fourcc_be).
    const bool bigEndian = (fourcc & (1U << 31)) != 0;
    fourcc &= ~(1U << 31);
    std::string s(4, '.');
    for (int i = 0; i < 4; ++i) {
        const char c = static_cast<char>((fourcc >> (8 * i)) & 0xFF);
        if (c >= 0x20 && c < 0x7F)
            s[i] = c;
    }
    return bigEndian ? s + "-BE" : s;
}

std::uint32_t nodeCaps(const v4l2_capability& cap) {
    return (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
}

namespace {

// Calls an ENUM ioctl with index 0, 1, ... until the driver says EINVAL; stops after the first
// answer that is not `discrete` (stepwise and continuous ranges have only index 0).
template <typename T, typename Init, typename Discrete>
std::vector<T> enumerate(Sys& sys, int fd, unsigned long request, std::string_view name, Init init,
                         Discrete discrete) {
    std::vector<T> out;
    for (std::uint32_t i = 0; i < 256; ++i) {
        T item{};
        item.index = i;
        init(item);
        if (!v4l2Ioctl(sys, fd, request, &item, name, ""))
            break;
        out.push_back(item);
        if (!discrete(item))
            break;
    }
    return out;
}

} // namespace

std::vector<v4l2_fmtdesc> enumFormats(Sys& sys, int fd) {
    return enumerate<v4l2_fmtdesc>(
        sys, fd, VIDIOC_ENUM_FMT, "VIDIOC_ENUM_FMT",
        [](v4l2_fmtdesc& d) { d.type = V4L2_BUF_TYPE_VIDEO_CAPTURE; },
        [](const v4l2_fmtdesc&) { return true; });
}

std::vector<v4l2_frmsizeenum> enumFrameSizes(Sys& sys, int fd, std::uint32_t fourcc) {
    return enumerate<v4l2_frmsizeenum>(
        sys, fd, VIDIOC_ENUM_FRAMESIZES, "VIDIOC_ENUM_FRAMESIZES",
        [&](v4l2_frmsizeenum& s) { s.pixel_format = fourcc; },
        [](const v4l2_frmsizeenum& s) { return s.type == V4L2_FRMSIZE_TYPE_DISCRETE; });
}

std::vector<v4l2_frmivalenum> enumFrameIntervals(Sys& sys, int fd, std::uint32_t fourcc,
                                                 std::uint32_t width, std::uint32_t height) {
    return enumerate<v4l2_frmivalenum>(
        sys, fd, VIDIOC_ENUM_FRAMEINTERVALS, "VIDIOC_ENUM_FRAMEINTERVALS",
        [&](v4l2_frmivalenum& v) {
            v.pixel_format = fourcc;
            v.width = width;
            v.height = height;
        },
        [](const v4l2_frmivalenum& v) { return v.type == V4L2_FRMIVAL_TYPE_DISCRETE; });
}

} // namespace rangefinder::drivers
