// SPDX-License-Identifier: Apache-2.0
// LibcameraCamera: requests on a libcamera camera, copied into Frames; API common to 0.0.3 and
// later.
#include "drivers/camera/libcamera_camera.h"

#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <span>

#include <libcamera/libcamera.h>
#include <sys/mman.h>

#include "base/core/errno_text.h"
#include "base/log/log.h"
#include "drivers/camera/mjpeg_decoder.h"
#include "drivers/camera/reopener.h"

namespace rangefinder::drivers {
namespace {

namespace lc = libcamera;

std::shared_ptr<spdlog::logger> logger() {
    return log::get(log::Category::Camera);
}

FrameError error(FrameErrorKind kind, std::string message) {
    return FrameError{kind, std::move(message)};
}

// libcamera allows one CameraManager per process: every camera and the lister share it.
tl::expected<std::shared_ptr<lc::CameraManager>, std::string> sharedManager() {
    static std::mutex mutex;
    static std::weak_ptr<lc::CameraManager> current;
    std::lock_guard lock(mutex);
    if (auto manager = current.lock())
        return manager;
    // libcamera's INFO lines would flood the journal; read when its logger first starts.
    // NOLINTNEXTLINE(concurrency-mt-unsafe): set once, under the mutex, before libcamera starts
    ::setenv("LIBCAMERA_LOG_LEVELS", "*:ERROR", 0);
    auto manager = std::make_shared<lc::CameraManager>();
    if (const int r = manager->start(); r < 0)
        return tl::unexpected(std::string("libcamera: CameraManager::start: ") +
                              core::errnoText(-r));
    current = manager;
    return manager;
}

std::string modelOf(const lc::Camera& camera) {
    const auto model = camera.properties().get(lc::properties::Model);
    return model ? *model : std::string();
}

// One mmap'd dmabuf of a FrameBuffer, unmapped by scope.
class Mapping {
public:
    Mapping(void* addr, std::size_t length) : addr_(addr), length_(length) {}
    Mapping(Mapping&& o) noexcept : addr_(std::exchange(o.addr_, MAP_FAILED)), length_(o.length_) {}
    Mapping(const Mapping&) = delete;
    Mapping& operator=(const Mapping&) = delete;
    Mapping& operator=(Mapping&&) = delete;
    ~Mapping() {
        if (addr_ != MAP_FAILED)
            ::munmap(addr_, length_);
    }
    const std::uint8_t* data() const { return static_cast<const std::uint8_t*>(addr_); }
    std::size_t size() const { return length_; }

private:
    void* addr_;
    std::size_t length_;
};

class LibcameraCamera final : public FrameSource {
public:
    explicit LibcameraCamera(LibcameraSettings settings)
        : settings_(std::move(settings)), reopen_(settings_.retryInterval) {}
    ~LibcameraCamera() override { teardown(); }
    LibcameraCamera(const LibcameraCamera&) = delete;
    LibcameraCamera& operator=(const LibcameraCamera&) = delete;

    std::string name() const override {
        return "libcamera:" + (settings_.camera.empty() ? std::string("first") : settings_.camera);
    }
    tl::expected<void, FrameError> open() override;
    void close() override {
        teardown();
        reopen_.closed();
    }
    tl::expected<Frame, FrameError> next(std::chrono::milliseconds timeout) override;
    bool streaming() const override { return reopen_.streaming(); }
    FrameStats stats() const override { return stats_; }

private:
    tl::expected<void, FrameError> start();
    void teardown();
    FrameError lose(std::string message);
    void requestComplete(lc::Request* request);
    void disconnected();
    tl::expected<Frame, std::string> copyOut(const lc::FrameBuffer& buffer);

    LibcameraSettings settings_;
    Reopener reopen_;
    std::optional<std::uint32_t> lastSequence_;
    FrameStats stats_;

    std::shared_ptr<lc::CameraManager> manager_;
    std::shared_ptr<lc::Camera> camera_;
    bool acquired_ = false;
    bool started_ = false;
    std::unique_ptr<lc::CameraConfiguration> config_;
    lc::Stream* stream_ = nullptr;
    std::unique_ptr<lc::FrameBufferAllocator> allocator_;
    std::map<const lc::FrameBuffer*, std::vector<const Mapping*>> planes_;
    std::deque<Mapping> mappings_; // a deque: planes_ points into it as it grows
    std::vector<std::unique_ptr<lc::Request>> requests_;
    core::PixelFormat format_ = core::PixelFormat::Bgr;
    bool mjpeg_ = false;
    unsigned stride_ = 0;
    MjpegDecoder decoder_;

