// SPDX-License-Identifier: Apache-2.0
// rangefinderd against a real Mosquitto: a press's message equals its history row; retained
// discovery and online; offline on a clean stop and as the will on kill -9; 500 readings
// taken with the broker down all arrive in order; 20 kill -9s while a backlog drains lose
// nothing and resend no more than the pump had unmarked; a device writing another's topics is
// refused and says so; a broker that never answers leaves the press latency as it was. The
// steps wait for their events with generous deadlines, not for fixed times.
#include <algorithm>
#include <random>
#include <regex>
#include <set>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>

#include "app/history/history.h"
#include "app/history/history_json.h"
#include "app/telemetry/outbox_pump.h"
#include "drivers/gpio/control_socket.h"
#include "drivers/gpio/synthetic_press.h"
#include "tests/tools/broker/broker.h"
#include "tests/tools/broker/subscriber.h"
#include "tests/unit/support/child_process.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;
using Json = nlohmann::json;
using test::Message;

constexpr const char* kReading = "rangefinder/dev1/reading";
constexpr const char* kStatus = "rangefinder/dev1/status";
constexpr const char* kDiscovery = "homeassistant/sensor/dev1_distance/config";
// A press waits as long as ten pairs take (as in daemon_process_test): no sleep for the ring.
constexpr const char* kPatientPress = "[measure]\nring_max_age_ms = 60000\ntimeout_ms = 60000\n";

// Whether `holds` came true within `deadline`, looking every 10 ms.
bool eventually(const std::function<bool()>& holds, std::chrono::milliseconds deadline) {
    for (auto end = std::chrono::steady_clock::now() + deadline; !holds();
         std::this_thread::sleep_for(10ms))
        if (std::chrono::steady_clock::now() > end)
            return false;
    return true;
}

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

// The reading ids of each connection of the daemon, in order: a connection's messages follow
// its retained "online".
std::vector<std::vector<std::int64_t>> idsByConnection(const std::vector<Message>& ms) {
    std::vector<std::vector<std::int64_t>> out;
    for (const Message& m : ms)
        if (m.topic == kStatus && m.payload == "online")
            out.emplace_back();
        else if (m.topic == kReading && !out.empty())
            out.back().push_back(Json::parse(m.payload)["id"].get<std::int64_t>());
    return out;
}

struct DaemonMqtt {
    DaemonMqtt(int p, std::string d = "dev1", int r = 200, std::string e = "")
        : port(p), device(std::move(d)), rate(r), extra(std::move(e)) {}
    int port;
    std::string device;
    int rate;
    std::string extra; // more [mqtt] lines
};

class Scenario : public ::testing::Test {
protected:
    std::string settings(const DaemonMqtt& m) const {
        return "[cameras]\nsource = \"replay\"\ndataset = \"" RANGEFINDER_TEST_DATA_DIR
               "/sample\"\n[button]\ngpio = false\nsocket_path = \"" +
               socket_.string() + "\"\n[lcd]\ndriver = \"none\"\n[history]\npath = \"" +
               db_.string() + "\"\n[power]\nsplash_ms = 100\n[mqtt]\nenabled = true\n" +
               "host = \"127.0.0.1\"\nport = " + std::to_string(m.port) + "\ndevice = \"" +
               m.device + "\"\nusername = \"dev1\"\npassword_file = \"" +
               dir_.write("password", "dev1-secret\n").string() +
               "\"\nrate = " + std::to_string(m.rate) + "\nretry_min_s = 1\nretry_max_s = 1\n" +
               m.extra;
    }
    std::unique_ptr<test::ChildProcess> daemon(const DaemonMqtt& m,
                                               std::vector<std::string> args = {}) {
        const auto cfg = dir_.write("rf.toml", settings(m));
        args.insert(args.begin(), {RANGEFINDERD, "--config", cfg.string()});
        return std::make_unique<test::ChildProcess>(
            args, std::vector<std::string>{}, dir_.path(),
            "rangefinderd-" + std::to_string(++started_)); // each run its own log
    }
    void press() {
        auto pressed = drivers::sendPress(socket_.string(), drivers::PressKind::Short, 10s);
        ASSERT_TRUE(pressed) << pressed.error().message;
    }
    bool waitForSocket(std::chrono::milliseconds timeout) const {
        for (auto end = std::chrono::steady_clock::now() + timeout;
             std::chrono::steady_clock::now() < end; std::this_thread::sleep_for(20ms))
            if (std::filesystem::exists(socket_))
                return true;
        return false;
    }
    history::History reader() const { return history::History::openReadOnly(db_).value(); }
    std::int64_t committed() const {
        auto h = history::History::openReadOnly(db_);
        return h ? h->count().value_or(0) : 0;
    }
    static std::vector<std::int64_t> readingIds(const std::vector<Message>& ms) {
        std::vector<std::int64_t> ids;
        for (const Message& m : ms)
            if (m.topic == kReading)
                ids.push_back(Json::parse(m.payload)["id"].get<std::int64_t>());
        return ids;
    }
    static auto hasAll(std::int64_t n) {
        return [n](const std::vector<Message>& ms) {
            const auto ids = readingIds(ms);
            return std::set<std::int64_t>(ids.begin(), ids.end()).size() >= std::size_t(n);
        };
    }
    static auto lastStatusIs(std::string want) {
        return [want](const std::vector<Message>& ms) {
            for (auto it = ms.rbegin(); it != ms.rend(); ++it)
                if (it->topic == kStatus)
                    return it->payload == want;
            return false;
        };
    }

