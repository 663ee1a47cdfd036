// SPDX-License-Identifier: Apache-2.0
// A scripted V4L2 kernel behind the Sys seam: devices that answer the ioctls, hand out mmap'd
// buffers from memory and fail on cue (format refusals, ENOSPC, EAGAIN, ENODEV, bad frames).
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <linux/videodev2.h>

#include "drivers/sys/sys.h"

namespace rangefinder::drivers::testing {

struct FakeControl {
    std::uint32_t id = 0;
    std::string label; // "Exposure Time, Absolute"
    std::uint32_t type = V4L2_CTRL_TYPE_INTEGER;
    std::int64_t minimum = 0, maximum = 100, step = 1, defaultValue = 0;
    std::int64_t value = 0;
    std::uint32_t flags = 0;
    std::map<std::uint32_t, std::string> menu; // index -> name
};

// One thing the device does when the driver next polls or dequeues.
struct FakeEvent {
    enum class Kind { Frame, DqbufError, PollRevents } kind = Kind::Frame;
    std::vector<std::uint8_t> bytes;        // Frame: what the driver wrote into the buffer
    std::optional<std::uint32_t> bytesUsed; // Frame: reported size (default bytes.size())
    std::uint32_t sequence = 0;
    std::int64_t timeUs = 0; // Frame: the buffer's timestamp
    std::uint32_t flags = 0; // Frame: extra V4L2_BUF_FLAG_* (e.g. ERROR)
    bool monotonic = true;   // Frame: V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC, else UNKNOWN
    int err = 0;             // DqbufError: the errno
    short revents = 0;       // PollRevents: what poll() reports
};

struct FakeDevice {
    // What the device is.
    std::string driver = "uvcvideo";
    std::string card = "Fake Camera";
    std::string bus = "usb-0000:00:14.0-1.2";
    std::uint32_t caps = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
    std::vector<std::uint32_t> formats{V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_MJPEG};
    std::vector<std::pair<std::uint32_t, std::uint32_t>> sizes{{640, 480}, {320, 240}};
    std::optional<std::pair<std::uint32_t, std::uint32_t>> forcedSize; // S_FMT always answers this
    std::uint32_t extraBytesPerLine = 0; // padding at the end of each YUYV row
    bool rateControl = true;
    double maxFps = 30;       // S_PARM answers at most this rate
    unsigned maxBuffers = 32; // REQBUFS answers at most this many
    unsigned inputs = 1;
    bool extControls = true; // QUERY_EXT_CTRL and S_EXT_CTRLS exist (else ENOTTY)
    std::vector<FakeControl> controls;
    // errno for STREAMON given the negotiated format and rate (0 = streams).
    std::function<int(std::uint32_t fourcc, double fps)> streamonError;
    int reqbufsError = 0; // one-shot
    int qbufError = 0;    // one-shot, on the next QBUF after streaming started

    // Where it is.
    bool present = true; // open() fails with ENOENT when false

    // What happens next.
    std::deque<FakeEvent> events;

    // What the driver did to it.
    struct Buffer {
        std::vector<std::uint8_t> memory;
        bool queued = false;
        int mappings = 0;
    };
    std::vector<Buffer> buffers;
    std::deque<std::uint32_t> queue; // indices in QBUF order
    bool streaming = false;
    int openCount = 0;              // fds open now
    int opens = 0;                  // successful open() calls so far
    int streamons = 0;              // STREAMON calls
    std::vector<std::string> calls; // ioctl names in call order
    v4l2_pix_format format{};
    v4l2_fract timePerFrame{1, 30};
    unsigned input = 0;
    std::vector<std::pair<std::uint32_t, double>> streamonTries; // (fourcc, fps) per STREAMON

    FakeControl* control(std::uint32_t id);
    double fps() const { return double(timePerFrame.denominator) / timePerFrame.numerator; }
    int mappedBuffers() const;

    // Scripting helpers.
    void pushYuyv(std::uint32_t sequence, std::int64_t timeUs, std::uint8_t luma = 0x80);
    void pushBytes(std::vector<std::uint8_t> bytes, std::uint32_t sequence, std::int64_t timeUs);
    void pushDqbufError(int err);
    void pushPoll(short revents);
    // The device disappears: ioctls on open fds give ENODEV, poll gives POLLERR|POLLHUP,
    // open() gives ENOENT. replug() brings a fresh device back at the same path.
    void unplug();
    void replug();
    bool unplugged = false;
};

// The usual UVC camera controls: auto_exposure (menu), exposure_time_absolute,
// white_balance_automatic (bool), white_balance_temperature, brightness.
std::vector<FakeControl> uvcControls();

class FakeV4l2 final : public Sys {
public:
    FakeDevice& add(const std::string& path);
    FakeDevice& device(const std::string& path) { return *devices_.at(path); }
    int openFds() const;

    int open(const char* path, int flags) override;
    int close(int fd) override;
    int ioctl(int fd, unsigned long request, void* arg) override;
    void* mmap(void* addr, std::size_t length, int prot, int flags, int fd, off_t offset) override;
    int munmap(void* addr, std::size_t length) override;
    int poll(struct pollfd* fds, nfds_t count, int timeoutMs) override;
    ssize_t read(int, void*, std::size_t) override;
    ssize_t write(int, const void*, std::size_t) override;

    int polls = 0; // poll() calls
    std::vector<int> pollTimeouts;

private:
    int ioctlLocked(FakeDevice& d, unsigned long request, void* arg);

    mutable std::recursive_mutex mutex_;
    std::map<std::string, std::unique_ptr<FakeDevice>> devices_;
    std::map<int, FakeDevice*> fds_;
    std::map<void*, std::pair<FakeDevice*, std::size_t>> maps_; // addr -> device, index
    int nextFd_ = 100;
};

// A fresh folder for the running test, unique across the processes ctest runs in parallel.
std::filesystem::path testFolder();

// 640x480 (or w x h) YUYV bytes of a uniform colour.
std::vector<std::uint8_t> yuyvBytes(int width, int height, std::uint8_t luma);

// A width x height JPEG of a red disc on grey (OpenCV's encoder), as a UVC camera sends.
std::vector<std::uint8_t> jpegBytes(int width, int height, int quality = 90);

} // namespace rangefinder::drivers::testing
