// SPDX-License-Identifier: Apache-2.0
// Benchmarks of telemetry against a real loopback Mosquitto: draining a backlog at QoS 1
// (readings/s until every PUBACK is marked in SQLite) for a few windows, and 50 simulated
// devices (the publishing code, one history each) draining at once against one broker.
#include <chrono>
#include <filesystem>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "app/telemetry/publisher.h"
#include "tests/tools/broker/broker.h"
#include "tests/unit/history/sample_record.h"

namespace {

using namespace rangefinder;
using namespace std::chrono_literals;

constexpr int kBacklog = 1000;
constexpr int kDevices = 50;
constexpr int kPerDevice = 100;

std::filesystem::path benchDir() {
    static const std::filesystem::path dir =
        std::filesystem::current_path() / ("telemetry_bench_" + std::to_string(getpid()));
    return dir;
}

test::Broker& broker() {
    static test::Broker b = [] {
        std::vector<test::BrokerUser> users;
        for (int i = 0; i < kDevices; ++i)
            users.push_back({"dev" + std::to_string(i), "secret"});
        return test::Broker(benchDir() / "broker", users);
    }();
    if (!b.running())
        b.start();
    return b;
}

// A history of `n` unsent readings (made once, checkpointed, then copied).
std::filesystem::path seeded(int n) {
    const auto path = benchDir() / ("seed_" + std::to_string(n) + ".db");
    if (std::filesystem::exists(path))
        return path;
    {
        auto h = history::History::open(path).value();
        for (int i = 0; i < n; ++i)
            (void)h.append(history::test::sampleRecord(1797242400000 + i));
    } // closed: checkpointed into the one file
    return path;
}

std::filesystem::path copyOf(const std::filesystem::path& seed, const std::string& name) {
    const auto to = benchDir() / name;
    for (const char* s : {"", "-wal", "-shm"})
        std::filesystem::remove(to.string() + s);
    std::filesystem::copy_file(seed, to);
    return to;
}

telemetry::PublisherOptions options(int device, const std::filesystem::path& db, int inFlight) {
    telemetry::PublisherOptions o;
    o.mqtt.enabled = true;
    o.mqtt.host = "127.0.0.1";
    o.mqtt.port = broker().port();
    o.mqtt.username = "dev" + std::to_string(device);
    o.mqtt.rate = 100000; // unbounded here: the broker and SQLite set the pace
    o.mqtt.inFlight = inFlight;
    o.mqtt.discovery = false;
    o.password = "secret";
    o.device = o.mqtt.username;
    o.history = db;
    o.version = "bench";
    return o;
}

bool drained(const std::vector<std::unique_ptr<telemetry::Publisher>>& ps) {
    for (const auto& p : ps)
        if (!p->status().connected || p->status().waiting > 0)
            return false;
    return true;
}

// Starts the publishers and waits until every reading is acknowledged and marked.
double drainSeconds(std::vector<telemetry::PublisherOptions> all) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::unique_ptr<telemetry::Publisher>> ps;
    for (auto& o : all)
        ps.push_back(std::move(telemetry::Publisher::start(std::move(o)).value()));
    while (!drained(ps))
        std::this_thread::sleep_for(1ms);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_BacklogDrain(benchmark::State& state) {
    const auto seed = seeded(kBacklog);
    for (auto _ : state) {
        state.PauseTiming();
        const auto db = copyOf(seed, "drain.db");
        state.ResumeTiming();
        state.SetIterationTime(drainSeconds({options(0, db, int(state.range(0)))}));
    }
    state.SetItemsProcessed(state.iterations() * kBacklog);
    state.counters["readings_per_s"] =
        benchmark::Counter(double(state.iterations() * kBacklog), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BacklogDrain)
    ->ArgName("in_flight")
    ->Arg(1)
    ->Arg(20)
    ->Arg(100)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_FiftyDevices(benchmark::State& state) {
    const auto seed = seeded(kPerDevice);
    for (auto _ : state) {
        state.PauseTiming();
        std::vector<telemetry::PublisherOptions> all;
        for (int i = 0; i < kDevices; ++i)
            all.push_back(options(i, copyOf(seed, "dev" + std::to_string(i) + ".db"), 20));
        state.ResumeTiming();
        state.SetIterationTime(drainSeconds(std::move(all)));
    }
    state.counters["readings_per_s"] = benchmark::Counter(
        double(state.iterations() * kDevices * kPerDevice), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FiftyDevices)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    std::filesystem::create_directories(benchDir());
    benchmark::RunSpecifiedBenchmarks();
    broker().stop();
    std::filesystem::remove_all(benchDir());
    return 0;
}
