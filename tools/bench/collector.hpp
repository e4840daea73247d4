// collector.hpp - a console reporter that also keeps every benchmark's aggregates (median, spread) for the summary.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace vsh::bench {

// One statistic over the repetitions of one benchmark.
struct Spread {
    double median = 0, mean = 0, stddev = 0, cv = 0, min = 0, max = 0;
};

struct Measured {
    Spread seconds;      // CPU time of one iteration (the process's): what the figures use
    Spread wall_seconds; // wall time of one iteration, kept for the record
    Spread per_voxel;    // CPU nanoseconds per voxel shaded (the "per_voxel" counter), 0 where not counted
    long long iterations = 0;  // per repetition
    long long repetitions = 0;
    std::vector<double> samples_ns; // per_voxel of each repetition, in the order they ran
};

// The name of the counter every shading benchmark sets: seconds per voxel, printed as "ns".
constexpr const char *per_voxel_counter = "per_voxel";

// Prints only the median row of each benchmark (one line, counters inline; the summary after the run
// prints the spread), and keeps every aggregate (mean, stddev, cv, min, max) and every repetition's
// figures for the summary and the JSON.
class Collector final : public benchmark::ConsoleReporter {
public:
    Collector() : benchmark::ConsoleReporter(OO_None) {}
    bool ReportContext(const Context &context) override;
    void ReportRuns(const std::vector<Run> &runs) override;

    // The aggregates of the benchmark registered under `name`; nullptr if it did not run.
    const Measured *find(const std::string &name) const;

    // What Google Benchmark saw of the machine.
    int cpus = 0;
    double mhz = 0;
    bool scaling = false;
    std::string caches;
    std::string load_average; // the 1, 5 and 15 minute load averages when the run started

private:
    std::map<std::string, Measured> results_;
};

// Registers "min" and "max" next to the built-in mean, median, stddev and cv.
void add_spread_statistics(benchmark::internal::Benchmark *b);

} // namespace vsh::bench
