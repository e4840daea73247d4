// tradeoff_measure.hpp - the host half of `vsh tradeoff` on one volume: codes per configuration, errors, renders, times, cache misses.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "shading/scene.hpp"
#include "tradeoff/tradeoff.hpp"

namespace vsh {

struct TradeoffSettings {
    std::array<double, 3> light{0.3, 0.5, 0.81};
    vsh_sides sides = VSH_ONE_SIDED;
    int runs = 5;               // interleaved timing runs per configuration
    uint32_t render_size = 256; // square image for the PSNR
    uint32_t cache_slices = 8;  // evenly spaced whole slices through the cache simulator (0: all)
    bool cache = true;
    size_t trace_voxels = 16384;      // voxels of the MIPS trace sample
    std::filesystem::path work_dir;   // sample and job files for the MIPS runs (empty: none)
};

// What the MIPS half needs of one configuration on one volume.
struct TargetJob {
    std::string config;     // TradeoffConfig::name
    std::string volume;
    std::filesystem::path sample_file, job_file;
    uint32_t light_phi = 0, light_theta = 0; // in the configuration's code
    uint32_t expected_fnv = 0;               // FNV-1a of the host's RGBA words over the sample
    size_t voxels = 0;
};

// Measures every configuration on the scene and appends one VolumeFigures10 to each result (in
// the order of `results`); when settings.work_dir is set, writes the MIPS sample and job files
// and appends what each run needs to `jobs`.  Throws Error on a library failure, or when the
// 8 + 8-bit variant does not reproduce the main library bit for bit on this volume.
void measure_volume(const Scene &scene, const TradeoffSettings &settings, std::vector<ConfigResult> &results,
                    std::vector<TargetJob> &jobs);

// PSNR in dB of two RGB8 images of the same size (infinity when identical).
double image_psnr(const std::vector<uint8_t> &a, const std::vector<uint8_t> &b);

} // namespace vsh