    int started_ = 0;
    test::TempDir dir_;
    std::filesystem::path db_ = dir_ / "history.db";
    std::filesystem::path socket_ = dir_ / "control.sock";
    test::Broker broker_{dir_ / "broker", {{"dev1", "dev1-secret"}}};
};

TEST_F(Scenario, APressSendsOneMessageEqualToItsHistoryRowAndTheStatusFollowsTheDaemon) {
    broker_.start();
    test::Subscriber sub(broker_.port());
    auto d = daemon({broker_.port(), "dev1", 200, kPatientPress});
    ASSERT_TRUE(sub.waitFor(lastStatusIs("online"), 20s)) << d->err();
    press();
    ASSERT_TRUE(sub.waitFor(hasAll(1), 60s)) << d->err();
    // Once its PUBACK is marked the pump never sends it again on this connection.
    EXPECT_TRUE(eventually(
        [&] {
            const auto r = reader().find(1);
            return r && *r && (*r)->publishedUnixMs;
        },
        20s))
        << d->err();
    const auto messages = sub.on(kReading);
    ASSERT_EQ(messages.size(), 1u);
    Json payload = Json::parse(messages[0].payload);
    EXPECT_EQ(payload["uid"], "dev1:1");
    EXPECT_EQ(payload["device"], "dev1");
    payload.erase("uid");
    payload.erase("device");
    const auto row = reader().find(1).value();
    ASSERT_TRUE(row);
    EXPECT_EQ(payload, Json::parse(history::entryJson(*row).dump()));
    EXPECT_EQ(payload["status"], "ok");
    ASSERT_TRUE(row->publishedUnixMs) << "marked sent on its PUBACK";

    test::Subscriber late(broker_.port()); // what a new subscriber gets: the retained ones
    ASSERT_TRUE(late.waitFor([](const auto& ms) { return ms.size() >= 2; }, 20s));
    // A third retained message would come in the same burst: a quiet moment to see none (it
    // can miss one on a slow machine, never fail a good daemon), there is no event to await.
    std::this_thread::sleep_for(200ms);
    ASSERT_EQ(late.messages().size(), 2u);
    for (const Message& m : late.messages())
        EXPECT_TRUE(m.retained) << m.topic;
    EXPECT_EQ(late.on(kStatus).at(0).payload, "online");
    EXPECT_EQ(Json::parse(late.on(kDiscovery).at(0).payload)["device_class"], "distance");

    d->signal(SIGTERM);
    EXPECT_EQ(d->wait(20s), 0) << d->err();
    EXPECT_TRUE(sub.waitFor(lastStatusIs("offline"), 5s)) << "a clean stop says offline";

    auto again = daemon({broker_.port()});
    ASSERT_TRUE(sub.waitFor(lastStatusIs("online"), 20s)) << again->err();
    again->signal(SIGKILL);
    EXPECT_TRUE(sub.waitFor(lastStatusIs("offline"), 10s)) << "kill -9: the broker's last will";
    EXPECT_EQ(sub.on(kReading).size(), 1u) << "nothing sent twice after a clean stop";
}

