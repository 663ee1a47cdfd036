// SPDX-License-Identifier: Apache-2.0
// ReplayCamera: one column of a recorded dataset played as a camera, looping, at a frame rate.
#pragma once

#include <chrono>
#include <filesystem>
#include <vector>

#include "base/core/side.h"
#include "drivers/camera/frame_source.h"

namespace rangefinder::drivers {

struct ReplaySettings {
    std::filesystem::path dataset;      // a folder with manifest.csv (dataset.h)
    core::Side side = core::Side::Left; // which column to play
    double fps = 30;
    // Paced: next() waits for each frame's time, and a consumer that falls behind misses
    // frames (counted as dropped), as with a camera. Unpaced: every frame at once, in order,
    // with timestamps still 1/fps apart (tests, batch runs).
    bool paced = true;
};

class ReplayCamera final : public FrameSource {
public:
    explicit ReplayCamera(ReplaySettings settings);

    std::string name() const override;
    // Reads the manifest and loads every image of the column (strictly: a bad file is an
    // error naming the manifest line), so playing never stalls on the disk.
    tl::expected<void, FrameError> open() override;
    void close() override;
    // BGR frames of the dataset in manifest order, looping; time = CLOCK_MONOTONIC of the
    // frame's slot (open time + sequence / fps), sequence counting up across loops.
    tl::expected<Frame, FrameError> next(std::chrono::milliseconds timeout) override;
    bool streaming() const override { return !images_.empty(); }
    FrameStats stats() const override { return stats_; }

private:
    ReplaySettings settings_;
    std::vector<cv::Mat> images_;
    core::Time start_{};
    std::chrono::nanoseconds period_{};
    std::uint64_t sequence_ = 0;

    // When frame `sequence_` is due: signed, so "how long until" may be negative.
    core::Time frameTime() const { return start_ + static_cast<std::int64_t>(sequence_) * period_; }
    FrameStats stats_;
};

} // namespace rangefinder::drivers
