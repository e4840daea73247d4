// registry.cpp - registering one volume's benchmarks with their counters, repetitions and statistics.
#include "registry.hpp"

#include <benchmark/benchmark.h>

#include "collector.hpp"

namespace vsh::bench {
namespace {

// CPU seconds per `voxels`, which the console prints with an SI prefix ("1.23ns").
benchmark::Counter per_voxel(double voxels)
{
    return benchmark::Counter(voxels, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

benchmark::internal::Benchmark *common(benchmark::internal::Benchmark *b, int repetitions)
{
    b->Repetitions(repetitions);
    add_spread_statistics(b);
    return b;
}

} // namespace

std::string shade_name(const std::string &volume, const std::string &method) { return volume + "/shade/" + method; }
std::string set_light_name(const std::string &volume, const std::string &method)
{
    return volume + "/set_light/" + method;
}
std::string move_name(const std::string &volume, const std::string &method)
{
    return volume + "/move" + std::to_string(light_moves) + "/" + method;
}

void register_volume(VolumeRun &run, const LightSetup &headline, const std::vector<LightSetup> &path, const Plan &plan)
{
    const std::string &label = run.volume->label;
    const double voxels = double(run.volume->voxels());
    uint32_t *rgba = run.rgba.data();

    for (auto &owned : run.methods) {
        Method *m = owned.get();

        // Steady state: the whole volume shaded once per iteration at the headline light.
        common(benchmark::RegisterBenchmark(shade_name(label, m->name()).c_str(),
                                            [m, rgba, voxels, &headline](benchmark::State &state) {
                                                m->set_light(headline);
                                                for (auto _ : state) {
                                                    m->shade(rgba);
                                                    benchmark::ClobberMemory();
                                                }
                                                state.SetItemsProcessed(state.iterations() * int64_t(voxels));
                                                state.counters[per_voxel_counter] = per_voxel(voxels);
                                            }),
               plan.repetitions)
            ->MinTime(plan.min_time)
            ->Unit(benchmark::kMillisecond);

        if (m->family() == Family::floor || m->family() == Family::lookup_floor)
            continue;

        // One light move, alternating between two directions: offsets only, or a table rebuild.
        common(benchmark::RegisterBenchmark(set_light_name(label, m->name()).c_str(),
                                            [m, &headline, &path](benchmark::State &state) {
                                                bool flip = false;
                                                for (auto _ : state) {
                                                    m->set_light(flip ? headline : path[1]);
                                                    flip = !flip;
                                                    benchmark::ClobberMemory();
                                                }
                                                m->set_light(headline);
                                            }),
               plan.repetitions)
            ->MinTime(plan.min_time / 2)
            ->Unit(benchmark::kMicrosecond);

        // The scenario: 36 light moves, the whole volume shaded after each, every rebuild included.
        common(benchmark::RegisterBenchmark(move_name(label, m->name()).c_str(),
                                            [m, rgba, voxels, &headline, &path](benchmark::State &state) {
                                                for (auto _ : state) {
                                                    for (const LightSetup &light : path) {
                                                        m->set_light(light);
                                                        m->shade(rgba);
                                                    }
                                                    benchmark::ClobberMemory();
                                                }
                                                const double shaded = voxels * double(path.size());
                                                state.SetItemsProcessed(state.iterations() * int64_t(shaded));
                                                state.counters[per_voxel_counter] = per_voxel(shaded);
                                                m->set_light(headline);
                                            }),
               plan.move_repetitions)
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    }
}

} // namespace vsh::bench
