// collector.cpp - capturing the aggregate rows as the console reporter prints them.
#include "collector.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace vsh::bench {

bool Collector::ReportContext(const Context &context)
{
    cpus = context.cpu_info.num_cpus;
    mhz = context.cpu_info.cycles_per_second / 1e6;
    scaling = context.cpu_info.scaling == benchmark::CPUInfo::Scaling::ENABLED;
    for (const auto &c : context.cpu_info.caches) {
        if (!caches.empty())
            caches += ", ";
        caches += "L" + std::to_string(c.level) + " " + c.type + " " + std::to_string(c.size / 1024) + " KiB";
        if (c.num_sharing > 1)
            caches += " shared by " + std::to_string(c.num_sharing) + " CPUs";
    }
    for (double l : context.cpu_info.load_avg) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%s%.2f", load_average.empty() ? "" : " ", l);
        load_average += buf;
    }
    return benchmark::ConsoleReporter::ReportContext(context);
}

void Collector::ReportRuns(const std::vector<Run> &runs)
{
    std::vector<Run> medians;
    for (const Run &run : runs) {
        if (run.error_occurred)
            continue;
        Measured &m = results_[run.run_name.function_name];
        const auto c = run.counters.find(per_voxel_counter);
        if (run.run_type == Run::RT_Iteration) {
            m.iterations = static_cast<long long>(run.iterations);
            m.samples_ns.push_back(c != run.counters.end() ? c->second.value * 1e9 : 0.0);
            continue;
        }
        if (run.aggregate_name == "median")
            medians.push_back(run);
        m.repetitions = run.repetitions;
        // Aggregate times are accumulated over one repetition's iterations, rescaled so that
        // dividing by the aggregate's `iterations` gives one iteration; cv rows hold the ratio.
        const bool ratio = run.aggregate_unit == benchmark::kPercentage;
        const double per = ratio || run.iterations == 0 ? 1.0 : double(run.iterations);
        const double seconds = run.cpu_accumulated_time / per, wall = run.real_accumulated_time / per;
        const double per_voxel = c == run.counters.end() ? 0.0 : ratio ? c->second.value : c->second.value * 1e9;
        auto put = [&](double Spread::*field) {
            m.seconds.*field = seconds;
            m.wall_seconds.*field = wall;
            m.per_voxel.*field = per_voxel;
        };
        const std::string &a = run.aggregate_name;
        if (a == "median")
            put(&Spread::median);
        else if (a == "mean")
            put(&Spread::mean);
        else if (a == "stddev")
            put(&Spread::stddev);
        else if (a == "cv")
            put(&Spread::cv);
        else if (a == "min")
            put(&Spread::min);
        else if (a == "max")
            put(&Spread::max);
    }
    if (!medians.empty())
        benchmark::ConsoleReporter::ReportRuns(medians);
}

const Measured *Collector::find(const std::string &name) const
{
    const auto it = results_.find(name);
    return it == results_.end() ? nullptr : &it->second;
}

void add_spread_statistics(benchmark::internal::Benchmark *b)
{
    b->ComputeStatistics("min", [](const std::vector<double> &v) { return *std::min_element(v.begin(), v.end()); });
    b->ComputeStatistics("max", [](const std::vector<double> &v) { return *std::max_element(v.begin(), v.end()); });
}

} // namespace vsh::bench
