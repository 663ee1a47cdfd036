// SPDX-License-Identifier: Apache-2.0
// The test subscriber on libmosquitto's own network thread.
#include "tests/tools/broker/subscriber.h"

#include <stdexcept>

#include <mosquitto.h>

#include "tests/tools/broker/broker.h"

namespace rangefinder::test {

Subscriber::Subscriber(int port, const std::string& filter) {
    mosquitto_lib_init();
    mosq_ = mosquitto_new(nullptr, true, this);
    mosquitto_username_pw_set(mosq_, kAdmin, kAdminPassword);
    mosquitto_message_callback_set(mosq_, &Subscriber::onMessage);
    mosquitto_subscribe_callback_set(mosq_, [](mosquitto*, void* user, int, int, const int*) {
        auto* self = static_cast<Subscriber*>(user);
        std::lock_guard lock(self->mutex_);
        self->subscribed_ = true;
        self->changed_.notify_all();
    });
    if (mosquitto_connect(mosq_, "127.0.0.1", port, 30) != MOSQ_ERR_SUCCESS ||
        mosquitto_subscribe(mosq_, nullptr, filter.c_str(), 1) != MOSQ_ERR_SUCCESS ||
        mosquitto_loop_start(mosq_) != MOSQ_ERR_SUCCESS)
        throw std::runtime_error("test subscriber cannot connect to port " + std::to_string(port));
    std::unique_lock lock(mutex_);
    if (!changed_.wait_for(lock, std::chrono::seconds(10), [this] { return subscribed_; }))
        throw std::runtime_error("test subscriber: no SUBACK");
}

Subscriber::~Subscriber() {
    mosquitto_disconnect(mosq_);
    mosquitto_loop_stop(mosq_, true);
    mosquitto_destroy(mosq_);
}

void Subscriber::onMessage(mosquitto*, void* user, const mosquitto_message* m) {
    auto* self = static_cast<Subscriber*>(user);
    Message msg{
        m->topic,
        std::string(static_cast<const char*>(m->payload), static_cast<std::size_t>(m->payloadlen)),
        m->retain};
    std::lock_guard lock(self->mutex_);
    self->messages_.push_back(std::move(msg));
    self->changed_.notify_all();
}

bool Subscriber::waitFor(const std::function<bool(const std::vector<Message>&)>& done,
                         std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return done(messages_); });
}

std::vector<Message> Subscriber::messages() const {
    std::lock_guard lock(mutex_);
    return messages_;
}

std::vector<Message> Subscriber::on(const std::string& topic) const {
    std::vector<Message> mine;
    for (const Message& m : messages())
        if (m.topic == topic)
            mine.push_back(m);
    return mine;
}

} // namespace rangefinder::test
