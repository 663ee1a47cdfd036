// SPDX-License-Identifier: Apache-2.0
// V4l2Camera: a USB (UVC) or virtual (vivid) camera through V4L2 mmap streaming, behind
// FrameSource.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/camera/device_path.h"
#include "drivers/camera/frame_source.h"
#include "drivers/camera/reopener.h"
#include "drivers/camera/v4l2_controls.h"
#include "drivers/sys/sys.h"

namespace rangefinder::drivers {

// What the camera is asked to send. MJPEG frames are decoded to BGR; YUYV frames are
// handed out as they are (PixelFormat::Yuyv), converted only when measured (toBgr).
enum class CaptureFormat { Yuyv, Mjpeg };
std::string_view toString(CaptureFormat format);

struct V4l2Settings {
    // /dev/videoN, a /dev/v4l/by-id/... or by-path/... link (or any symlink), or the USB
    // port "usb:1-1.2". Resolved again at every (re)open: the N changes on replug.
    std::string device = "/dev/video0";
    int width = 640; // the driver must give exactly this size (the model is calibrated on it)
    int height = 480;
    CaptureFormat format = CaptureFormat::Yuyv;
    double fps = 30;               // VIDIOC_S_PARM; 0 keeps the driver's rate
    unsigned buffers = 4;          // mmap buffers to request; at least 4 are asked for
    std::optional<unsigned> input; // VIDIOC_S_INPUT before the format (vivid's HDMI input is 3)

    // Two UVC cameras on one USB 2.0 bus often get ENOSPC from VIDIOC_STREAMON at raw YUYV
    // 30 fps (not enough isochronous bandwidth). Then, in order: MJPEG at the same rate (when
    // fallbackToMjpeg), then each lower rate of fallbackFps in the same format (and in MJPEG).
    bool fallbackToMjpeg = true;
    std::vector<double> fallbackFps{15};

    // Auto exposure and auto white balance move the red threshold: fix them when set.
    // exposure: auto_exposure -> manual, then exposure_time_absolute (UVC unit: 100 us).
    // whiteBalance: white_balance_automatic -> 0, then white_balance_temperature (kelvin).
    std::optional<std::int64_t> exposure;
    std::optional<std::int64_t> whiteBalance;
    // Any further controls by v4l2-ctl name, set in this order after those two.
    std::vector<ControlRequest> controls;

    // While lost, next() tries to reopen at most this often.
    std::chrono::milliseconds retryInterval{1000};
    DevicePaths paths;
};

// What the driver actually set, for logs and for `rangefinder list-cameras`-style reports.
struct StreamInfo {
    std::string node; // the resolved /dev/videoN
    std::string driver, card, bus;
    CaptureFormat format = CaptureFormat::Yuyv;
    std::uint32_t fourcc = 0;
    int width = 0, height = 0;
    std::uint32_t bytesPerLine = 0, sizeImage = 0;
    double fps = 0; // the driver's answer to VIDIOC_S_PARM; 0 when it has no rate control
    unsigned buffers = 0;
    bool monotonicTimestamps = true; // false: frames are stamped at dequeue instead
    std::vector<ControlResult> controls;
};

class V4l2Camera final : public FrameSource {
public:
    explicit V4l2Camera(V4l2Settings settings, Sys& sys = Sys::real());
    ~V4l2Camera() override;
    V4l2Camera(const V4l2Camera&) = delete;
    V4l2Camera& operator=(const V4l2Camera&) = delete;

    std::string name() const override { return settings_.device; }
    tl::expected<void, FrameError> open() override;
    void close() override;
    tl::expected<Frame, FrameError> next(std::chrono::milliseconds timeout) override;
    bool streaming() const override { return reopen_.streaming(); }
    FrameStats stats() const override { return stats_; }

    // The negotiated stream; empty unless streaming.
    std::optional<StreamInfo> stream() const;

private:
    struct Session;

    tl::expected<std::unique_ptr<Session>, FrameError> openSession();
    tl::expected<Frame, FrameError> dequeue(core::Time deadline);
    FrameError lose(FrameError error);

    V4l2Settings settings_;
    Sys& sys_;
    std::unique_ptr<Session> session_;
    Reopener reopen_;
    std::optional<std::uint32_t> lastSequence_;
    FrameStats stats_;
};

} // namespace rangefinder::drivers
