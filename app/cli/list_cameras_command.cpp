// SPDX-License-Identifier: Apache-2.0
// `rangefinder list-cameras [--json]`: V4L2 capture devices with stable names, driver and formats.
#include "app/cli/list_cameras_command.h"

#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/cli.h"
#include "app/cli/output.h"

namespace rangefinder::cli {
namespace {

std::string rates(const std::vector<double>& fps) {
    std::string s;
    for (const double f : fps) {
        char r[32];
        std::snprintf(r, sizeof r, "%g", f);
        s += (s.empty() ? "" : ", ") + std::string(r);
    }
    return s.empty() ? s : " (" + s + " fps)";
}

Json cameraJson(const drivers::CameraInfo& c) {
    Json j;
    j["node"] = c.node;
    j["by_id"] = c.names.byId;
    j["by_path"] = c.names.byPath;
    j["usb_port"] = c.names.usbPort.empty() ? Json(nullptr) : Json(c.names.usbPort);
    j["driver"] = c.driver;
    j["card"] = c.card;
    j["bus"] = c.bus;
    j["current"] = c.current;
    Json formats = Json::array();
    for (const drivers::PixelFormatInfo& f : c.formats) {
        Json fj;
        fj["fourcc"] = f.fourcc;
        fj["description"] = f.description;
        fj["compressed"] = f.compressed;
        Json sizes = Json::array();
        for (const drivers::FrameSizeInfo& s : f.sizes)
            sizes.push_back({{"width", s.width}, {"height", s.height}, {"fps", s.fps}});
        fj["sizes"] = sizes;
        if (!f.sizeRange.empty())
            fj["size_range"] = f.sizeRange;
        formats.push_back(fj);
    }
    j["formats"] = formats;
    if (!c.error.empty())
        j["error"] = c.error;
    return j;
}

void writeText(std::ostream& out, const drivers::CameraInfo& c) {
    out << c.node;
    if (!c.card.empty())
        out << "  " << c.card << " (" << c.driver << ")  " << c.bus;
    out << "\n";
    if (!c.error.empty())
        out << "  error:   " << c.error << "\n";
    for (const std::string& n : c.names.byId)
        out << "  by-id:   " << n << "\n";
    for (const std::string& n : c.names.byPath)
        out << "  by-path: " << n << "\n";
    if (!c.names.usbPort.empty())
        out << "  port:    " << c.names.usbPort << "\n";
    if (!c.current.empty())
        out << "  current: " << c.current << "\n";
    for (const drivers::PixelFormatInfo& f : c.formats) {
        out << "  " << f.fourcc << " (" << f.description << (f.compressed ? ", compressed" : "")
            << "):";
        std::string sep = " ";
        for (const drivers::FrameSizeInfo& s : f.sizes) {
            out << sep << s.width << "x" << s.height << rates(s.fps);
            sep = ", ";
        }
        if (!f.sizeRange.empty())
            out << sep << f.sizeRange;
        out << "\n";
    }
}

} // namespace

int writeCameraList(Streams io, bool json, const std::vector<drivers::CameraInfo>& cameras,
                    const std::vector<drivers::LibcameraInfo>& libcameras) {
    if (cameras.empty() && libcameras.empty()) {
        (json ? io.err : io.out) << "no cameras found\n";
        return kMeasured;
    }
    for (const drivers::CameraInfo& c : cameras) {
        if (json)
            io.out << cameraJson(c).dump() << "\n";
        else
            writeText(io.out, c);
    }
    for (const drivers::LibcameraInfo& c : libcameras) {
        if (json)
            io.out << Json{{"libcamera_id", c.id}, {"model", c.model}}.dump() << "\n";
        else
            io.out << "libcamera: " << c.id << (c.model.empty() ? "" : "  " + c.model) << "\n";
    }
    return kMeasured;
}

void addListCamerasCommand(CLI::App& app, Action& action) {
    auto json = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand(
        "list-cameras", "List the V4L2 cameras with their stable names (by-id, by-path, USB port)");
    cmd->add_flag("--json", *json, "One JSON object per camera (JSON Lines)");
    cmd->footer("Any of a camera's names can be the device setting: the /dev/v4l links and the "
                "usb: port survive reboots and replugs, /dev/videoN may not.\nExit codes: 0 "
                "listed (also when there are none), 2 usage.");
    cmd->callback([json, &action] {
        action = [json](Streams io) {
            // libcamera also sees UVC cameras: those show up in both lists.
            auto libcameras = drivers::listLibcameraCameras();
            return writeCameraList(io, *json, drivers::listV4l2Cameras(),
                                   libcameras.value_or(std::vector<drivers::LibcameraInfo>{}));
        };
    });
}

} // namespace rangefinder::cli