    // Filled by libcamera's thread.
    std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<lc::Request*> completed_;
    bool gone_ = false;
};

tl::expected<void, FrameError> LibcameraCamera::open() {
    teardown();
    lastSequence_.reset();
    auto started = start();
    if (!started) {
        teardown();
        reopen_.lost(started.error().message);
        return started;
    }
    if (reopen_.opened()) {
        ++stats_.reopens;
        logger()->warn("{}: camera back after a loss", name());
    }
    return {};
}

tl::expected<void, FrameError> LibcameraCamera::start() {
    auto manager = sharedManager();
    if (!manager)
        return tl::unexpected(error(FrameErrorKind::Failed, manager.error()));
    manager_ = *manager;
    const auto cameras = manager_->cameras();
    if (settings_.camera.empty())
        camera_ = cameras.empty() ? nullptr : cameras.front();
    else
        camera_ = manager_->get(settings_.camera);
    if (!camera_) {
        std::string ids;
        for (const auto& c : cameras)
            ids += (ids.empty() ? "" : ", ") + c->id();
        return tl::unexpected(
            error(FrameErrorKind::Lost, name() + ": no such libcamera camera (it sees: " +
                                            (ids.empty() ? std::string("none") : ids) + ")"));
    }
    if (const int r = camera_->acquire(); r < 0)
        return tl::unexpected(
            error(FrameErrorKind::Failed, name() + ": acquire: " + core::errnoText(-r) +
                                              " (another program is using the camera?)"));
    acquired_ = true;

    const std::vector<lc::StreamRole> roles{lc::StreamRole::Viewfinder};
    config_ = camera_->generateConfiguration(roles);
    if (!config_ || config_->size() != 1)
        return tl::unexpected(
            error(FrameErrorKind::Failed, name() + ": no viewfinder configuration"));
    lc::StreamConfiguration& sc = config_->at(0);
    sc.pixelFormat = lc::formats::RGB888; // B, G, R in memory: OpenCV's BGR
    sc.size =
        lc::Size(static_cast<unsigned>(settings_.width), static_cast<unsigned>(settings_.height));
    sc.bufferCount = std::max(4U, settings_.buffers);
    if (config_->validate() == lc::CameraConfiguration::Invalid)
        return tl::unexpected(
            error(FrameErrorKind::Failed, name() + ": the pipeline refused the configuration"));
    if (sc.size.width != static_cast<unsigned>(settings_.width) ||
        sc.size.height != static_cast<unsigned>(settings_.height))
        return tl::unexpected(error(FrameErrorKind::Failed,
                                    name() + ": asked for " + std::to_string(settings_.width) +
                                        "x" + std::to_string(settings_.height) +
                                        ", the pipeline gives " + sc.size.toString()));
    mjpeg_ = sc.pixelFormat == lc::formats::MJPEG;
    if (sc.pixelFormat == lc::formats::RGB888 || mjpeg_)
        format_ = core::PixelFormat::Bgr;
    else if (sc.pixelFormat == lc::formats::YUYV)
        format_ = core::PixelFormat::Yuyv;
    else
        return tl::unexpected(error(FrameErrorKind::Failed, name() + ": the pipeline offers " +
                                                                sc.pixelFormat.toString() +
                                                                ", not RGB888, YUYV or MJPEG"));
    stride_ = sc.stride;
    if (const int r = camera_->configure(config_.get()); r < 0)
        return tl::unexpected(
            error(FrameErrorKind::Failed, name() + ": configure: " + core::errnoText(-r)));
    stream_ = sc.stream();

    allocator_ = std::make_unique<lc::FrameBufferAllocator>(camera_);
    if (const int r = allocator_->allocate(stream_); r < 0)
        return tl::unexpected(
            error(FrameErrorKind::Failed, name() + ": allocate buffers: " + core::errnoText(-r)));
    for (const auto& buffer : allocator_->buffers(stream_)) {
        // Planes may share one dmabuf: map each fd once, as far as its last plane reaches.
        std::map<int, std::size_t> extent;
        for (const auto& plane : buffer->planes())
            extent[plane.fd.get()] = std::max<std::size_t>(
                extent[plane.fd.get()], std::size_t{plane.offset} + plane.length);
        std::map<int, const Mapping*> byFd;
        for (const auto& [fd, length] : extent) {
            void* addr = ::mmap(nullptr, length, PROT_READ, MAP_SHARED, fd, 0);
            if (addr == MAP_FAILED)
                return tl::unexpected(
                    error(FrameErrorKind::Failed, name() + ": mmap: " + core::errnoText(errno)));
            mappings_.emplace_back(addr, length);
        }
        std::size_t i = mappings_.size() - extent.size();
        for (const auto& entry : extent)
            byFd[entry.first] = &mappings_[i++];
        for (const auto& plane : buffer->planes())
            planes_[buffer.get()].push_back(byFd[plane.fd.get()]);

        auto request = camera_->createRequest(requests_.size());
        if (!request || request->addBuffer(stream_, buffer.get()) < 0)
            return tl::unexpected(error(FrameErrorKind::Failed, name() + ": cannot make requests"));
        requests_.push_back(std::move(request));
    }

    lc::ControlList controls(lc::controls::controls);
    const lc::ControlInfoMap& supported = camera_->controls();
    auto has = [&](const lc::ControlId& id) { return supported.find(id.id()) != supported.end(); };
    if (settings_.fps > 0 && has(lc::controls::FrameDurationLimits)) {
        const auto us = static_cast<std::int64_t>(1e6 / settings_.fps);
        controls.set(lc::controls::FrameDurationLimits, lc::Span<const std::int64_t, 2>({us, us}));
    }
    if (settings_.exposureUs) {
        if (has(lc::controls::AeEnable) && has(lc::controls::ExposureTime)) {
            controls.set(lc::controls::AeEnable, false);
            controls.set(lc::controls::ExposureTime, *settings_.exposureUs);
        } else {
            logger()->warn("{}: the pipeline has no manual exposure control", name());
        }
    }
    if (settings_.colourTemperature) {
        if (has(lc::controls::AwbEnable) && has(lc::controls::ColourTemperature)) {
            controls.set(lc::controls::AwbEnable, false);
            controls.set(lc::controls::ColourTemperature, *settings_.colourTemperature);
        } else {
            logger()->warn("{}: the pipeline has no colour temperature control", name());
        }
    }

    camera_->requestCompleted.connect(this, &LibcameraCamera::requestComplete);
    camera_->disconnected.connect(this, &LibcameraCamera::disconnected);
    if (const int r = camera_->start(&controls); r < 0)
        return tl::unexpected(
            error(FrameErrorKind::Failed, name() + ": start: " + core::errnoText(-r)));
    started_ = true;
    for (auto& request : requests_)
        if (const int r = camera_->queueRequest(request.get()); r < 0)
            return tl::unexpected(
                error(FrameErrorKind::Failed, name() + ": queueRequest: " + core::errnoText(-r)));
    logger()->info("{}: streaming {} {}x{} from {} ({})", name(), sc.pixelFormat.toString(),
                   sc.size.width, sc.size.height, camera_->id(), modelOf(*camera_));
    return {};
}

void LibcameraCamera::teardown() {
    if (camera_) {
        if (started_)
            camera_->stop(); // completes (cancels) every queued request before it returns
        started_ = false;
        camera_->requestCompleted.disconnect(this);
        camera_->disconnected.disconnect(this);
    }
    {
        std::lock_guard lock(mutex_);
        completed_.clear();
        gone_ = false;
    }
    requests_.clear();
    planes_.clear();
    mappings_.clear();
    if (allocator_ && stream_)
        allocator_->free(stream_);
    allocator_.reset();
    stream_ = nullptr;
    config_.reset();
    if (camera_ && acquired_)
        camera_->release();
    acquired_ = false;
    camera_.reset();
    manager_.reset();
}

FrameError LibcameraCamera::lose(std::string message) {
    teardown();
    reopen_.lost(message);
    logger()->warn("{}: camera lost: {}", name(), message);
    return error(FrameErrorKind::Lost, std::move(message));
}

void LibcameraCamera::requestComplete(lc::Request* request) {
    std::lock_guard lock(mutex_);
    if (request->status() == lc::Request::RequestCancelled)
        return;
    completed_.push_back(request);
    ready_.notify_one();
}

void LibcameraCamera::disconnected() {
    std::lock_guard lock(mutex_);
    gone_ = true;
    ready_.notify_one();
}

tl::expected<Frame, std::string> LibcameraCamera::copyOut(const lc::FrameBuffer& buffer) {
    const lc::FrameMetadata& meta = buffer.metadata();
    if (meta.status != lc::FrameMetadata::FrameSuccess)
        return tl::unexpected(std::string("the pipeline flagged the frame as failed"));
    const auto& plane = buffer.planes().front();
    const Mapping& mapping = *planes_.at(&buffer).front();
    const std::size_t used = meta.planes().empty() ? plane.length : meta.planes()[0].bytesused;
    if (std::size_t{plane.offset} + used > mapping.size())
        return tl::unexpected(std::string("plane outside its mapping"));
    const std::uint8_t* data = mapping.data() + plane.offset;
    Frame frame;
    frame.format = format_;
    if (mjpeg_) {
        auto bgr = decoder_.decode(std::span(data, used), settings_.width, settings_.height);
        if (!bgr)
            return tl::unexpected(bgr.error());
        frame.image = std::move(*bgr);
    } else {
        const int type = format_ == core::PixelFormat::Yuyv ? CV_8UC2 : CV_8UC3;
        const std::size_t row = static_cast<std::size_t>(settings_.width) *
                                (format_ == core::PixelFormat::Yuyv ? 2 : 3);
        const std::size_t stride = stride_ ? stride_ : row;
        if (used < stride * (settings_.height - 1) + row)
            return tl::unexpected("short buffer: " + std::to_string(used) + " bytes");
        frame.image.create(settings_.height, settings_.width, type);
        for (int y = 0; y < settings_.height; ++y)
            std::memcpy(frame.image.ptr(y), data + y * stride, row);
    }
    frame.time = std::chrono::nanoseconds(meta.timestamp);
    frame.sequence = meta.sequence;
    return frame;
}

tl::expected<Frame, FrameError> LibcameraCamera::next(std::chrono::milliseconds timeout) {
    const auto deadline = core::monotonicNow() + timeout;
    if (auto e = reopen_.ready(deadline, name(), [this] { return open(); }))
        return tl::unexpected(*e);
    for (;;) {
        lc::Request* request = nullptr;
        {
            std::unique_lock lock(mutex_);
            ready_.wait_for(lock, deadline - core::monotonicNow(),
                            [&] { return gone_ || !completed_.empty(); });
            if (gone_) {
                lock.unlock();
                return tl::unexpected(lose(name() + ": camera disconnected"));
            }
            if (completed_.empty())
                return tl::unexpected(
                    error(FrameErrorKind::Timeout, name() + ": no frame within the timeout"));
            request = completed_.front();
            completed_.pop_front();
        }
        const lc::FrameBuffer& buffer = *request->buffers().begin()->second;
        auto frame = copyOut(buffer);
        const std::uint32_t sequence = buffer.metadata().sequence;
        request->reuse(lc::Request::ReuseBuffers);
        if (const int r = camera_->queueRequest(request); r < 0)
            return tl::unexpected(lose(name() + ": queueRequest: " + core::errnoText(-r)));
        if (lastSequence_ && sequence > *lastSequence_ + 1)
            stats_.dropped += sequence - *lastSequence_ - 1;
        lastSequence_ = sequence;
        if (!frame) {
            ++stats_.corrupt;
            logger()->debug("{}: frame {} dropped: {}", name(), sequence, frame.error());
            continue;
        }
        ++stats_.frames;
        return std::move(*frame);
    }
}

} // namespace

bool libcameraAvailable() {
    return true;
}

std::string libcameraVersion() {
    return std::to_string(LIBCAMERA_VERSION_MAJOR) + "." + std::to_string(LIBCAMERA_VERSION_MINOR) +
           "." + std::to_string(LIBCAMERA_VERSION_PATCH);
}

tl::expected<std::unique_ptr<FrameSource>, std::string>
makeLibcameraCamera(const LibcameraSettings& settings) {
    return std::make_unique<LibcameraCamera>(settings);
}

tl::expected<std::vector<LibcameraInfo>, std::string> listLibcameraCameras() {
    auto manager = sharedManager();
    if (!manager)
        return tl::unexpected(manager.error());
    std::vector<LibcameraInfo> out;
    for (const auto& camera : (*manager)->cameras())
        out.push_back({camera->id(), modelOf(*camera)});
    return out;
}

} // namespace rangefinder::drivers
