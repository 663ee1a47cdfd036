// SPDX-License-Identifier: Apache-2.0
// One MQTT v5 connection to the broker over libmosquitto, driven by the caller's poll loop.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

struct mosquitto;

namespace rangefinder::telemetry {

struct ConnectOptions {
    std::string host; // a host name or address, or a unix socket path when port is 0
    int port = 1883;
    std::string clientId;
    std::string username;
    std::optional<std::string> password;
    std::string caFile, certFile, keyFile; // TLS when caFile is set
    int keepAliveS = 60;
    int inFlight = 20;
    std::string willTopic;   // retained QoS 1 will, when set
    std::string willPayload; // e.g. "offline"
};

// What the broker and the library said since the last take().
struct ConnectionEvents {
    std::optional<int> connack;            // the CONNACK's reason code (0: accepted)
    std::vector<std::pair<int, int>> acks; // PUBACKs: message id, reason code
    std::optional<int> lost;               // disconnected: libmosquitto's code
    std::vector<std::string> errors;       // the library's error log lines
};

// The text of an MQTT v5 reason code ("Not authorized") or of a libmosquitto error code.
std::string reasonText(int reasonCode);
std::string errorText(int mosquittoError);

class MqttConnection {
public:
    // Creates the client and starts connecting (non-blocking, but a host name is resolved
    // here). The error says why it could not start: bad options, or the connect refused.
    static tl::expected<std::unique_ptr<MqttConnection>, std::string>
    open(const ConnectOptions& options);
    ~MqttConnection();
    MqttConnection(const MqttConnection&) = delete;
    MqttConnection& operator=(const MqttConnection&) = delete;

    int fd() const;         // the socket to poll, -1 once it is closed
    bool wantWrite() const; // poll it for writing too
    // After poll: reads and writes what is ready and runs keep-alive; false when the
    // connection is gone (take() says why).
    bool service(bool readable, bool writable);

    // A QoS 1 message; its message id (the PUBACK carries it back), or why not.
    tl::expected<int, std::string> publish(const std::string& topic, const std::string& payload,
                                           bool retain);
    void disconnect(); // a clean DISCONNECT: the broker drops the will
    ConnectionEvents take();

private:
    MqttConnection();
    struct Callbacks;
    mosquitto* mosq_ = nullptr;
    ConnectionEvents events_;
    bool closed_ = false;
};

} // namespace rangefinder::telemetry
