// tradeoff.hpp - what accuracy costs: the configurations measured by `vsh tradeoff`, their figures, and the Pareto front.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

extern "C" {
#include "../../variant/variant.h" // the variants' common interface (not an installed header)
}

namespace vsh {

// One way of shading: an A-bit spherical code with E-bit entries in one layout (the variant
// module, tools/variant/), the octahedral 16-bit code with the LUT, or a traditional baseline.
struct TradeoffConfig {
    std::string name;     // "a8e16_paper768", "octa16_lut", "trad_float", "trad_fixed"
    std::string family;   // "spherical", "octahedral", "trad_float", "trad_fixed"
    uint32_t angle_bits = 0; // per angle (spherical); per coordinate (octahedral); 0: no code (trad)
    uint32_t entry_bits = 0; // table entry bits; trad_float 32 (float), trad_fixed 16 (Q15 normal)
    std::string layout;      // "paper768", "paper128", "quarter", "lut"; "-" for trad
    const vshv_ops *ops = nullptr;             // spherical only
    const vshv_kernel_set *traced = nullptr;   // spherical only
    vshv_layout vlayout = VSHV_LAYOUT_LUT;     // spherical only
    bool paper = false;                        // the paper's choice: 8 + 8 bits, 16-bit entries, paper768
};

// Every spherical configuration the variant archive holds (A = 6..10, E = 8 and 16, all four
// layouts), then octa16_lut (when with_octa), trad_float and trad_fixed.
std::vector<TradeoffConfig> tradeoff_configs(bool with_octa);
// The ops of configuration "a<A>e<E>", nullptr if the archive has none.
const vshv_ops *variant_ops(uint32_t angle_bits, uint32_t entry_bits);
const vshv_kernel_set *variant_traced(uint32_t angle_bits, uint32_t entry_bits);

constexpr double not_measured = std::numeric_limits<double>::quiet_NaN();

// One configuration on one volume.
struct VolumeFigures10 {
    std::string volume;
    double rmse_nl = 0.0, max_err_nl = 0.0; // N.L against float shading of the exact normal
    double psnr_db = 0.0;                   // rendered image against the float render
    double host_ns = 0.0;                   // median of interleaved runs, thread CPU ns per voxel
    double host_ns_min = 0.0, host_ns_max = 0.0;
    double host_wall_ns = 0.0;              // median wall-clock ns per voxel of the same runs (JSON only)
    double mults_per_voxel = not_measured;  // counted (trad) or executed in the MIPS trace
    std::string mults_source;               // "counted", "MIPS trace"
    double core_cycles = not_measured;      // modelled R3000 cycles per voxel without misses
    double misses_per_voxel = not_measured; // simulated 64 KiB direct-mapped data cache, naive placement
    double misses_aligned = not_measured;
    double r3000_cycles = not_measured;     // core + misses x penalty
    bool target_matches = false;            // qemu's output checksum = the host's
    bool pareto_r3000 = false, pareto_host = false;
};

struct ConfigResult {
    TradeoffConfig config;
    uint64_t table_bytes = 0; // what the kernel reads besides voxels and the material table
    std::vector<VolumeFigures10> volumes;
};

// A point of a two-criteria minimisation.
struct ParetoPoint {
    double cost = 0.0, error = 0.0;
};
// For each point: true when no other point is at most as costly and at most as wrong and better
// in one of the two.  Points with a NaN coordinate are never on the front and dominate nothing.
std::vector<bool> pareto_front(const std::vector<ParetoPoint> &points);

// Sets pareto_r3000 (modelled R3000 cycles, RMSE N.L) and pareto_host (host ns, RMSE N.L) of
// every configuration's figures, volume by volume.
void mark_pareto(std::vector<ConfigResult> &results);

} // namespace vsh
