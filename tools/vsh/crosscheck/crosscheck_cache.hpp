// crosscheck_cache.hpp - the data-cache misses of the cycle model, from issue 8's cache simulator (cacheprof).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "shading/layout_tables.hpp"
#include "shading/light_setup.hpp"
#include "shading/scene.hpp"

namespace vsh {

// Misses per voxel of each kernel in the R3000 port's data cache (port/r3000: 64 KiB direct-mapped,
// 4-byte lines, write-through without write-allocate), cold at the start, from the simulator's
// exact replay of the kernel's loads and stores over `slices` evenly spaced whole slices; and the
// same cache with 16-byte lines (an R3000A system configured for 4-word block refill).
struct CacheMisses {
    std::string cache;    // the simulated cache, described
    std::string cache16;  // the same with 16-byte lines
    std::string sampling; // which slices were shaded
    std::map<std::string, double> naive, aligned; // per kernel, per placement (cacheprof.hpp)
    std::map<std::string, double> naive16, aligned16; // the same with 16-byte lines
    std::map<std::string, double> shipped, shipped16; // the firmware's placement (port/vsh_placement.h's carving)
};

// Kernels the simulator has no traced build of are left out of the maps.
CacheMisses simulate_r3000_misses(const Scene &scene, const LightSetup &light, vsh_sides sides,
                                  const LayoutTables &tables, const std::vector<std::string> &kernels, uint32_t slices);

} // namespace vsh
