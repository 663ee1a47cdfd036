// SPDX-License-Identifier: Apache-2.0
// V4L2 capture: open by stable name, negotiate, mmap-stream, dequeue, decode, recover from unplug.
#include "drivers/camera/v4l2_camera.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <span>

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/mman.h>
#include <time.h>

#include "base/log/log.h"
#include "drivers/camera/mjpeg_decoder.h"
#include "drivers/camera/v4l2_device.h"
#include "drivers/sys/unique_fd.h"

namespace rangefinder::drivers {
namespace {

std::shared_ptr<spdlog::logger> logger() {
    return log::get(log::Category::Camera);
}

// errno values that mean the device has gone (unplugged, driver unloaded, stream dead).
bool isGone(int err) {
    return err == ENODEV || err == ENXIO || err == EIO || err == EPIPE;
}

FrameError error(FrameErrorKind kind, std::string message) {
    return FrameError{kind, std::move(message)};
}

FrameError fromSys(const SysError& e) {
    return error(isGone(e.err) ? FrameErrorKind::Lost : FrameErrorKind::Failed, e.message);
}

std::uint32_t fourccOf(CaptureFormat f) {
    return f == CaptureFormat::Mjpeg ? V4L2_PIX_FMT_MJPEG : V4L2_PIX_FMT_YUYV;
}

std::string describe(CaptureFormat format, int width, int height, double fps) {
    std::string s =
        std::string(toString(format)) + " " + std::to_string(width) + "x" + std::to_string(height);
    if (fps > 0) {
        char rate[32];
        std::snprintf(rate, sizeof rate, " at %g fps", fps);
        s += rate;
    }
    return s;
}

// One mmap'd driver buffer, unmapped by scope.
class MappedBuffer {
public:
    MappedBuffer(Sys& sys, void* addr, std::size_t length)
        : sys_(&sys), addr_(addr), length_(length) {}
    MappedBuffer(MappedBuffer&& o) noexcept
        : sys_(o.sys_), addr_(std::exchange(o.addr_, nullptr)), length_(o.length_) {}
    MappedBuffer& operator=(MappedBuffer&&) = delete;
    MappedBuffer(const MappedBuffer&) = delete;
    ~MappedBuffer() {
        if (addr_)
            sys_->munmap(addr_, length_);
    }
    const std::uint8_t* data() const { return static_cast<const std::uint8_t*>(addr_); }
    std::size_t size() const { return length_; }

private:
    Sys* sys_;
    void* addr_;
    std::size_t length_;
};

struct Attempt {
    CaptureFormat format;
    double fps;
};

std::vector<Attempt> attempts(const V4l2Settings& s) {
    std::vector<Attempt> list{{s.format, s.fps}};
    auto add = [&](Attempt a) {
        for (const Attempt& b : list)
            if (b.format == a.format && b.fps == a.fps)
                return;
        list.push_back(a);
    };
    if (s.fallbackToMjpeg)
        add({CaptureFormat::Mjpeg, s.fps});
    for (const double fps : s.fallbackFps) {
        if (!(fps > 0) || (s.fps > 0 && fps >= s.fps))
            continue;
        add({s.format, fps});
        if (s.fallbackToMjpeg)
            add({CaptureFormat::Mjpeg, fps});
    }
    return list;
}

v4l2_buffer mmapBuffer(std::uint32_t index) {
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = index;
    return buf;
}

} // namespace

std::string_view toString(CaptureFormat format) {
    return format == CaptureFormat::Mjpeg ? "MJPEG" : "YUYV";
}

// An open node with its buffers. Teardown order: STREAMOFF, munmap, REQBUFS 0, close.
struct V4l2Camera::Session {
    Session(Sys& s, std::string n) : sys(s), node(std::move(n)) {}
    Session(const Session&) = delete;
    ~Session() {
        stopStreaming();
        releaseBuffers();
    }

