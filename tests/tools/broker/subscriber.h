// SPDX-License-Identifier: Apache-2.0
// The tests' MQTT subscriber (raw libmosquitto, not the product's code): every message it
// receives on `#` as admin, with its retain flag, in order.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

struct mosquitto;
struct mosquitto_message;

namespace rangefinder::test {

struct Message {
    std::string topic, payload;
    bool retained = false;
};

class Subscriber {
public:
    // Connects as admin to 127.0.0.1:`port` and subscribes to `filter` at QoS 1; throws when
    // it cannot within 10 s.
    explicit Subscriber(int port, const std::string& filter = "#");
    ~Subscriber();
    Subscriber(const Subscriber&) = delete;
    Subscriber& operator=(const Subscriber&) = delete;

    // Waits until `done` holds for the messages so far; false on timeout.
    bool waitFor(const std::function<bool(const std::vector<Message>&)>& done,
                 std::chrono::milliseconds timeout);
    std::vector<Message> messages() const;
    std::vector<Message> on(const std::string& topic) const; // those of one topic

private:
    static void onMessage(mosquitto*, void*, const mosquitto_message*);
    mosquitto* mosq_ = nullptr;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<Message> messages_;
    bool subscribed_ = false;
};

} // namespace rangefinder::test
