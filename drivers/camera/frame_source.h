// SPDX-License-Identifier: Apache-2.0
// FrameSource: what the appliance asks of a camera (V4L2, libcamera or a replayed dataset).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include <opencv2/core/mat.hpp>
#include <tl/expected.hpp>

#include "base/core/clock.h"
#include "base/core/pixel_format.h"

namespace rangefinder::drivers {

// A frame's bytes are BGR or YUYV (core::PixelFormat); MJPEG is decoded to BGR by the source.

struct Frame {
    cv::Mat image; // owns its pixels: valid after the source moves on
    core::PixelFormat format = core::PixelFormat::Bgr;
    core::Time time{};          // when the frame was captured
    std::uint32_t sequence = 0; // the driver's sequence number (gaps are drops)
};

enum class FrameErrorKind {
    Timeout, // no frame within the timeout; the source is fine
    Lost,    // the device went away (unplugged, ENODEV, POLLERR) or cannot be opened
    Failed,  // another error; the message says which
};

struct FrameError {
    FrameErrorKind kind = FrameErrorKind::Failed;
    std::string message; // names the device: "/dev/video0: VIDIOC_DQBUF: No such device"
};

struct FrameStats {
    std::uint64_t frames = 0;  // delivered
    std::uint64_t dropped = 0; // sequence gaps reported by the driver
    std::uint64_t corrupt = 0; // frames that did not decode (dropped, never fatal)
    std::uint64_t reopens = 0; // successful reopen after a loss
};

class FrameSource {
public:
    virtual ~FrameSource() = default;

    // A name for logs and messages: the configured device ("/dev/rangefinder/left") or
    // the dataset folder.
    virtual std::string name() const = 0;

    // Opens the device, negotiates the format and starts streaming. The constructor never
    // touches hardware; this reports what went wrong.
    [[nodiscard]] virtual tl::expected<void, FrameError> open() = 0;

    // Stops streaming and releases every fd, mapping and buffer.
    virtual void close() = 0;

    // Waits up to `timeout` for the next frame. A lost source reopens itself: while lost,
    // each call tries open() again (at most once per retry interval) and returns Lost until
    // the device is back; then frames flow again and stats().reopens counts it.
    [[nodiscard]] virtual tl::expected<Frame, FrameError>
    next(std::chrono::milliseconds timeout) = 0;

    virtual bool streaming() const = 0;
    virtual FrameStats stats() const = 0;
};

} // namespace rangefinder::drivers
