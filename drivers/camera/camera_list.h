// SPDX-License-Identifier: Apache-2.0
// The V4L2 capture devices of this machine: stable names, driver, card, bus, formats and sizes.
#pragma once

#include <string>
#include <vector>

#include "drivers/camera/device_path.h"
#include "drivers/sys/sys.h"

namespace rangefinder::drivers {

struct FrameSizeInfo {
    int width = 0, height = 0;
    std::vector<double> fps; // the discrete rates; empty when the driver lists none
};

struct PixelFormatInfo {
    std::string fourcc;      // "YUYV", "MJPG"
    std::string description; // the driver's "YUYV 4:2:2"
    bool compressed = false;
    std::vector<FrameSizeInfo> sizes; // discrete sizes
    std::string sizeRange; // a stepwise or continuous range: "16x16 - 1920x1080 step 8x8"
};

struct CameraInfo {
    std::string node; // /dev/videoN
    StableNames names;
    std::string driver, card, bus;
    std::string current; // the format set now: "YUYV 640x480"
    std::vector<PixelFormatInfo> formats;
    std::string error; // set when the node could not be opened or queried
};

// Every DEV/videoN that is a V4L2 video capture node (UVC metadata nodes, output nodes and
// non-V4L2 nodes are left out), in node order. Opens each node read-only for queries and
// changes nothing. A node that cannot be opened (busy, no permission) is listed with `error`.
std::vector<CameraInfo> listV4l2Cameras(Sys& sys = Sys::real(), const DevicePaths& paths = {});

} // namespace rangefinder::drivers
