// SPDX-License-Identifier: Apache-2.0
// libmosquitto behind MqttConnection: options, callbacks into events, the external loop.
#include "app/telemetry/mqtt_connection.h"

#include <cerrno>
#include <mutex>

#include <mosquitto.h>
#include <mqtt_protocol.h>

#include "base/core/errno_text.h"

namespace rangefinder::telemetry {

struct MqttConnection::Callbacks {
    static MqttConnection& self(void* user) { return *static_cast<MqttConnection*>(user); }
    static void onConnect(mosquitto*, void* user, int rc, int, const mosquitto_property*) {
        self(user).events_.connack = rc;
    }
    static void onDisconnect(mosquitto*, void* user, int rc, const mosquitto_property*) {
        self(user).events_.lost = rc;
        self(user).closed_ = true;
    }
    static void onPublish(mosquitto*, void* user, int mid, int reason, const mosquitto_property*) {
        self(user).events_.acks.emplace_back(mid, reason);
    }
    static void onLog(mosquitto*, void* user, int level, const char* text) {
        if (level & (MOSQ_LOG_ERR | MOSQ_LOG_WARNING))
            self(user).events_.errors.emplace_back(text);
    }
};

namespace {

void initLibrary() {
    static std::once_flag once;
    std::call_once(once, [] { mosquitto_lib_init(); });
}

} // namespace

std::string reasonText(int reasonCode) {
    return std::string(mosquitto_reason_string(reasonCode)) + " (reason code " +
           std::to_string(reasonCode) + ")";
}

std::string errorText(int mosquittoError) {
    if (mosquittoError == MOSQ_ERR_ERRNO)
        return core::errnoText(errno);
    return mosquitto_strerror(mosquittoError);
}

MqttConnection::MqttConnection() = default;

MqttConnection::~MqttConnection() {
    if (mosq_)
        mosquitto_destroy(mosq_);
}

tl::expected<std::unique_ptr<MqttConnection>, std::string>
MqttConnection::open(const ConnectOptions& o) {
    initLibrary();
    std::unique_ptr<MqttConnection> c(new MqttConnection());
    c->mosq_ = mosquitto_new(o.clientId.c_str(), true, c.get());
    if (!c->mosq_)
        return tl::unexpected(std::string("cannot create an MQTT client: ") +
                              core::errnoText(errno));
    mosquitto* m = c->mosq_;
    mosquitto_int_option(m, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V5);
    mosquitto_int_option(m, MOSQ_OPT_SEND_MAXIMUM, o.inFlight);
    mosquitto_int_option(m, MOSQ_OPT_TCP_NODELAY, 1);
    mosquitto_connect_v5_callback_set(m, &Callbacks::onConnect);
    mosquitto_disconnect_v5_callback_set(m, &Callbacks::onDisconnect);
    mosquitto_publish_v5_callback_set(m, &Callbacks::onPublish);
    mosquitto_log_callback_set(m, &Callbacks::onLog);
    if (!o.username.empty()) {
        const int rc = mosquitto_username_pw_set(m, o.username.c_str(),
                                                 o.password ? o.password->c_str() : nullptr);
        if (rc != MOSQ_ERR_SUCCESS)
            return tl::unexpected("username: " + errorText(rc));
    }
    if (!o.caFile.empty()) {
        const int rc = mosquitto_tls_set(m, o.caFile.c_str(), nullptr,
                                         o.certFile.empty() ? nullptr : o.certFile.c_str(),
                                         o.keyFile.empty() ? nullptr : o.keyFile.c_str(), nullptr);
        if (rc != MOSQ_ERR_SUCCESS)
            return tl::unexpected("TLS files (ca " + o.caFile + "): " + errorText(rc));
    }
    if (!o.willTopic.empty()) {
        const int rc =
            mosquitto_will_set_v5(m, o.willTopic.c_str(), static_cast<int>(o.willPayload.size()),
                                  o.willPayload.data(), 1, true, nullptr);
        if (rc != MOSQ_ERR_SUCCESS)
            return tl::unexpected("last will: " + errorText(rc));
    }
    errno = 0;
    const int rc = mosquitto_connect_bind_async(m, o.host.c_str(), o.port, o.keepAliveS, nullptr);
    if (rc != MOSQ_ERR_SUCCESS) {
        std::string why = errorText(rc);
        for (const std::string& e : c->events_.errors)
            why += "; " + e;
        return tl::unexpected(why);
    }
    return c;
}

int MqttConnection::fd() const {
    return closed_ ? -1 : mosquitto_socket(mosq_);
}

bool MqttConnection::wantWrite() const {
    return mosquitto_want_write(mosq_);
}

bool MqttConnection::service(bool readable, bool writable) {
    auto check = [this](int rc) {
        if (rc != MOSQ_ERR_SUCCESS && !closed_) {
            // Lost without the callback (the socket failed under us): say why.
            const int saved = errno;
            events_.lost = rc;
            if (rc == MOSQ_ERR_ERRNO)
                events_.errors.push_back(core::errnoText(saved));
            closed_ = true;
        }
    };
    if (!closed_ && readable)
        check(mosquitto_loop_read(mosq_, 1));
    if (!closed_ && (writable || mosquitto_want_write(mosq_)))
        check(mosquitto_loop_write(mosq_, 1));
    if (!closed_)
        check(mosquitto_loop_misc(mosq_));
    return !closed_;
}

tl::expected<int, std::string> MqttConnection::publish(const std::string& topic,
                                                       const std::string& payload, bool retain) {
    int mid = 0;
    const int rc =
        mosquitto_publish_v5(mosq_, &mid, topic.c_str(), static_cast<int>(payload.size()),
                             payload.data(), 1, retain, nullptr);
    if (rc != MOSQ_ERR_SUCCESS)
        return tl::unexpected(topic + ": " + errorText(rc));
    return mid;
}

void MqttConnection::disconnect() {
    if (closed_)
        return;
    mosquitto_disconnect_v5(mosq_, MQTT_RC_NORMAL_DISCONNECTION, nullptr);
    mosquitto_loop_write(mosq_, 1);
    closed_ = true;
}

ConnectionEvents MqttConnection::take() {
    return std::exchange(events_, {});
}

} // namespace rangefinder::telemetry
