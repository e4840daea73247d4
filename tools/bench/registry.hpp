// registry.hpp - the Google Benchmark fixtures: per-voxel shading, light moves (rebuilds) and the 36-move scenario.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "bench_volume.hpp"
#include "light_path.hpp"
#include "method.hpp"

namespace vsh::bench {

struct Plan {
    int repetitions = 10;      // of every per-voxel and set-light benchmark
    double min_time = 0.05;    // CPU seconds per repetition of those (set-light: half of it)
    int move_repetitions = 5;  // of the light-move scenario (one whole scenario per repetition)
};

// A volume with its methods and one output buffer they all write into.
struct VolumeRun {
    const BenchVolume *volume = nullptr;
    std::vector<std::unique_ptr<Method>> methods;
    std::vector<uint32_t> rgba;
};

// Benchmark names: "<volume>/shade/<method>", "<volume>/set_light/<method>", "<volume>/move36/<method>".
std::string shade_name(const std::string &volume, const std::string &method);
std::string set_light_name(const std::string &volume, const std::string &method);
std::string move_name(const std::string &volume, const std::string &method);

// Registers every benchmark of one volume.  Each benchmark first sets its own light (untimed) so
// that the interleaved order of repetitions cannot leak one benchmark's light into another.
void register_volume(VolumeRun &run, const LightSetup &headline, const std::vector<LightSetup> &path, const Plan &plan);

} // namespace vsh::bench
