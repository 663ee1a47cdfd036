// SPDX-License-Identifier: Apache-2.0
// The benchmarks' console reporter: keeps each benchmark's median and counts failed sanity checks.
#pragma once

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace rangefinder::bench {

// A benchmark that finds its result wrong stops with state.SkipWithError(...), which Google
// Benchmark reports and then exits 0 for; main returns 1 when failures() is not 0, so ctest
// fails. medianSeconds() gives the CPU-time medians of the repetitions, in seconds whatever each
// benchmark's unit, for the ratios a benchmark gates on (ratioGate below).
class BenchReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& r : runs) {
            if (r.error_occurred) {
                ++failures_;
                std::fprintf(stderr, "FAILED %s: %s\n", r.benchmark_name().c_str(),
                             r.error_message.c_str());
            }
            if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
                median_[r.run_name.function_name] =
                    r.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
        }
    }

    // The median of `name`, 0 when it did not run (a --benchmark_filter left it out).
    double medianSeconds(const std::string& name) const {
        const auto it = median_.find(name);
        return it == median_.end() ? 0.0 : it->second;
    }

    // Fails (counts a failure and says so) when `slow` / `fast` is below `atLeast`; both medians
    // come from this one run, so the machine's speed cancels. Not checked when either is absent.
    void ratioGate(const std::string& slow, const std::string& fast, double atLeast) {
        const double s = medianSeconds(slow), f = medianSeconds(fast);
        if (s <= 0 || f <= 0)
            return;
        const bool ok = s / f >= atLeast;
        failures_ += ok ? 0 : 1;
        std::fprintf(ok ? stdout : stderr, "%s %s / %s = %.2f (gate: at least %.2f)\n",
                     ok ? "ratio" : "FAILED ratio", slow.c_str(), fast.c_str(), s / f, atLeast);
    }

    int failures() const { return failures_; }

private:
    std::map<std::string, double> median_;
    int failures_ = 0;
};

} // namespace rangefinder::bench
