// SPDX-License-Identifier: Apache-2.0
// The capture thread: both cameras stream through a StereoSource, every pair goes through the
// vision stage at once, and the results reach the event loop as appliance samples.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "app/appliance/ports.h"
#include "app/ranging/pair_meter.h"
#include "app/vision/settings.h"
#include "base/core/clock.h"
#include "base/core/side.h"
#include "drivers/camera/stereo_source.h"
#include "drivers/sys/unique_fd.h"

namespace rangefinder::daemon {

struct CameraLost {
    core::Side side;
    std::string why;
};
struct CameraBack {
    core::Side side;
};
using CameraEvent = std::variant<appliance::Sample, CameraLost, CameraBack>;

struct WorkerSettings {
    vision::VisionSettings vision;
    bool keepFrames = false; // attach BGR copies of both frames (recording)
    // A side that delivers nothing for this long, though not reported lost, counts as lost.
    std::chrono::milliseconds silentIsLost{3000};
    // Events waiting beyond this many (an event loop that stopped reading) drop the oldest.
    std::size_t maxWaiting = 256;
};

class CameraWorker final : public appliance::Cameras {
public:
    CameraWorker(std::unique_ptr<drivers::StereoSource> stereo, const ranging::DistanceModel& model,
                 WorkerSettings settings);
    ~CameraWorker() override;
    CameraWorker(const CameraWorker&) = delete;
    CameraWorker& operator=(const CameraWorker&) = delete;

    // Starts the thread (streaming begins with start()); the reason when the eventfd cannot
    // be made.
    [[nodiscard]] tl::expected<void, std::string> run();

    void start() override; // stream (asynchronous)
    void stop() override;  // stop streaming, close the cameras (asynchronous)

    // Readable when events are waiting; drain() takes them, oldest first.
    int fd() const { return eventFd_.get(); }
    std::vector<CameraEvent> drain();

    // When the thread last went round its loop; the watchdog's evidence that capture is not
    // stuck in the kernel.
    core::Time heartbeat() const { return heartbeat_.load(); }

private:
    void loop(const std::stop_token& stop);
    bool waitForWork(const std::stop_token& stop); // false: idle, nothing to capture this round
    void capture(ranging::PairMeter& meter);
    void failed(const drivers::StereoError& error);
    appliance::Sample sample(const drivers::StereoFrame& pair, ranging::PairMeter& meter) const;
    void post(CameraEvent event);
    void lose(core::Side side, const std::string& why);
    void back(core::Side side);

    std::unique_ptr<drivers::StereoSource> stereo_;
    const ranging::DistanceModel& model_;
    WorkerSettings settings_;
    drivers::UniqueFd eventFd_;
    std::atomic<core::Time> heartbeat_{};

    std::mutex mutex_;
    std::condition_variable_any wake_;
    bool wantStreaming_ = false;
    std::deque<CameraEvent> events_;

    // The thread's own state.
    bool lost_[2] = {false, false};
    core::Time lastPair_{0};
    std::jthread thread_; // last: stops before the rest goes
};

} // namespace rangefinder::daemon
