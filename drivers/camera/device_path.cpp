// SPDX-License-Identifier: Apache-2.0
// Resolving camera names through /dev symlinks and sysfs, and finding a node's stable names.
#include "drivers/camera/device_path.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <regex>
#include <tuple>

namespace rangefinder::drivers {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kUsbPrefix = "usb:";

// "1-1.2": a USB device's sysfs name (bus-port.port...); "1-1.2:1.0" is its interface.
bool isUsbPortName(const std::string& s) {
    static const std::regex port(R"(\d+-\d+(\.\d+)*)");
    return std::regex_match(s, port);
}

int readIndex(const fs::path& classEntry) {
    std::ifstream in(classEntry / "index");
    int index = 0;
    return (in >> index) ? index : 0;
}

// The number N of "videoN" (for ordering); -1 when it is not such a name.
long nodeNumber(const std::string& name) {
    constexpr std::string_view kPrefix = "video";
    if (name.rfind(kPrefix, 0) != 0 || name.size() == kPrefix.size())
        return -1;
    long n = -1;
    const char* end = name.data() + name.size();
    auto [ptr, ec] = std::from_chars(name.data() + kPrefix.size(), end, n);
    return ec == std::errc() && ptr == end ? n : -1;
}

// The USB port of the device behind a sysfs class entry, from its "device" link.
std::string usbPortOf(const fs::path& classEntry) {
    std::error_code ec;
    const fs::path device = fs::canonical(classEntry / "device", ec);
    if (ec)
        return {};
    std::string port;
    for (const fs::path& part : device)
        if (isUsbPortName(part.string()))
            port = part.string(); // the deepest one: hubs come first
    return port;
}

std::vector<std::string> linksTo(const fs::path& dir, const fs::path& target) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        std::error_code ec2;
        if (entry.is_symlink(ec2) && fs::canonical(entry.path(), ec2) == target && !ec2)
            out.push_back(entry.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

tl::expected<std::string, std::string> resolveDevice(const std::string& name,
                                                     const DevicePaths& paths) {
    std::error_code ec;
    if (name.rfind(kUsbPrefix, 0) == 0) {
        const std::string port = name.substr(kUsbPrefix.size());
        if (!isUsbPortName(port))
            return tl::unexpected(name + ": not a USB port name (expected usb:BUS-PORT[.PORT]..., "
                                         "e.g. usb:1-1.2)");
        const fs::path classDir = paths.sys / "class" / "video4linux";
        struct Candidate {
            int index;
            long number;
            std::string node;
        };
        std::vector<Candidate> found;
        for (const auto& entry : fs::directory_iterator(classDir, ec)) {
            const std::string node = entry.path().filename().string();
            if (nodeNumber(node) < 0 || usbPortOf(entry.path()) != port)
                continue;
            found.push_back({readIndex(entry.path()), nodeNumber(node), node});
        }
        if (found.empty())
            return tl::unexpected(name + ": no video device on USB port " + port);
        // UVC gives a camera a capture node (index 0) and a metadata node (index 1).
        std::sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) {
            return std::tie(a.index, a.number) < std::tie(b.index, b.number);
        });
        return (paths.dev / found.front().node).string();
    }
    if (fs::is_symlink(name, ec)) {
        const fs::path target = fs::canonical(name, ec);
        if (ec)
            return tl::unexpected(name + ": link to a device that is not there (" + ec.message() +
                                  ")");
        return target.string();
    }
    return name;
}

StableNames stableNames(const std::string& node, const DevicePaths& paths) {
    StableNames names;
    std::error_code ec;
    const fs::path target = fs::canonical(node, ec);
    if (ec)
        return names;
    names.byId = linksTo(paths.dev / "v4l" / "by-id", target);
    names.byPath = linksTo(paths.dev / "v4l" / "by-path", target);
    const std::string port =
        usbPortOf(paths.sys / "class" / "video4linux" / fs::path(node).filename());
    if (!port.empty())
        names.usbPort = std::string(kUsbPrefix) + port;
    return names;
}

std::vector<std::string> videoNodes(const DevicePaths& paths) {
    std::vector<std::pair<long, std::string>> nodes;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(paths.dev, ec)) {
        const std::string name = entry.path().filename().string();
        if (const long n = nodeNumber(name); n >= 0)
            nodes.emplace_back(n, entry.path().string());
    }
    std::sort(nodes.begin(), nodes.end());
    std::vector<std::string> out;
    out.reserve(nodes.size());
    for (auto& [n, path] : nodes)
        out.push_back(std::move(path));
    return out;
}

} // namespace rangefinder::drivers
