// SPDX-License-Identifier: Apache-2.0
// Playing a dataset column as a FrameSource: preloaded images, paced or not, looping.
#include "drivers/camera/replay_camera.h"

#include <cmath>
#include <thread>

#include "drivers/camera/dataset.h"
#include "drivers/camera/image_file.h"

namespace rangefinder::drivers {

ReplayCamera::ReplayCamera(ReplaySettings settings) : settings_(std::move(settings)) {}

std::string ReplayCamera::name() const {
    return settings_.dataset.string() + " (" + std::string(toString(settings_.side)) + ")";
}

tl::expected<void, FrameError> ReplayCamera::open() {
    close();
    if (!(settings_.fps > 0) || !std::isfinite(settings_.fps))
        return tl::unexpected(
            FrameError{FrameErrorKind::Failed, name() + ": the frame rate must be positive"});
    auto dataset = readManifest(settings_.dataset);
    if (!dataset)
        return tl::unexpected(FrameError{FrameErrorKind::Failed, dataset.error()});
    if (dataset->rows.empty())
        return tl::unexpected(
            FrameError{FrameErrorKind::Failed, dataset->manifest.string() + ": no frames to play"});
    std::vector<cv::Mat> images;
    for (const DatasetRow& row : dataset->rows) {
        auto image = loadImage(settings_.side == core::Side::Left ? dataset->leftPath(row)
                                                                  : dataset->rightPath(row));
        if (!image)
            return tl::unexpected(FrameError{FrameErrorKind::Failed,
                                             dataset->manifest.string() + ":" +
                                                 std::to_string(row.line) + ": " + image.error()});
        images.push_back(std::move(*image));
    }
    images_ = std::move(images);
    period_ =
        std::chrono::nanoseconds(static_cast<std::int64_t>(std::llround(1e9 / settings_.fps)));
    start_ = core::monotonicNow();
    sequence_ = 0;
    return {};
}

void ReplayCamera::close() {
    images_.clear();
}

tl::expected<Frame, FrameError> ReplayCamera::next(std::chrono::milliseconds timeout) {
    if (images_.empty())
        return tl::unexpected(
            FrameError{FrameErrorKind::Failed, name() + ": not open (call open() first)"});
    if (settings_.paced) {
        const auto now = core::monotonicNow();
        const core::Time due = frameTime();
        if (now >= due + period_) {
            // Behind by whole frames: those were "captured" while nobody was reading.
            const auto behind = static_cast<std::uint64_t>((now - due) / period_);
            sequence_ += behind;
            stats_.dropped += behind;
        } else if (due > now + timeout) {
            std::this_thread::sleep_for(timeout);
            return tl::unexpected(
                FrameError{FrameErrorKind::Timeout, name() + ": no frame within the timeout"});
        } else {
            std::this_thread::sleep_for(due - now);
        }
    }
    Frame frame;
    // A copy: the caller may write into its frame without changing the next loop's.
    frame.image = images_[sequence_ % images_.size()].clone();
    frame.format = core::PixelFormat::Bgr;
    frame.time = frameTime();
    frame.sequence = static_cast<std::uint32_t>(sequence_);
    ++sequence_;
    ++stats_.frames;
    return frame;
}

} // namespace rangefinder::drivers
