// SPDX-License-Identifier: Apache-2.0
// Enumerating V4L2 capture nodes with QUERYCAP, ENUM_FMT, ENUM_FRAMESIZES and ENUM_FRAMEINTERVALS.
#include "drivers/camera/camera_list.h"

#include <cerrno>

#include <fcntl.h>

#include "drivers/camera/v4l2_device.h"
#include "drivers/sys/unique_fd.h"

namespace rangefinder::drivers {
namespace {

std::string size(std::uint32_t w, std::uint32_t h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

PixelFormatInfo describeFormat(Sys& sys, int fd, const v4l2_fmtdesc& d) {
    PixelFormatInfo f;
    f.fourcc = fourccName(d.pixelformat);
    f.description = driverString(d.description);
    f.compressed = (d.flags & V4L2_FMT_FLAG_COMPRESSED) != 0;
    for (const v4l2_frmsizeenum& s : enumFrameSizes(sys, fd, d.pixelformat)) {
        if (s.type != V4L2_FRMSIZE_TYPE_DISCRETE) {
            f.sizeRange = size(s.stepwise.min_width, s.stepwise.min_height) + " - " +
                          size(s.stepwise.max_width, s.stepwise.max_height);
            if (s.type == V4L2_FRMSIZE_TYPE_STEPWISE)
                f.sizeRange += " step " + size(s.stepwise.step_width, s.stepwise.step_height);
            break;
        }
        FrameSizeInfo size{
            static_cast<int>(s.discrete.width), static_cast<int>(s.discrete.height), {}};
        for (const v4l2_frmivalenum& v :
             enumFrameIntervals(sys, fd, d.pixelformat, s.discrete.width, s.discrete.height))
            if (v.type == V4L2_FRMIVAL_TYPE_DISCRETE && v.discrete.numerator > 0)
                size.fps.push_back(static_cast<double>(v.discrete.denominator) /
                                   v.discrete.numerator);
        f.sizes.push_back(std::move(size));
    }
    return f;
}

} // namespace

std::vector<CameraInfo> listV4l2Cameras(Sys& sys, const DevicePaths& paths) {
    std::vector<CameraInfo> cameras;
    for (const std::string& node : videoNodes(paths)) {
        CameraInfo info;
        info.node = node;
        const int raw = sys.open(node.c_str(), O_RDWR | O_NONBLOCK);
        if (raw < 0) {
            info.error = sysMessage(node, "open", errno);
            info.names = stableNames(node, paths);
            cameras.push_back(std::move(info));
            continue;
        }
        const UniqueFd fd(sys, raw);
        v4l2_capability cap{};
        if (auto r = v4l2Ioctl(sys, fd.get(), VIDIOC_QUERYCAP, &cap, "VIDIOC_QUERYCAP", node); !r) {
            if (r.error().err == ENOTTY)
                continue; // not a V4L2 device
            info.error = r.error().message;
            cameras.push_back(std::move(info));
            continue;
        }
        if (!(nodeCaps(cap) & V4L2_CAP_VIDEO_CAPTURE))
            continue; // a metadata, output or radio node
        info.names = stableNames(node, paths);
        info.driver = driverString(cap.driver);
        info.card = driverString(cap.card);
        info.bus = driverString(cap.bus_info);
        v4l2_format fmt{};
        fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        if (v4l2Ioctl(sys, fd.get(), VIDIOC_G_FMT, &fmt, "VIDIOC_G_FMT", node))
            info.current = fourccName(fmt.fmt.pix.pixelformat) + " " +
                           size(fmt.fmt.pix.width, fmt.fmt.pix.height);
        for (const v4l2_fmtdesc& d : enumFormats(sys, fd.get()))
            info.formats.push_back(describeFormat(sys, fd.get(), d));
        cameras.push_back(std::move(info));
    }
    return cameras;
}

} // namespace rangefinder::drivers
