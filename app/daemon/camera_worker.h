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
#include "app/vision/settings.h"
#include "drivers/camera/stereo_source.h"

namespace rangefinder::ranging {
class DistanceModel;
}

namespace rangefinder::daemon {

struct CameraLost {
    appliance::Side side;
    std::string why;
};
struct CameraBack {
    appliance::Side side;
};
using CameraEvent = std::variant<appliance::Sample, CameraLost, CameraBack>;

struct WorkerSettings {
    vision::VisionSettings vision;
    bool keepFrames = false; // attach BGR copies of both frames (recording)
    // A side that delivers nothing for this long, though not reported lost, counts as lost.
    std::chrono::milliseconds silentIsLost{3000};
};

class CameraWorker final : public appliance::Cameras {
public:
    CameraWorker(std::unique_ptr<drivers::StereoSource> stereo, const ranging::DistanceModel& model,
                 WorkerSettings settings);
    ~CameraWorker() override;
    CameraWorker(const CameraWorker&) = delete;
    CameraWorker& operator=(const CameraWorker&) = delete;

    // Starts the thread (streaming begins with start()); false with the reason when the
    // eventfd cannot be made.
    tl::expected<void, std::string> run();

    void start() override; // stream (asynchronous)
    void stop() override;  // stop streaming, close the cameras (asynchronous)

    // Readable when events are waiting; drain() takes them.
    int fd() const { return eventFd_; }
    std::vector<CameraEvent> drain();

    // When the thread last went round its loop (steady clock, ns); the watchdog's evidence
    // that capture is not stuck in the kernel.
    std::chrono::nanoseconds heartbeat() const { return heartbeat_.load(); }

private:
    void loop(std::stop_token stop);
    void post(CameraEvent event);
    void lose(appliance::Side side, const std::string& why);
    void back(appliance::Side side);

    std::unique_ptr<drivers::StereoSource> stereo_;
    const ranging::DistanceModel& model_;
    WorkerSettings settings_;
    int eventFd_ = -1;
    std::atomic<std::chrono::nanoseconds> heartbeat_{};

    std::mutex mutex_;
    std::condition_variable_any wake_;
    bool wantStreaming_ = false;
    std::deque<CameraEvent> events_;

    bool lost_[2] = {false, false}; // the thread's own view
    std::jthread thread_;           // last: stops before the rest goes
};

} // namespace rangefinder::daemon
