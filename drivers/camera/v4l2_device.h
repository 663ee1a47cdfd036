// SPDX-License-Identifier: Apache-2.0
// Typed helpers for the V4L2 ioctls over the Sys seam, shared by V4l2Camera and the lister.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <linux/videodev2.h>
#include <tl/expected.hpp>

#include "drivers/sys/sys.h"

namespace rangefinder::drivers {

// A failed system call: its errno and "NODE: VIDIOC_X: strerror".
struct SysError {
    int err = 0;
    std::string message;
};

// "NODE: WHAT: strerror(err)".
std::string sysMessage(std::string_view node, std::string_view what, int err);

// One ioctl through the seam; EINTR is retried.
tl::expected<void, SysError> v4l2Ioctl(Sys& sys, int fd, unsigned long request, void* arg,
                                       std::string_view requestName, std::string_view node);

// "YUYV", "MJPG"; unprintable bytes become '.'.
std::string fourccName(std::uint32_t fourcc);

// The capabilities of the opened node (device_caps when the driver fills it in).
std::uint32_t nodeCaps(const v4l2_capability& cap);

// The text of a fixed-size, maybe unterminated, driver string field (char or __u8).
template <typename Char, std::size_t N> std::string driverString(const Char (&field)[N]) {
    static_assert(sizeof(Char) == 1);
    std::size_t n = 0;
    while (n < N && field[n] != 0)
        ++n;
    return std::string(reinterpret_cast<const char*>(field), n);
}

std::vector<v4l2_fmtdesc> enumFormats(Sys& sys, int fd);
std::vector<v4l2_frmsizeenum> enumFrameSizes(Sys& sys, int fd, std::uint32_t fourcc);
std::vector<v4l2_frmivalenum> enumFrameIntervals(Sys& sys, int fd, std::uint32_t fourcc,
                                                 std::uint32_t width, std::uint32_t height);

} // namespace rangefinder::drivers
