// SPDX-License-Identifier: Apache-2.0
// The scripted V4L2 devices of the camera tests: ioctls, buffers and faults as a driver gives them.
#include "fake_v4l2.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sys/mman.h>
#include <unistd.h>

namespace rangefinder::drivers::testing {
namespace {

constexpr off_t kOffsetStep = 1 << 20; // buffer i is mapped at offset i * kOffsetStep

template <std::size_t N> void copyString(std::uint8_t (&field)[N], const std::string& s) {
    std::memset(field, 0, N);
    std::memcpy(field, s.data(), std::min(N - 1, s.size()));
}

int fail(int err) {
    errno = err;
    return -1;
}

std::string requestName(unsigned long request) {
    switch (request) {
    case VIDIOC_QUERYCAP:
        return "QUERYCAP";
    case VIDIOC_ENUM_FMT:
        return "ENUM_FMT";
    case VIDIOC_ENUM_FRAMESIZES:
        return "ENUM_FRAMESIZES";
    case VIDIOC_ENUM_FRAMEINTERVALS:
        return "ENUM_FRAMEINTERVALS";
    case VIDIOC_S_FMT:
        return "S_FMT";
    case VIDIOC_G_FMT:
        return "G_FMT";
    case VIDIOC_G_PARM:
        return "G_PARM";
    case VIDIOC_S_PARM:
        return "S_PARM";
    case VIDIOC_S_INPUT:
        return "S_INPUT";
    case VIDIOC_REQBUFS:
        return "REQBUFS";
    case VIDIOC_QUERYBUF:
        return "QUERYBUF";
    case VIDIOC_QBUF:
        return "QBUF";
    case VIDIOC_DQBUF:
        return "DQBUF";
    case VIDIOC_STREAMON:
        return "STREAMON";
    case VIDIOC_STREAMOFF:
        return "STREAMOFF";
    case VIDIOC_QUERYCTRL:
        return "QUERYCTRL";
    case VIDIOC_QUERY_EXT_CTRL:
        return "QUERY_EXT_CTRL";
    case VIDIOC_QUERYMENU:
        return "QUERYMENU";
    case VIDIOC_S_CTRL:
        return "S_CTRL";
    case VIDIOC_S_EXT_CTRLS:
        return "S_EXT_CTRLS";
    default:
        return "other";
    }
}

template <typename Query> void fillQuery(Query& q, const FakeControl& c) {
    q.id = c.id;
    q.type = c.type;
    std::memset(q.name, 0, sizeof q.name);
    std::memcpy(q.name, c.label.data(), std::min(sizeof q.name - 1, c.label.size()));
    q.minimum = static_cast<decltype(q.minimum)>(c.minimum);
    q.maximum = static_cast<decltype(q.maximum)>(c.maximum);
    q.step = static_cast<decltype(q.step)>(c.step);
    q.default_value = static_cast<decltype(q.default_value)>(c.defaultValue);
    q.flags = c.flags;
}

const FakeControl* nextControl(const std::vector<FakeControl>& controls, std::uint32_t after) {
    const FakeControl* best = nullptr;
    for (const FakeControl& c : controls)
        if (c.id > after && (!best || c.id < best->id))
            best = &c;
    return best;
}

int setValue(FakeControl* c, std::int64_t value) {
    if (!c)
        return fail(EINVAL);
    if (c->flags & V4L2_CTRL_FLAG_READ_ONLY)
        return fail(EACCES);
    if (value < c->minimum || value > c->maximum)
        return fail(ERANGE);
    c->value = value;
    return 0;
}

} // namespace

FakeControl* FakeDevice::control(std::uint32_t id) {
    for (FakeControl& c : controls)
        if (c.id == id)
            return &c;
    return nullptr;
}

int FakeDevice::mappedBuffers() const {
    int n = 0;
    for (const Buffer& b : buffers)
        n += b.mappings;
    return n;
}

void FakeDevice::pushYuyv(std::uint32_t sequence, std::int64_t timeUs, std::uint8_t luma) {
    const auto [w, h] = forcedSize.value_or(
        std::pair{format.width ? format.width : 640, format.height ? format.height : 480});
    std::vector<std::uint8_t> bytes;
    const std::size_t stride = w * 2 + extraBytesPerLine;
    bytes.assign(stride * h, 0);
    for (std::size_t y = 0; y < h; ++y)
        for (std::size_t x = 0; x < w; ++x) {
            bytes[y * stride + 2 * x] = luma;
            bytes[y * stride + 2 * x + 1] = 0x80;
        }
    pushBytes(std::move(bytes), sequence, timeUs);
}

void FakeDevice::pushBytes(std::vector<std::uint8_t> bytes, std::uint32_t sequence,
                           std::int64_t timeUs) {
    FakeEvent e;
    e.bytes = std::move(bytes);
    e.sequence = sequence;
    e.timeUs = timeUs;
    events.push_back(std::move(e));
}

void FakeDevice::pushDqbufError(int err) {
    FakeEvent e;
    e.kind = FakeEvent::Kind::DqbufError;
    e.err = err;
    events.push_back(e);
}

void FakeDevice::pushPoll(short revents) {
    FakeEvent e;
    e.kind = FakeEvent::Kind::PollRevents;
    e.revents = revents;
    events.push_back(e);
}

void FakeDevice::unplug() {
    unplugged = true;
    present = false;
    streaming = false;
    events.clear();
}

void FakeDevice::replug() {
    unplugged = false;
    present = true;
}

std::vector<FakeControl> uvcControls() {
    auto make = [](std::uint32_t id, std::string label, std::uint32_t type, std::int64_t min,
                   std::int64_t max, std::int64_t step, std::int64_t def, std::uint32_t flags) {
        FakeControl c;
        c.id = id;
        c.label = std::move(label);
        c.type = type;
        c.minimum = min;
        c.maximum = max;
        c.step = step;
        c.defaultValue = c.value = def;
        c.flags = flags;
        return c;
    };
    std::vector<FakeControl> c;
    c.push_back(make(V4L2_CID_BRIGHTNESS, "Brightness", V4L2_CTRL_TYPE_INTEGER, 0, 255, 1, 128, 0));
    c.push_back(make(V4L2_CID_AUTO_WHITE_BALANCE, "White Balance, Automatic",
                     V4L2_CTRL_TYPE_BOOLEAN, 0, 1, 1, 1, 0));
    c.push_back(make(V4L2_CID_WHITE_BALANCE_TEMPERATURE, "White Balance Temperature",
                     V4L2_CTRL_TYPE_INTEGER, 2800, 6500, 10, 4600, V4L2_CTRL_FLAG_INACTIVE));
    c.push_back(make(V4L2_CID_EXPOSURE_AUTO, "Auto Exposure", V4L2_CTRL_TYPE_MENU, 0, 3, 1, 3, 0));
    c.back().menu = {{1, "Manual Mode"}, {3, "Aperture Priority Mode"}};
    c.push_back(make(V4L2_CID_EXPOSURE_ABSOLUTE, "Exposure Time, Absolute", V4L2_CTRL_TYPE_INTEGER,
                     3, 2047, 1, 250, V4L2_CTRL_FLAG_INACTIVE));
    return c;
}

FakeDevice& FakeV4l2::add(const std::string& path) {
    std::lock_guard lock(mutex_);
    auto& d = devices_[path];
    d = std::make_unique<FakeDevice>();
    return *d;
}

int FakeV4l2::openFds() const {
    std::lock_guard lock(mutex_);
    return static_cast<int>(fds_.size());
}

int FakeV4l2::open(const char* path, int) {
    std::lock_guard lock(mutex_);
    auto it = devices_.find(path);
    if (it == devices_.end() || !it->second->present)
        return fail(ENOENT);
    FakeDevice& d = *it->second;
    if (d.openCount == 0) { // a fresh device after replug: no stale state
        d.buffers.clear();
        d.queue.clear();
        d.streaming = false;
    }
    ++d.openCount;
    ++d.opens;
    const int fd = nextFd_++;
    fds_[fd] = &d;
    return fd;
}

int FakeV4l2::close(int fd) {
    std::lock_guard lock(mutex_);
    auto it = fds_.find(fd);
    if (it == fds_.end())
        return fail(EBADF);
    FakeDevice& d = *it->second;
    --d.openCount;
    if (d.openCount == 0) {
        d.streaming = false; // closing the last fd releases the queue, as vb2 does
        d.queue.clear();
        for (auto& b : d.buffers)
            b.queued = false;
    }
    fds_.erase(it);
    return 0;
}

int FakeV4l2::ioctl(int fd, unsigned long request, void* arg) {
    std::lock_guard lock(mutex_);
    auto it = fds_.find(fd);
    if (it == fds_.end())
        return fail(EBADF);
    FakeDevice& d = *it->second;
    d.calls.push_back(requestName(request));
    if (d.unplugged)
        return fail(ENODEV);
    return ioctlLocked(d, request, arg);
}

int FakeV4l2::ioctlLocked(FakeDevice& d, unsigned long request, void* arg) {
    switch (request) {
    case VIDIOC_QUERYCAP: {
        auto* cap = static_cast<v4l2_capability*>(arg);
        std::memset(cap, 0, sizeof *cap);
        copyString(cap->driver, d.driver);
        copyString(cap->card, d.card);
        copyString(cap->bus_info, d.bus);
        cap->capabilities = d.caps | V4L2_CAP_DEVICE_CAPS;
        cap->device_caps = d.caps;
        return 0;
    }
    case VIDIOC_ENUM_FMT: {
        auto* f = static_cast<v4l2_fmtdesc*>(arg);
        if (f->index >= d.formats.size())
            return fail(EINVAL);
        f->pixelformat = d.formats[f->index];
        f->flags = f->pixelformat == V4L2_PIX_FMT_MJPEG ? V4L2_FMT_FLAG_COMPRESSED : 0;
        copyString(f->description,
                   f->pixelformat == V4L2_PIX_FMT_MJPEG ? "Motion-JPEG" : "YUYV 4:2:2");
        return 0;
    }
    case VIDIOC_ENUM_FRAMESIZES: {
        auto* s = static_cast<v4l2_frmsizeenum*>(arg);
        if (std::find(d.formats.begin(), d.formats.end(), s->pixel_format) == d.formats.end() ||
            s->index >= d.sizes.size())
            return fail(EINVAL);
        s->type = V4L2_FRMSIZE_TYPE_DISCRETE;
        s->discrete = {d.sizes[s->index].first, d.sizes[s->index].second};
        return 0;
    }
    case VIDIOC_ENUM_FRAMEINTERVALS: {
        auto* v = static_cast<v4l2_frmivalenum*>(arg);
        if (v->index >= 2)
            return fail(EINVAL);
        v->type = V4L2_FRMIVAL_TYPE_DISCRETE;
        v->discrete = {1, v->index == 0 ? 30U : 15U};
        return 0;
    }
    case VIDIOC_G_FMT:
    case VIDIOC_S_FMT: {
        auto* f = static_cast<v4l2_format*>(arg);
        if (f->type != V4L2_BUF_TYPE_VIDEO_CAPTURE)
            return fail(EINVAL);
        if (request == VIDIOC_S_FMT) {
            if (!d.buffers.empty())
                return fail(EBUSY);
            v4l2_pix_format p = f->fmt.pix;
            if (std::find(d.formats.begin(), d.formats.end(), p.pixelformat) == d.formats.end())
                p.pixelformat = d.formats.front();
            if (d.forcedSize) {
                p.width = d.forcedSize->first;
                p.height = d.forcedSize->second;
            }
            p.field = V4L2_FIELD_NONE;
            const bool mjpeg = p.pixelformat == V4L2_PIX_FMT_MJPEG;
            p.bytesperline = mjpeg ? 0 : p.width * 2 + d.extraBytesPerLine;
            p.sizeimage = mjpeg ? p.width * p.height * 2 : p.bytesperline * p.height;
            d.format = p;
        }
        f->fmt.pix = d.format;
        return 0;
    }
    case VIDIOC_G_PARM:
    case VIDIOC_S_PARM: {
        if (!d.rateControl)
            return fail(ENOTTY);
        auto* p = static_cast<v4l2_streamparm*>(arg);
        if (request == VIDIOC_S_PARM) {
            v4l2_fract t = p->parm.capture.timeperframe;
            if (t.numerator == 0 || t.denominator == 0)
                t = {1, 30};
            if (double(t.denominator) / t.numerator > d.maxFps)
                t = {1, static_cast<std::uint32_t>(d.maxFps)};
            d.timePerFrame = t;
        }
        std::memset(&p->parm, 0, sizeof p->parm);
        p->parm.capture.capability = V4L2_CAP_TIMEPERFRAME;
        p->parm.capture.timeperframe = d.timePerFrame;
        return 0;
    }
    case VIDIOC_S_INPUT: {
        const int input = *static_cast<int*>(arg);
        if (input < 0 || static_cast<unsigned>(input) >= d.inputs)
            return fail(EINVAL);
        d.input = static_cast<unsigned>(input);
        return 0;
    }
    case VIDIOC_REQBUFS: {
        auto* r = static_cast<v4l2_requestbuffers*>(arg);
        if (r->memory != V4L2_MEMORY_MMAP)
            return fail(EINVAL);
        if (d.reqbufsError)
            return fail(std::exchange(d.reqbufsError, 0));
        if (d.streaming)
            return fail(EBUSY);
        if (d.mappedBuffers() > 0)
            return fail(EBUSY); // vb2 refuses to free mapped buffers
        d.buffers.clear();
        d.queue.clear();
        r->count = std::min(r->count, d.maxBuffers);
        d.buffers.resize(r->count);
        for (auto& b : d.buffers)
            b.memory.assign(d.format.sizeimage, 0);
        return 0;
    }
    case VIDIOC_QUERYBUF: {
        auto* b = static_cast<v4l2_buffer*>(arg);
        if (b->index >= d.buffers.size())
            return fail(EINVAL);
        b->length = static_cast<std::uint32_t>(d.buffers[b->index].memory.size());
        b->m.offset = static_cast<std::uint32_t>(b->index * kOffsetStep);
        return 0;
    }
    case VIDIOC_QBUF: {
        auto* b = static_cast<v4l2_buffer*>(arg);
        if (b->index >= d.buffers.size() || d.buffers[b->index].queued)
            return fail(EINVAL);
        if (d.streaming && d.qbufError)
            return fail(std::exchange(d.qbufError, 0));
        d.buffers[b->index].queued = true;
        d.queue.push_back(b->index);
        return 0;
    }
    case VIDIOC_DQBUF: {
        auto* b = static_cast<v4l2_buffer*>(arg);
        if (!d.streaming)
            return fail(EINVAL);
        if (d.events.empty() || d.queue.empty())
            return fail(EAGAIN);
        FakeEvent e = d.events.front();
        if (e.kind == FakeEvent::Kind::PollRevents)
            return fail(EAGAIN);
        d.events.pop_front();
        if (e.kind == FakeEvent::Kind::DqbufError)
            return fail(e.err);
        const std::uint32_t index = d.queue.front();
        d.queue.pop_front();
        auto& buffer = d.buffers[index];
        buffer.queued = false;
        const std::size_t n = std::min(buffer.memory.size(), e.bytes.size());
        std::copy_n(e.bytes.begin(), n, buffer.memory.begin());
        b->index = index;
        b->bytesused = e.bytesUsed.value_or(static_cast<std::uint32_t>(n));
        b->sequence = e.sequence;
        b->flags =
            e.flags | V4L2_BUF_FLAG_DONE |
            (e.monotonic ? V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC : V4L2_BUF_FLAG_TIMESTAMP_UNKNOWN);
        b->timestamp.tv_sec = e.timeUs / 1000000;
        b->timestamp.tv_usec = e.timeUs % 1000000;
        b->length = static_cast<std::uint32_t>(buffer.memory.size());
        return 0;
    }
    case VIDIOC_STREAMON: {
        if (d.buffers.empty())
            return fail(EINVAL);
        ++d.streamons;
        d.streamonTries.emplace_back(d.format.pixelformat, d.fps());
        if (d.streamonError)
            if (const int err = d.streamonError(d.format.pixelformat, d.fps()))
                return fail(err);
        d.streaming = true;
        return 0;
    }
    case VIDIOC_STREAMOFF: {
        d.streaming = false;
        d.queue.clear();
        for (auto& b : d.buffers)
            b.queued = false;
        return 0;
    }
    case VIDIOC_QUERY_EXT_CTRL: {
        if (!d.extControls)
            return fail(ENOTTY);
        auto* q = static_cast<v4l2_query_ext_ctrl*>(arg);
        const FakeControl* c = nullptr;
        if (q->id & V4L2_CTRL_FLAG_NEXT_CTRL)
            c = nextControl(d.controls,
                            q->id & ~(V4L2_CTRL_FLAG_NEXT_CTRL | V4L2_CTRL_FLAG_NEXT_COMPOUND));
        else
            c = d.control(q->id);
        if (!c)
            return fail(EINVAL);
        fillQuery(*q, *c);
        return 0;
    }
    case VIDIOC_QUERYCTRL: {
        auto* q = static_cast<v4l2_queryctrl*>(arg);
        const FakeControl* c = (q->id & V4L2_CTRL_FLAG_NEXT_CTRL)
                                   ? nextControl(d.controls, q->id & ~V4L2_CTRL_FLAG_NEXT_CTRL)
                                   : d.control(q->id);
        if (!c)
            return fail(EINVAL);
        fillQuery(*q, *c);
        return 0;
    }
    case VIDIOC_QUERYMENU: {
        auto* m = static_cast<v4l2_querymenu*>(arg);
        const FakeControl* c = d.control(m->id);
        if (!c || !c->menu.count(m->index))
            return fail(EINVAL);
        std::uint8_t name[sizeof m->name];
        copyString(name, c->menu.at(m->index));
        std::memcpy(m->name, name, sizeof name); // v4l2_querymenu is packed
        return 0;
    }
    case VIDIOC_S_CTRL: {
        auto* c = static_cast<v4l2_control*>(arg);
        return setValue(d.control(c->id), c->value);
    }
    case VIDIOC_S_EXT_CTRLS: {
        if (!d.extControls)
            return fail(ENOTTY);
        auto* list = static_cast<v4l2_ext_controls*>(arg);
        for (std::uint32_t i = 0; i < list->count; ++i) {
            FakeControl* c = d.control(list->controls[i].id);
            const std::int64_t v = c && c->type == V4L2_CTRL_TYPE_INTEGER64
                                       ? list->controls[i].value64
                                       : list->controls[i].value;
            if (setValue(c, v) != 0) {
                list->error_idx = i;
                return -1;
            }
        }
        return 0;
    }
    default:
        return fail(ENOTTY);
    }
}

void* FakeV4l2::mmap(void*, std::size_t length, int, int, int fd, off_t offset) {
    std::lock_guard lock(mutex_);
    auto it = fds_.find(fd);
    if (it == fds_.end()) {
        errno = EBADF;
        return MAP_FAILED;
    }
    FakeDevice& d = *it->second;
    const auto index = static_cast<std::size_t>(offset / kOffsetStep);
    if (d.unplugged || offset % kOffsetStep != 0 || index >= d.buffers.size() ||
        length != d.buffers[index].memory.size()) {
        errno = d.unplugged ? ENODEV : EINVAL;
        return MAP_FAILED;
    }
    ++d.buffers[index].mappings;
    void* addr = d.buffers[index].memory.data();
    maps_[addr] = {&d, index};
    return addr;
}

int FakeV4l2::munmap(void* addr, std::size_t length) {
    std::lock_guard lock(mutex_);
    auto it = maps_.find(addr);
    if (it == maps_.end())
        return fail(EINVAL);
    auto [d, index] = it->second;
    if (index >= d->buffers.size() || length != d->buffers[index].memory.size())
        return fail(EINVAL);
    --d->buffers[index].mappings;
    maps_.erase(it);
    return 0;
}

int FakeV4l2::poll(struct pollfd* fds, nfds_t count, int timeoutMs) {
    std::lock_guard lock(mutex_);
    ++polls;
    pollTimeouts.push_back(timeoutMs);
    int ready = 0;
    for (nfds_t i = 0; i < count; ++i) {
        fds[i].revents = 0;
        auto it = fds_.find(fds[i].fd);
        if (it == fds_.end()) {
            fds[i].revents = POLLNVAL;
        } else {
            FakeDevice& d = *it->second;
            if (d.unplugged) {
                fds[i].revents = POLLERR | POLLHUP;
            } else if (!d.events.empty() && d.events.front().kind == FakeEvent::Kind::PollRevents) {
                fds[i].revents = d.events.front().revents;
                d.events.pop_front();
            } else if (!d.streaming) {
                fds[i].revents = POLLERR;
            } else if (!d.events.empty() && !d.queue.empty()) {
                fds[i].revents = POLLIN;
            }
        }
        if (fds[i].revents)
            ++ready;
    }
    // No real waiting: an idle device answers "timeout" at once.
    return ready;
}

ssize_t FakeV4l2::read(int, void*, std::size_t) {
    return fail(EINVAL);
}
ssize_t FakeV4l2::write(int, const void*, std::size_t) {
    return fail(EINVAL);
}

std::filesystem::path testFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name = std::string(info ? info->test_suite_name() : "test") + "." +
                             (info ? info->name() : "none") + "." + std::to_string(::getpid());
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

std::vector<std::uint8_t> yuyvBytes(int width, int height, std::uint8_t luma) {
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(width) * height * 2, 0x80);
    for (std::size_t i = 0; i < bytes.size(); i += 2)
        bytes[i] = luma;
    return bytes;
}

std::vector<std::uint8_t> jpegBytes(int width, int height, int quality) {
    cv::Mat image(height, width, CV_8UC3, cv::Scalar(128, 128, 128));
    cv::circle(image, {width / 2, height / 2}, height / 6, cv::Scalar(0, 0, 255), cv::FILLED);
    std::vector<std::uint8_t> jpeg;
    cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality});
    return jpeg;
}

} // namespace rangefinder::drivers::testing
