// SPDX-License-Identifier: Apache-2.0
// The telemetry part: a thread of its own that keeps a connection to the broker, publishes
// the history's unsent readings and marks them sent on PUBACK; the caller never waits on it.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <tl/expected.hpp>

#include "app/history/history.h"
#include "app/telemetry/settings.h"

namespace rangefinder::telemetry {

struct PublisherOptions {
    MqttSettings mqtt;
    std::string device;                  // the topic's <device>
    std::string clientId;                // empty: the device
    std::optional<std::string> password; // read by readPassword()
    std::filesystem::path history;       // the database the daemon writes
    std::string version;                 // the software version in the discovery config
};

struct PublisherStatus {
    bool connected = false;
    std::int64_t waiting = 0; // committed readings the broker has not acknowledged
    bool unsent = false;      // show "not yet sent": readings wait, and not just for a moment
    std::uint64_t sent = 0;   // reading messages sent (resends after a reconnect included)
};

// The password from `passwordFile`, else the systemd credential "mqtt-password"
// ($CREDENTIALS_DIRECTORY), else none; trailing line breaks dropped. The error names the file.
tl::expected<std::optional<std::string>, std::string> readPassword(const std::string& passwordFile);

class Publisher {
public:
    // Opens its own connection to the history and starts the thread; the error says why not
    // (the history cannot be opened).
    static tl::expected<std::unique_ptr<Publisher>, std::string> start(PublisherOptions options);
    ~Publisher(); // stop()
    Publisher(const Publisher&) = delete;
    Publisher& operator=(const Publisher&) = delete;

    void wake() const; // a reading was committed: send it (never blocks)
    // Readable when status() changed; read() it empty with takeStatusEvent().
    int statusFd() const { return statusFd_; }
    void takeStatusEvent() const;
    PublisherStatus status() const;
    // Publishes "offline" (a clean stop: the broker drops the will), commits the marks of
    // what was acknowledged, disconnects and joins the thread; waits at most about a second
    // for the broker.
    void stop();

private:
    class Worker;
    Publisher() = default;

    std::unique_ptr<Worker> worker_;
    std::thread thread_;
    int wakeFd_ = -1, statusFd_ = -1;
};

} // namespace rangefinder::telemetry
