// SPDX-License-Identifier: Apache-2.0
// The publisher against a real Mosquitto: what a subscriber receives, the marks in the
// history, a clean stop's "offline", and each refusal (password, CA, name, ACL) logged once.
// Each step waits for its event (a message, a mark, a broker's connection) with a generous
// deadline, never for a fixed time: a loaded machine is slower, not wrong.
#include <functional>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/telemetry/publisher.h"
#include "base/log/log.h"
#include "tests/tools/broker/broker.h"
#include "tests/tools/broker/subscriber.h"
#include "tests/unit/history/sample_record.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::telemetry {
namespace {

using namespace std::chrono_literals;
using test::Message;
using ::testing::HasSubstr;

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

// Whether `holds` came true within `deadline`, looking every 10 ms.
bool eventually(const std::function<bool()>& holds, std::chrono::milliseconds deadline = 30s) {
    for (auto end = std::chrono::steady_clock::now() + deadline; !holds();
         std::this_thread::sleep_for(10ms))
        if (std::chrono::steady_clock::now() > end)
            return false;
    return true;
}

std::string topics(const std::vector<Message>& ms) {
    std::string all;
    for (const Message& m : ms)
        all += m.topic + "\n";
    return all;
}

class APublisher : public ::testing::Test {
protected:
    void SetUp() override {
        broker_.start();
        for (int i = 0; i < 5; ++i)
            ASSERT_TRUE(store_.append(history::test::sampleRecord(1797242400000 + i)));
    }
    PublisherOptions options(const std::string& device = "dev1") {
        PublisherOptions o;
        o.mqtt.enabled = true;
        o.mqtt.host = "127.0.0.1";
        o.mqtt.port = broker_.port();
        o.mqtt.username = "dev1";
        o.mqtt.retryMin = 1s;
        o.mqtt.retryMax = 1s;
        o.password = "dev1-secret";
        o.device = device;
        o.history = dir_ / "history.db";
        o.version = "test";
        return o;
    }
    std::unique_ptr<Publisher> start(PublisherOptions o) {
        auto p = Publisher::start(std::move(o));
        EXPECT_TRUE(p) << p.error();
        return p ? std::move(*p) : nullptr;
    }
    static auto readings(std::size_t n) {
        return [n](const std::vector<Message>& ms) {
            std::size_t k = 0;
            for (const Message& m : ms)
                k += m.topic == "rangefinder/dev1/reading";
            return k >= n;
        };
    }