    tl::expected<void, SysError> ioctl(unsigned long request, void* arg, std::string_view name) {
        return v4l2Ioctl(sys, fd.get(), request, arg, name, node);
    }
    void stopStreaming() {
        if (!streaming)
            return;
        int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        (void)ioctl(VIDIOC_STREAMOFF, &type, "VIDIOC_STREAMOFF"); // fails once unplugged
        streaming = false;
    }
    void releaseBuffers() {
        buffers.clear();
        if (!requested)
            return;
        v4l2_requestbuffers req{};
        req.count = 0;
        req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        req.memory = V4L2_MEMORY_MMAP;
        (void)ioctl(VIDIOC_REQBUFS, &req, "VIDIOC_REQBUFS 0");
        requested = false;
    }
    // S_FMT; the driver may answer with another format or size.
    tl::expected<void, FrameError> negotiate(const V4l2Settings& settings, CaptureFormat wanted,
                                             bool fallback);
    // VIDIOC_S_PARM; a driver without rate control (or that picks another rate) is no error.
    void setRate(double fps);
    // REQBUFS, QUERYBUF + mmap, QBUF each, STREAMON.
    tl::expected<void, SysError> startStreaming(unsigned count);

    Sys& sys;
    std::string node;
    UniqueFd fd;
    std::vector<MappedBuffer> buffers;
    bool requested = false;
    bool streaming = false;
    StreamInfo info;
    MjpegDecoder decoder;
};

tl::expected<void, FrameError> V4l2Camera::Session::negotiate(const V4l2Settings& settings,
                                                              CaptureFormat wanted, bool fallback) {
    Session& s = *this;
    v4l2_format fmt{};
    fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    fmt.fmt.pix.width = static_cast<std::uint32_t>(settings.width);
    fmt.fmt.pix.height = static_cast<std::uint32_t>(settings.height);
    fmt.fmt.pix.pixelformat = fourccOf(wanted);
    fmt.fmt.pix.field = V4L2_FIELD_NONE;
    if (auto r = s.ioctl(VIDIOC_S_FMT, &fmt, "VIDIOC_S_FMT"); !r)
        return tl::unexpected(fromSys(r.error()));
    const v4l2_pix_format& pix = fmt.fmt.pix;
    auto offered = [&] {
        std::string list;
        for (const v4l2_fmtdesc& d : enumFormats(s.sys, s.fd.get()))
            list += (list.empty() ? "" : ", ") + fourccName(d.pixelformat);
        return list.empty() ? std::string("none listed") : list;
    };
    CaptureFormat got;
    if (pix.pixelformat == V4L2_PIX_FMT_YUYV)
        got = CaptureFormat::Yuyv;
    else if (pix.pixelformat == V4L2_PIX_FMT_MJPEG || pix.pixelformat == V4L2_PIX_FMT_JPEG)
        got = CaptureFormat::Mjpeg;
    else
        return tl::unexpected(
            error(FrameErrorKind::Failed,
                  s.node + ": the driver refused " + std::string(toString(wanted)) + " and set " +
                      fourccName(pix.pixelformat) +
                      ", which is neither YUYV nor MJPEG (it offers: " + offered() + ")"));
    if (got != wanted) {
        if (fallback) // a fallback to MJPEG that the driver does not have (vivid) is skipped
            return tl::unexpected(error(FrameErrorKind::Failed, s.node + ": the driver has no " +
                                                                    std::string(toString(wanted)) +
                                                                    " (it offers: " + offered() +
                                                                    ")"));
        logger()->warn("{}: the driver refused {} and set {}; using that", s.node, toString(wanted),
                       fourccName(pix.pixelformat));
    }
    if (static_cast<int>(pix.width) != settings.width ||
        static_cast<int>(pix.height) != settings.height)
        return tl::unexpected(error(
            FrameErrorKind::Failed,
            s.node + ": asked for " + std::to_string(settings.width) + "x" +
                std::to_string(settings.height) + ", the driver set " + std::to_string(pix.width) +
                "x" + std::to_string(pix.height) + " (" + fourccName(pix.pixelformat) + ")"));
    s.info.format = got;
    s.info.fourcc = pix.pixelformat;
    s.info.width = static_cast<int>(pix.width);
    s.info.height = static_cast<int>(pix.height);
    s.info.bytesPerLine = pix.bytesperline;
    if (got == CaptureFormat::Yuyv && s.info.bytesPerLine < pix.width * 2)
        s.info.bytesPerLine = pix.width * 2;
    s.info.sizeImage = pix.sizeimage;
    return {};
}

void V4l2Camera::Session::setRate(double fps) {
    Session& s = *this;
    s.info.fps = 0;
    v4l2_streamparm parm{};
    parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (auto r = s.ioctl(VIDIOC_G_PARM, &parm, "VIDIOC_G_PARM"); !r) {
        logger()->info("{}: no frame rate control ({})", s.node, r.error().message);
        return;
    }
    if (fps > 0 && (parm.parm.capture.capability & V4L2_CAP_TIMEPERFRAME)) {
        v4l2_streamparm want{};
        want.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        const double whole = std::round(fps);
        if (std::abs(fps - whole) < 1e-9) {
            want.parm.capture.timeperframe = {1, static_cast<std::uint32_t>(whole)};
        } else {
            want.parm.capture.timeperframe = {1000, static_cast<std::uint32_t>(fps * 1000)};
        }
        if (auto r = s.ioctl(VIDIOC_S_PARM, &want, "VIDIOC_S_PARM"); !r)
            logger()->warn("{}", r.error().message);
        else
            parm = want;
    } else if (fps > 0) {
        logger()->info("{}: the driver cannot set the frame rate", s.node);
    }
    const v4l2_fract& t = parm.parm.capture.timeperframe;
    if (t.numerator > 0 && t.denominator > 0)
        s.info.fps = static_cast<double>(t.denominator) / t.numerator;
    if (fps > 0 && s.info.fps > 0 && std::abs(s.info.fps - fps) > 0.01 * fps)
        logger()->warn("{}: asked for {} fps, the driver set {:.3g}", s.node, fps, s.info.fps);
}

tl::expected<void, SysError> V4l2Camera::Session::startStreaming(unsigned count) {
    Session& s = *this;
    v4l2_requestbuffers req{};
    req.count = count;
    req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    req.memory = V4L2_MEMORY_MMAP;
    if (auto r = s.ioctl(VIDIOC_REQBUFS, &req, "VIDIOC_REQBUFS"); !r)
        return r;
    s.requested = true;
    if (req.count < 2)
        return tl::unexpected(SysError{ENOMEM, s.node + ": VIDIOC_REQBUFS: the driver gave " +
                                                   std::to_string(req.count) + " buffers"});
    if (req.count < count)
        logger()->warn("{}: asked for {} buffers, the driver gave {}", s.node, count, req.count);
    for (std::uint32_t i = 0; i < req.count; ++i) {
        v4l2_buffer buf = mmapBuffer(i);
        if (auto r = s.ioctl(VIDIOC_QUERYBUF, &buf, "VIDIOC_QUERYBUF"); !r)
            return r;
        void* addr = s.sys.mmap(nullptr, buf.length, PROT_READ | PROT_WRITE, MAP_SHARED, s.fd.get(),
                                static_cast<off_t>(buf.m.offset));
        if (addr == MAP_FAILED) {
            const int err = errno;
            return tl::unexpected(SysError{err, sysMessage(s.node, "mmap", err)});
        }
        s.buffers.emplace_back(s.sys, addr, buf.length);
    }
    for (std::uint32_t i = 0; i < req.count; ++i) {
        v4l2_buffer buf = mmapBuffer(i);
        if (auto r = s.ioctl(VIDIOC_QBUF, &buf, "VIDIOC_QBUF"); !r)
            return r;
    }
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (auto r = s.ioctl(VIDIOC_STREAMON, &type, "VIDIOC_STREAMON"); !r)
        return r;
    s.streaming = true;
    s.info.buffers = req.count;
    return {};
}

V4l2Camera::V4l2Camera(V4l2Settings settings, Sys& sys)
    : settings_(std::move(settings)), sys_(sys), reopen_(settings_.retryInterval) {}

V4l2Camera::~V4l2Camera() = default;

std::optional<StreamInfo> V4l2Camera::stream() const {
    if (!reopen_.streaming() || !session_)
        return std::nullopt;
    return session_->info;
}

tl::expected<void, FrameError> V4l2Camera::open() {
    session_.reset();
    lastSequence_.reset();
    auto session = openSession();
    if (!session) {
        reopen_.lost(session.error().message);
        return tl::unexpected(session.error());
    }
    session_ = std::move(*session);
    const StreamInfo& info = session_->info;
    logger()->info("{}: streaming {} from {} ({}, {}) with {} buffers", settings_.device,
                   describe(info.format, info.width, info.height, info.fps), info.node, info.card,
                   info.bus, info.buffers);
    if (reopen_.opened()) {
        ++stats_.reopens;
        logger()->warn("{}: camera back after a loss", settings_.device);
    }
    return {};
}

void V4l2Camera::close() {
    session_.reset();
    reopen_.closed();
}

FrameError V4l2Camera::lose(FrameError e) {
    session_.reset(); // every fd and mapping goes now, so the driver can be unloaded
    reopen_.lost(e.message);
    logger()->warn("{}: camera lost: {}", settings_.device, e.message);
    e.kind = FrameErrorKind::Lost;
    return e;
}

namespace {

std::vector<ControlRequest> controlRequests(const V4l2Settings& s) {
    std::vector<ControlRequest> list;
    if (s.exposure) {
        list.push_back(
            {"auto_exposure", V4L2_CID_EXPOSURE_AUTO, std::to_string(V4L2_EXPOSURE_MANUAL)});
        list.push_back(
            {"exposure_time_absolute", V4L2_CID_EXPOSURE_ABSOLUTE, std::to_string(*s.exposure)});
    }
    if (s.whiteBalance) {
        list.push_back({"white_balance_automatic", V4L2_CID_AUTO_WHITE_BALANCE, "0"});
        list.push_back({"white_balance_temperature", V4L2_CID_WHITE_BALANCE_TEMPERATURE,
                        std::to_string(*s.whiteBalance)});
    }
    list.insert(list.end(), s.controls.begin(), s.controls.end());
    return list;
}

} // namespace

tl::expected<std::unique_ptr<V4l2Camera::Session>, FrameError> V4l2Camera::openSession() {
    auto node = resolveDevice(settings_.device, settings_.paths);
    if (!node)
        return tl::unexpected(error(FrameErrorKind::Lost, node.error()));
    auto s = std::make_unique<Session>(sys_, *node);
    s->info.node = *node;
    const int fd = sys_.open(node->c_str(), O_RDWR | O_NONBLOCK);
    if (fd < 0) {
        const int err = errno;
        const bool absent = err == ENOENT || err == ENODEV || err == ENXIO;
        return tl::unexpected(error(absent ? FrameErrorKind::Lost : FrameErrorKind::Failed,
                                    sysMessage(*node, "open", err)));
    }
    s->fd = UniqueFd(sys_, fd);

    v4l2_capability cap{};
    if (auto r = s->ioctl(VIDIOC_QUERYCAP, &cap, "VIDIOC_QUERYCAP"); !r) {
        FrameError e = fromSys(r.error());
        if (r.error().err == ENOTTY)
            e.message += " (not a V4L2 device)";
        return tl::unexpected(e);
    }
    s->info.driver = driverString(cap.driver);
    s->info.card = driverString(cap.card);
    s->info.bus = driverString(cap.bus_info);
    const std::uint32_t caps = nodeCaps(cap);
    if (!(caps & V4L2_CAP_VIDEO_CAPTURE))
        return tl::unexpected(error(
            FrameErrorKind::Failed,
            *node + ": " + s->info.card + " (" + s->info.driver + ") is not a video capture node" +
                ((caps & V4L2_CAP_VIDEO_CAPTURE_MPLANE) ? " (multi-planar capture is not supported)"
                 : (caps & V4L2_CAP_META_CAPTURE)       ? " (it is a metadata node)"
                                                        : "")));
    if (!(caps & V4L2_CAP_STREAMING))
        return tl::unexpected(error(FrameErrorKind::Failed,
                                    *node + ": " + s->info.card + " cannot stream (no mmap I/O)"));

    if (settings_.input) {
        int input = static_cast<int>(*settings_.input);
        if (auto r = s->ioctl(VIDIOC_S_INPUT, &input, "VIDIOC_S_INPUT"); !r)
            return tl::unexpected(fromSys(r.error()));
    }

    const unsigned count = std::max(4U, settings_.buffers);
    const std::vector<Attempt> tries = attempts(settings_);
    std::string noBandwidth; // the attempts STREAMON refused with ENOSPC
    bool started = false;
    for (std::size_t i = 0; i < tries.size() && !started; ++i) {
        const Attempt& a = tries[i];
        const bool fallback = i > 0;
        if (fallback && noBandwidth.empty())
            break; // fallbacks are only for ENOSPC
        s->stopStreaming();
        s->releaseBuffers();
        if (auto r = s->negotiate(settings_, a.format, fallback); !r) {
            if (!fallback)
                return tl::unexpected(r.error());
            logger()->info("{}: skipping fallback {}: {}", *node,
                           describe(a.format, settings_.width, settings_.height, a.fps),
                           r.error().message);
            continue;
        }
        s->setRate(a.fps);
        auto r = s->startStreaming(count);
        if (r) {
            started = true;
            break;
        }
        if (r.error().err != ENOSPC)
            return tl::unexpected(fromSys(r.error()));
        const std::string what =
            describe(s->info.format, s->info.width, s->info.height, s->info.fps);
        noBandwidth += (noBandwidth.empty() ? "" : ", ") + what;
        const bool more = i + 1 < tries.size();
        logger()->warn("{}: VIDIOC_STREAMON: No space left on device: not enough USB bandwidth "
                       "for {} (two cameras on one USB 2.0 bus?){}",
                       *node, what, more ? "; trying the next fallback" : "");
    }
    if (!started)
        return tl::unexpected(error(
            FrameErrorKind::Failed,
            *node + ": VIDIOC_STREAMON: No space left on device: not enough USB bandwidth for " +
                noBandwidth +
                ". Put the cameras on different USB buses, or allow MJPEG or a lower rate."));

    // After STREAMON: some UVC cameras reset exposure when streaming starts.
    s->info.controls = applyControls(sys_, s->fd.get(), *node, controlRequests(settings_));
    for (const ControlResult& c : s->info.controls) {
        if (c.value)
            logger()->info("{}: {} = {}", *node, c.name, *c.value);
        else
            logger()->warn("{}: could not set {}: {}", *node, c.name, c.error);
    }
    return s;
}

tl::expected<Frame, FrameError> V4l2Camera::next(std::chrono::milliseconds timeout) {
    const auto deadline = core::monotonicNow() + timeout;
    if (auto e = reopen_.ready(deadline, settings_.device, [this] { return open(); }))
        return tl::unexpected(*e);
    return dequeue(deadline);
}

tl::expected<Frame, FrameError> V4l2Camera::dequeue(core::Time deadline) {
    Session& s = *session_;
    for (;;) {
        const auto left =
            std::chrono::ceil<std::chrono::milliseconds>(deadline - core::monotonicNow());
        pollfd pfd{s.fd.get(), POLLIN, 0};
        const int n = sys_.poll(&pfd, 1, static_cast<int>(std::max<std::int64_t>(0, left.count())));
        if (n < 0) {
            const int err = errno;
            if (err == EINTR && core::monotonicNow() < deadline)
                continue;
            if (err == EINTR)
                break;
            return tl::unexpected(
                lose(error(FrameErrorKind::Failed, sysMessage(s.node, "poll", err))));
        }
        if (n == 0)
            break;
        if (pfd.revents & (POLLERR | POLLHUP | POLLNVAL)) {
            // Unplugged, the driver unloaded, or a fatal streaming error: all need a reopen.
            return tl::unexpected(
                lose(error(FrameErrorKind::Lost,
                           s.node + ": poll: " + ((pfd.revents & POLLHUP) ? "POLLHUP" : "POLLERR") +
                               " (device gone or streaming stopped)")));
        }
        v4l2_buffer buf = mmapBuffer(0);
        if (auto r = s.ioctl(VIDIOC_DQBUF, &buf, "VIDIOC_DQBUF"); !r) {
            if (r.error().err == EAGAIN) {
                if (core::monotonicNow() < deadline)
                    continue; // woken without a buffer; wait again
                break;
            }
            return tl::unexpected(lose(fromSys(r.error())));
        }
        if (buf.index >= s.buffers.size())
            return tl::unexpected(lose(
                error(FrameErrorKind::Failed, s.node + ": VIDIOC_DQBUF: buffer index " +
                                                  std::to_string(buf.index) + " out of range")));

        if (lastSequence_ && buf.sequence > *lastSequence_ + 1)
            stats_.dropped += buf.sequence - *lastSequence_ - 1;
        lastSequence_ = buf.sequence;

        Frame frame;
        frame.sequence = buf.sequence;
        if ((buf.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC) {
            frame.time = std::chrono::seconds(buf.timestamp.tv_sec) +
                         std::chrono::microseconds(buf.timestamp.tv_usec);
        } else {
            if (s.info.monotonicTimestamps)
                logger()->warn("{}: the driver's timestamps are not monotonic; stamping frames "
                               "at dequeue",
                               s.node);
            s.info.monotonicTimestamps = false;
            frame.time = core::monotonicNow();
        }

        const MappedBuffer& mapped = s.buffers[buf.index];
        const std::size_t used = std::min<std::size_t>(buf.bytesused, mapped.size());
        std::string corrupt;
        if (buf.flags & V4L2_BUF_FLAG_ERROR) {
            corrupt = "the driver flagged the buffer as corrupt";
        } else if (s.info.format == CaptureFormat::Mjpeg) {
            auto bgr =
                s.decoder.decode(std::span(mapped.data(), used), s.info.width, s.info.height);
            if (bgr) {
                frame.image = std::move(*bgr);
                frame.format = core::PixelFormat::Bgr;
            } else {
                corrupt = bgr.error();
            }
        } else {
            const std::size_t row = static_cast<std::size_t>(s.info.width) * 2;
            const std::size_t need =
                static_cast<std::size_t>(s.info.bytesPerLine) * (s.info.height - 1) + row;
            if (used < need) {
                corrupt = "short YUYV buffer: " + std::to_string(used) + " of " +
                          std::to_string(need) + " bytes";
            } else {
                // Copied out before the buffer goes back to the driver: the Frame owns it.
                frame.image.create(s.info.height, s.info.width, CV_8UC2);
                for (int y = 0; y < s.info.height; ++y)
                    std::memcpy(frame.image.ptr(y), mapped.data() + y * s.info.bytesPerLine, row);
                frame.format = core::PixelFormat::Yuyv;
            }
        }

        if (auto r = s.ioctl(VIDIOC_QBUF, &buf, "VIDIOC_QBUF"); !r)
            return tl::unexpected(lose(fromSys(r.error())));
        if (!corrupt.empty()) {
            ++stats_.corrupt;
            logger()->debug("{}: frame {} dropped: {}", s.node, buf.sequence, corrupt);
            if (core::monotonicNow() < deadline)
                continue;
            break;
        }
        ++stats_.frames;
        return frame;
    }
    return tl::unexpected(error(FrameErrorKind::Timeout, s.node + ": no frame within the timeout"));
}

} // namespace rangefinder::drivers