TEST_F(Scenario, FiveHundredReadingsTakenWithTheBrokerDownAllArriveInOrder) {
    auto d = daemon({broker_.port()}, {"--soak-ms", "5"});
    for (int i = 0; i < 3000 && committed() < 500; ++i)
        std::this_thread::sleep_for(10ms);
    ASSERT_GE(committed(), 500) << d->err();
    EXPECT_THAT(d->err(), HasSubstr("retrying with backoff"));
    d->signal(SIGTERM); // the soak would go on taking readings
    ASSERT_EQ(d->wait(20s), 0) << d->err();
    const std::int64_t taken = committed();
    EXPECT_EQ(reader().unpublishedCount().value(), taken);

    broker_.start();
    test::Subscriber sub(broker_.port());
    auto drain = daemon({broker_.port()});
    ASSERT_TRUE(sub.waitFor(hasAll(taken), 60s)) << drain->err();
    const auto ids = readingIds(sub.messages());
    std::vector<std::int64_t> first; // first arrivals
    std::set<std::int64_t> seen;
    for (std::int64_t id : ids)
        if (seen.insert(id).second)
            first.push_back(id);
    EXPECT_TRUE(std::is_sorted(first.begin(), first.end())) << "oldest first";
    EXPECT_EQ(std::int64_t(seen.size()), taken) << "none missing";
    EXPECT_EQ(*seen.begin(), 1);
    EXPECT_EQ(*seen.rbegin(), taken);
    std::printf("outage: %lld readings taken with the broker down, %zu arrived, %zu duplicates\n",
                static_cast<long long>(taken), seen.size(), ids.size() - seen.size());
    drain->signal(SIGTERM);
    EXPECT_EQ(drain->wait(20s), 0);
    EXPECT_EQ(reader().unpublishedCount().value(), 0);
}

// At least once, not "every time" (app/telemetry/README.md): a connection never sends a
// reading twice, and a new connection resends only what the killed one had not marked: what
// was in flight (at most `in_flight`) or acknowledged and not yet marked (fewer than a mark
// batch, plus the acknowledgements one round of the publisher reads before it commits, at
// most `in_flight` again). The largest number one connection resent.
std::size_t checkResends(const std::vector<Message>& ms, std::size_t inFlight) {
    const std::size_t bound = 2 * inFlight + telemetry::PumpSettings{}.markBatch - 1;
    std::set<std::int64_t> before; // sent on an earlier connection
    std::size_t worst = 0;
    for (const auto& connection : idsByConnection(ms)) {
        std::set<std::int64_t> now;
        std::size_t resent = 0;
        for (const std::int64_t id : connection) {
            EXPECT_TRUE(now.insert(id).second) << "reading " << id << " twice on one connection";
            resent += before.count(id);
        }
        EXPECT_LE(resent, bound) << "resent by one connection, of " << connection.size();
        worst = std::max(worst, resent);
        before.insert(now.begin(), now.end());
    }
    return worst;
}

TEST_F(Scenario, KillNineWhileABacklogDrainsLosesNoCommittedReading) {
    constexpr int kKills = 20;
    const DaemonMqtt m{broker_.port(), "dev1", 100, "in_flight = 20\n"};
    { // a backlog: readings taken while the broker is down
        auto d = daemon(m, {"--soak-ms", "10"});
        for (int i = 0; i < 1000 && committed() < 150; ++i)
            std::this_thread::sleep_for(10ms);
        d->signal(SIGKILL);
        d->wait(10s);
    }
    broker_.start();
    test::Subscriber sub(broker_.port());
    std::mt19937 random(static_cast<unsigned>(std::random_device{}()));
    std::uniform_int_distribution<int> lifeMs(0, 1000);
    for (int k = 0; k < kKills; ++k) {
        auto d = daemon(m, {"--soak-ms", "40"});
        // Killed while connected, at a random moment of its drain: a daemon killed before it
        // connects (a slow start on a loaded machine) would test nothing.
        ASSERT_TRUE(sub.waitFor(
            [k](const std::vector<Message>& ms) {
                return idsByConnection(ms).size() > std::size_t(k);
            },
            30s))
            << d->err();
        std::this_thread::sleep_for(std::chrono::milliseconds(lifeMs(random)));
        d->signal(SIGKILL);
        ASSERT_EQ(d->wait(10s), 128 + SIGKILL);
    }
    const std::int64_t total = committed();
    std::filesystem::remove(socket_); // a killed daemon's; the new one's says it handles SIGTERM
    auto last = daemon(m);
    ASSERT_TRUE(waitForSocket(20s)) << last->err();
    ASSERT_TRUE(sub.waitFor(hasAll(total), 60s)) << last->err();
    for (int i = 0; i < 3000 && reader().unpublishedCount().value() > 0; ++i)
        std::this_thread::sleep_for(10ms);
    last->signal(SIGTERM);
    ASSERT_EQ(last->wait(20s), 0);
    const auto ids = readingIds(sub.messages());
    const std::set<std::int64_t> seen(ids.begin(), ids.end());
    std::int64_t missing = 0;
    for (std::int64_t id = 1; id <= total; ++id)
        missing += seen.count(id) == 0;
    const std::size_t duplicates = ids.size() - seen.size();
    EXPECT_EQ(missing, 0);
    EXPECT_EQ(reader().unpublishedCount().value(), 0);
    const std::size_t worst = checkResends(sub.messages(), 20);
    std::printf("kill -9: %d kills, %lld committed, %lld missing, %zu duplicates, at most %zu "
                "resent by one connection\n",
                kKills, static_cast<long long>(total), static_cast<long long>(missing), duplicates,
                worst);
}

