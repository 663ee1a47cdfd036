// SPDX-License-Identifier: Apache-2.0
// A minimal V4L2 mmap-streaming node for the kernel rig's tools: open, YUYV format, buffers.
#include "tests/system/tools/v4l2_node.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/mman.h>

namespace rangefinder::rig {

namespace {
drivers::Sys& sys() {
    return drivers::Sys::real();
}
} // namespace

V4l2Node::~V4l2Node() {
    unmap();
}

NodeError V4l2Node::error(const char* what) const {
    const int e = errno;
    return {e, path_ + ": " + what + ": " + std::strerror(e)};
}

std::uint32_t V4l2Node::bufType() const {
    return output_ ? V4L2_BUF_TYPE_VIDEO_OUTPUT : V4L2_BUF_TYPE_VIDEO_CAPTURE;
}

void V4l2Node::unmap() {
    for (auto& b : buffers_)
        sys().munmap(b.data(), b.size());
    buffers_.clear();
}

tl::expected<void, NodeError> V4l2Node::open() {
    const int fd = sys().open(path_.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return tl::unexpected(error("open"));
    fd_ = drivers::UniqueFd(sys(), fd);
    v4l2_capability cap{};
    if (sys().ioctl(fd, VIDIOC_QUERYCAP, &cap) < 0)
        return tl::unexpected(error("VIDIOC_QUERYCAP"));
    const std::uint32_t caps =
        (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
    const std::uint32_t want =
        (output_ ? V4L2_CAP_VIDEO_OUTPUT : V4L2_CAP_VIDEO_CAPTURE) | V4L2_CAP_STREAMING;
    if ((caps & want) != want) {
        errno = ENOTTY;
        return tl::unexpected(
            NodeError{ENOTTY, path_ + (output_ ? ": not a streaming video output node"
                                               : ": not a streaming video capture node")});
    }
    return {};
}

tl::expected<Format, NodeError> V4l2Node::setYuyv(std::uint32_t width, std::uint32_t height) {
    v4l2_format fmt{};
    fmt.type = bufType();
    fmt.fmt.pix.width = width;
    fmt.fmt.pix.height = height;
    fmt.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
    fmt.fmt.pix.field = V4L2_FIELD_NONE;
    if (sys().ioctl(fd_.get(), VIDIOC_S_FMT, &fmt) < 0)
        return tl::unexpected(error("VIDIOC_S_FMT"));
    if (fmt.fmt.pix.pixelformat != V4L2_PIX_FMT_YUYV) {
        errno = EINVAL;
        return tl::unexpected(error("VIDIOC_S_FMT refused YUYV"));
    }
    return Format{fmt.fmt.pix.width, fmt.fmt.pix.height, fmt.fmt.pix.bytesperline,
                  fmt.fmt.pix.sizeimage};
}

tl::expected<std::size_t, NodeError> V4l2Node::mapBuffers(std::uint32_t count) {
    v4l2_requestbuffers req{};
    req.count = count;
    req.type = bufType();
    req.memory = V4L2_MEMORY_MMAP;
    if (sys().ioctl(fd_.get(), VIDIOC_REQBUFS, &req) < 0)
        return tl::unexpected(error("VIDIOC_REQBUFS"));
    for (std::uint32_t i = 0; i < req.count; ++i) {
        v4l2_buffer buf{};
        buf.type = bufType();
        buf.memory = V4L2_MEMORY_MMAP;
        buf.index = i;
        if (sys().ioctl(fd_.get(), VIDIOC_QUERYBUF, &buf) < 0)
            return tl::unexpected(error("VIDIOC_QUERYBUF"));
        void* p = sys().mmap(nullptr, buf.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_.get(),
                             buf.m.offset);
        if (p == MAP_FAILED)
            return tl::unexpected(error("mmap"));
        buffers_.emplace_back(static_cast<std::uint8_t*>(p), buf.length);
    }
    return buffers_.size();
}

tl::expected<void, NodeError> V4l2Node::queue(std::uint32_t index, std::uint32_t bytesUsed) {
    v4l2_buffer buf{};
    buf.type = bufType();
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = index;
    buf.bytesused = bytesUsed;
    buf.field = V4L2_FIELD_NONE;
    if (sys().ioctl(fd_.get(), VIDIOC_QBUF, &buf) < 0)
        return tl::unexpected(error("VIDIOC_QBUF"));
    return {};
}

tl::expected<Dequeued, NodeError> V4l2Node::dequeue() {
    v4l2_buffer buf{};
    buf.type = bufType();
    buf.memory = V4L2_MEMORY_MMAP;
    if (sys().ioctl(fd_.get(), VIDIOC_DQBUF, &buf) < 0)
        return tl::unexpected(error("VIDIOC_DQBUF"));
    return Dequeued{buf.index, buf.sequence, buf.bytesused};
}

tl::expected<void, NodeError> V4l2Node::streamOn() {
    int type = static_cast<int>(bufType());
    if (sys().ioctl(fd_.get(), VIDIOC_STREAMON, &type) < 0)
        return tl::unexpected(error("VIDIOC_STREAMON"));
    return {};
}

tl::expected<void, NodeError> V4l2Node::streamOff() {
    int type = static_cast<int>(bufType());
    if (sys().ioctl(fd_.get(), VIDIOC_STREAMOFF, &type) < 0)
        return tl::unexpected(error("VIDIOC_STREAMOFF"));
    return {};
}

} // namespace rangefinder::rig
