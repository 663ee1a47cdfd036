// SPDX-License-Identifier: Apache-2.0
// Benchmark of History::append with synchronous=FULL on the disk under $RANGEFINDER_BENCH_DIR
// (default: the working folder), with the per-append median and tail as counters.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "app/history/history.h"
#include "app/history/timestamp.h"
#include "tests/unit/history/sample_record.h"

namespace {

using namespace rangefinder::history;

std::filesystem::path benchDb() {
    const char* dir = std::getenv("RANGEFINDER_BENCH_DIR");
    const std::filesystem::path base = dir && *dir ? dir : std::filesystem::current_path();
    return base / ("history_bench_" + std::to_string(getpid()) + ".db");
}

void removeDb(const std::filesystem::path& db) {
    for (const char* suffix : {"", "-wal", "-shm"})
        std::filesystem::remove(db.string() + suffix);
}

HistoryRecord record(std::int64_t n) {
    return test::sampleRecord(nowUnixMs(), 30.0 + double(n % 200) / 10.0);
}

double percentile(std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * double(v.size())))];
}

void BM_AppendSynchronousFull(benchmark::State& state) {
    const auto db = benchDb();
    removeDb(db);
    auto history = History::open(db);
    if (!history) {
        state.SkipWithError(history.error().message.c_str());
        return;
    }
    std::vector<double> ms;
    std::int64_t n = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        auto id = history->append(record(n++));
        const auto t1 = std::chrono::steady_clock::now();
        if (!id) {
            state.SkipWithError(id.error().message.c_str());
            break;
        }
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    if (!ms.empty()) {
        state.counters["p50_ms"] = percentile(ms, 0.5);
        state.counters["p90_ms"] = percentile(ms, 0.9);
        state.counters["p99_ms"] = percentile(ms, 0.99);
        state.counters["max_ms"] = *std::max_element(ms.begin(), ms.end());
    }
    state.SetLabel(db.parent_path().string());
    history = tl::unexpected(HistoryError{}); // close before removing
    removeDb(db);
}
BENCHMARK(BM_AppendSynchronousFull)->Iterations(400)->UseRealTime()->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
