// SPDX-License-Identifier: Apache-2.0
// Camera names: a /dev/videoN node, a /dev/v4l/by-id|by-path link, or a USB port ("usb:1-1.2").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <tl/expected.hpp>

namespace rangefinder::drivers {

// Where the device and sysfs trees are; tests point these at a folder they build.
struct DevicePaths {
    std::filesystem::path dev = "/dev";
    std::filesystem::path sys = "/sys";
};

// The node to open for a configured camera name. The /dev/videoN numbers change between
// boots and replugs, so this runs at every open:
// - "usb:1-1.2" (the kernel's name of the USB port, as in dmesg "usb 1-1.2: ..."): the
//   lowest-index video node of the device on that port, found through
//   SYS/class/video4linux/*/device;
// - a symlink (by-id, by-path, a udev rule's /dev/rangefinder/left): its target;
// - anything else: itself (open() then says whether it exists).
// An error (no device on that port, a dangling link) means the camera is not there.
tl::expected<std::string, std::string> resolveDevice(const std::string& name,
                                                     const DevicePaths& paths = {});

// The stable names of a node: every DEV/v4l/by-id and DEV/v4l/by-path link to it.
struct StableNames {
    std::vector<std::string> byId;
    std::vector<std::string> byPath;
    std::string usbPort; // "usb:1-1.2", or empty when the node is not a USB device
};
StableNames stableNames(const std::string& node, const DevicePaths& paths = {});

// The video nodes (DEV/videoN), in number order.
std::vector<std::string> videoNodes(const DevicePaths& paths = {});

} // namespace rangefinder::drivers