    test::TempDir dir_;
    test::Broker broker_{dir_ / "broker", {{"dev1", "dev1-secret"}}};
    history::History store_ = history::History::open(dir_ / "history.db").value();
};

TEST_F(APublisher, SendsStatusDiscoveryAndTheOutboxInOrderAndMarksIt) {
    test::Subscriber sub(broker_.port());
    auto p = start(options());
    ASSERT_TRUE(sub.waitFor(readings(5), 10s));
    const auto got = sub.on("rangefinder/dev1/reading");
    for (std::size_t i = 0; i < got.size(); ++i)
        EXPECT_EQ(nlohmann::json::parse(got[i].payload)["id"], i + 1);
    const auto status = sub.on("rangefinder/dev1/status");
    ASSERT_FALSE(status.empty());
    EXPECT_EQ(status.front().payload, "online");
    ASSERT_EQ(sub.on("homeassistant/sensor/dev1_distance/config").size(), 1u);
    // Marked in SQLite once the PUBACKs are in.
    EXPECT_TRUE(eventually([&] { return store_.unpublishedCount().value() == 0; }))
        << store_.unpublishedCount().value() << " unmarked";
    EXPECT_EQ(p->status().waiting, 0);
    EXPECT_TRUE(p->status().connected);

    ASSERT_TRUE(store_.append(history::test::sampleRecord(1797242500000)));
    p->wake();
    ASSERT_TRUE(sub.waitFor(readings(6), 5s));
    p->stop();
    ASSERT_TRUE(sub.waitFor(
        [](const auto& ms) { return !ms.empty() && ms.back().payload == "offline"; }, 5s));
    // A new subscriber gets the retained state.
    test::Subscriber late(broker_.port());
    ASSERT_TRUE(late.waitFor([](const auto& ms) { return ms.size() >= 2; }, 5s));
    for (const Message& m : late.messages())
        EXPECT_TRUE(m.retained) << m.topic;
    EXPECT_EQ(late.on("rangefinder/dev1/status").at(0).payload, "offline");
}

TEST_F(APublisher, SendsTheBacklogWhenTheBrokerComesBack) {
    broker_.stop();
    auto p = start(options());
    // Waiting and not connected: the LCD's mark.
    EXPECT_TRUE(eventually([&] { return p->status().waiting == 5 && p->status().unsent; }))
        << "waiting " << p->status().waiting << ", unsent " << p->status().unsent;
    EXPECT_FALSE(p->status().connected);
    broker_.start();
    test::Subscriber sub(broker_.port());
    ASSERT_TRUE(sub.waitFor(readings(5), 10s));
    EXPECT_TRUE(eventually([&] { return p->status().waiting == 0; })) << p->status().waiting;
    EXPECT_FALSE(p->status().unsent);
}

struct Refusal {
    const char* name;
    std::function<void(PublisherOptions&, const test::Broker&)> edit;
    const char* logged;
};

class ARefusedPublisher : public APublisher, public ::testing::WithParamInterface<Refusal> {};

TEST_P(ARefusedPublisher, IsLoggedOnceRetriedAndKeepsTheReadings) {
    test::Subscriber sub(broker_.port());
    PublisherOptions o = options();
    GetParam().edit(o, broker_);
    log::configure(log::Sink::Stderr, "info");
    ::testing::internal::CaptureStderr();
    const int before = count(broker_.log(), "New connection from 127.0.0.1"); // the subscriber's
    auto p = start(o);
    // The first try and two retries, 1 s apart: the third starts only once the second's
    // refusal was handled, so "logged once" has seen two.
    const bool retried = eventually(
        [&] { return count(broker_.log(), "New connection from 127.0.0.1") >= before + 3; });
    p->stop();
    const std::string err = ::testing::internal::GetCapturedStderr();
    ASSERT_TRUE(retried) << "it retried\n" << broker_.log();
    EXPECT_EQ(count(err, GetParam().logged), 1) << err;
    EXPECT_THAT(err, HasSubstr("retrying with backoff"));
    EXPECT_EQ(store_.unpublishedCount().value(), 5);
    // Nothing arrived on any topic, the refused device's own ("rangefinder/dev2/...") included.
    EXPECT_TRUE(sub.on("rangefinder/" + o.device + "/reading").empty()) << topics(sub.messages());
    EXPECT_TRUE(sub.messages().empty()) << topics(sub.messages());
}

INSTANTIATE_TEST_SUITE_P(
    Causes, ARefusedPublisher,
    ::testing::Values(
        Refusal{
            "WrongPassword", [](auto& o, const auto&) { o.password = "nope"; },
            "refused the connection: Not authorized (reason code 135) (check mqtt.username and the "
            "password)"},
        Refusal{"UnknownCa",
                [](auto& o, const auto& b) {
                    o.mqtt.port = b.tlsPort();
                    o.mqtt.caFile = b.otherCa().string();
                },
                "TLS: the broker's certificate is not signed by the CA in"},
        Refusal{"CertificateForAnotherName",
                [](auto& o, const auto& b) {
                    o.mqtt.port = b.wrongNamePort();
                    o.mqtt.caFile = b.ca().string();
                },
                "TLS: the broker's certificate is not for 127.0.0.1"},
        Refusal{"TopicOfAnotherDevice", [](auto& o, const auto&) { o.device = "dev2"; },
                "the broker refused the retained status or discovery message: Not authorized"}),
    [](const auto& p) { return std::string(p.param.name); });

TEST_F(APublisher, ConnectsOverTlsWithTheRightCa) {
    test::Subscriber sub(broker_.port());
    PublisherOptions o = options();
    o.mqtt.port = broker_.tlsPort();
    o.mqtt.caFile = broker_.ca().string();
    auto p = start(o);
    ASSERT_TRUE(sub.waitFor(readings(5), 10s));
}

TEST_F(APublisher, ConnectsOverAUnixSocket) {
    test::Subscriber sub(broker_.port());
    PublisherOptions o = options();
    o.mqtt.socket = broker_.socket().string();
    auto p = start(o);
    ASSERT_TRUE(sub.waitFor(readings(5), 10s));
}

TEST_F(APublisher, GivesUpOnABrokerThatNeverAnswersAndSaysSo) {
    test::SilentBroker silent;
    PublisherOptions o = options();
    o.mqtt.port = silent.port();
    o.mqtt.connectTimeout = 1s;
    ::testing::internal::CaptureStderr();
    auto p = start(o);
    // A second try comes only after the first gave up (1 s) and waited (1 s); the stop
    // comes in the middle of that unanswered try.
    const bool gaveUp = eventually([&] { return silent.connections() >= 2; });
    const auto before = std::chrono::steady_clock::now();
    p->stop();
    EXPECT_LT(std::chrono::steady_clock::now() - before, 1500ms);
    const std::string err = ::testing::internal::GetCapturedStderr();
    ASSERT_TRUE(gaveUp) << err;
    EXPECT_THAT(err, HasSubstr("no answer (CONNACK) from the broker"));
    EXPECT_EQ(store_.unpublishedCount().value(), 5);
}

} // namespace
} // namespace rangefinder::telemetry
