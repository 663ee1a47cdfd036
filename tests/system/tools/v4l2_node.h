// SPDX-License-Identifier: Apache-2.0
// A minimal V4L2 mmap-streaming node for the kernel rig's own tools (feeder and grabber),
// written apart from the camera driver so the rig does not check the driver with itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "drivers/sys/unique_fd.h"

namespace rangefinder::rig {

struct Format {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint32_t bytesPerLine = 0;
    std::uint32_t sizeImage = 0;
};

struct Dequeued {
    std::uint32_t index = 0;
    std::uint32_t sequence = 0;
    std::uint32_t bytesUsed = 0;
};

// Errors carry the device path and strerror: "/dev/video1: VIDIOC_DQBUF: No such device".
struct NodeError {
    int errnum = 0;
    std::string message;
};

class V4l2Node {
public:
    // output: a video output node (frames go in), else a capture node (frames come out).
    V4l2Node(std::string path, bool output) : path_(std::move(path)), output_(output) {}
    V4l2Node(const V4l2Node&) = delete;
    V4l2Node& operator=(const V4l2Node&) = delete;
    ~V4l2Node();

    const std::string& path() const { return path_; }
    int fd() const { return fd_.get(); }

    tl::expected<void, NodeError> open();
    // Sets YUYV at width x height and returns what the driver chose.
    tl::expected<Format, NodeError> setYuyv(std::uint32_t width, std::uint32_t height);
    // Requests and maps up to `count` buffers; returns how many the driver gave.
    tl::expected<std::size_t, NodeError> mapBuffers(std::uint32_t count);
    std::span<std::uint8_t> buffer(std::size_t index) { return buffers_.at(index); }
    tl::expected<void, NodeError> queue(std::uint32_t index, std::uint32_t bytesUsed);
    tl::expected<Dequeued, NodeError> dequeue();
    tl::expected<void, NodeError> streamOn();
    tl::expected<void, NodeError> streamOff();

private:
    NodeError error(const char* what) const;
    std::uint32_t bufType() const;
    void unmap();

    std::string path_;
    bool output_ = false;
    drivers::UniqueFd fd_;
    std::vector<std::span<std::uint8_t>> buffers_;
};

} // namespace rangefinder::rig