TEST_F(Scenario, ADeviceWritingAnotherDevicesTopicsIsRefusedAndSaysSo) {
    broker_.start();
    test::Subscriber sub(broker_.port());
    const int before = count(broker_.log(), "New connection from 127.0.0.1");
    auto d = daemon({broker_.port(), "dev2", 200, kPatientPress});
    ASSERT_TRUE(waitForSocket(20s)) << d->err();
    press();
    EXPECT_TRUE(eventually([&] { return committed() >= 1; }, 60s)) << d->err();
    // Three tries, 1 s apart: the third starts once the second's refusal was handled.
    EXPECT_TRUE(eventually(
        [&] { return count(broker_.log(), "New connection from 127.0.0.1") >= before + 3; }, 30s))
        << broker_.log();
    d->signal(SIGTERM);
    ASSERT_EQ(d->wait(20s), 0);
    EXPECT_THAT(d->err(), HasSubstr("refused the retained status or discovery message: Not "
                                    "authorized"));
    std::size_t said = 0;
    for (auto at = d->err().find("Not authorized"); at != std::string::npos;
         at = d->err().find("Not authorized", at + 1))
        ++said;
    EXPECT_EQ(said, 1u) << "once per cause\n" << d->err();
    EXPECT_TRUE(sub.messages().empty()) << "the broker dropped every message of dev2";
    EXPECT_EQ(committed(), 1);
    EXPECT_EQ(reader().unpublishedCount().value(), 1) << "the reading is kept to send";
}

// The press latencies the daemon logged ("reading ok ... latency 7.1 ms": trigger to LCD), of
// every reading shown, whatever its status (under load a reading may have too few pairs).
std::vector<double> latencies(const std::string& log) {
    std::vector<double> ms;
    static const std::regex re("reading [a-z_]+ .*latency (-?[0-9.]+) ms");
    for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator();
         ++it)
        ms.push_back(std::stod((*it)[1]));
    return ms;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? -1 : v[v.size() / 2];
}

TEST_F(Scenario, ABrokerThatNeverAnswersLeavesThePressLatencyAsItWas) {
    constexpr int kPresses = 15;
    auto measure = [&](const DaemonMqtt& m, const std::string& name) {
        auto d = daemon(m);
        EXPECT_TRUE(waitForSocket(20s)) << d->err();
        std::this_thread::sleep_for(1s);
        for (std::size_t i = 0; i < std::size_t(kPresses); ++i) {
            press(); // the next one once this one is shown: a press while measuring is ignored
            eventually([&] { return latencies(d->err()).size() > i; }, 20s);
            // A socket press is dated one press length (100 ms) before it is reported, and
            // one reported sooner after the last would start after it, in the future.
            std::this_thread::sleep_for(2 * drivers::kShortPressDuration);
        }
        d->signal(SIGTERM);
        EXPECT_EQ(d->wait(20s), 0) << name << ": " << d->err();
        const auto ms = latencies(d->err());
        EXPECT_EQ(ms.size(), std::size_t(kPresses)) << name << ": every press shown\n" << d->err();
        return std::pair{median(ms), d->err()};
    };
    broker_.start();
    const auto [real, realLog] = measure({broker_.port()}, "real broker");
    test::SilentBroker silent;
    const auto [stuck, stuckLog] =
        measure({silent.port(), "dev1", 200, "connect_timeout_s = 600\n"}, "silent broker");
    std::printf("press latency (trigger to LCD), median of %d: %.1f ms with a broker, %.1f ms "
                "with one that never answers\n",
                kPresses, real, stuck);
    EXPECT_THAT(stuckLog, ::testing::Not(HasSubstr("publishing to"))) << "it never connected";
    EXPECT_LT(stuck, real * 2 + 10) << "a dead broker must not slow a press";
}

} // namespace
} // namespace rangefinder
