// crosscheck_cache.cpp - one call into the cache profiler per kernel, for the R3000 cache with 4- and 16-byte lines.
#include "crosscheck/crosscheck_cache.hpp"

#include <algorithm>

#include "base/progress.hpp"
#include "cachesim/cacheprof.hpp"

namespace vsh {

CacheMisses simulate_r3000_misses(const Scene &scene, const LightSetup &light, vsh_sides sides,
                                  const LayoutTables &tables, const std::vector<std::string> &kernels, uint32_t slices)
{
    CacheConfig r3000;
    r3000.size_bytes = 65536;
    r3000.line_bytes = 4;
    r3000.ways = 1;
    r3000.policy = WritePolicy::write_through_no_allocate;
    CacheConfig r3000_16 = r3000;
    r3000_16.line_bytes = 16;
    const std::vector<CacheConfig> caches = {r3000, r3000_16};
    const std::vector<Placement> placements = {Placement::naive, Placement::aligned, Placement::shipped};

    CacheMisses m;
    m.cache = r3000.describe();
    m.cache16 = r3000_16.describe();
    progress(scene.volume.name + ": data-cache simulation (" + m.cache + ")");
    const VolumeSample sample = sample_volume(scene, slices);
    m.sampling = sample.sampling();
    const std::vector<std::string> &known = cacheprof_layouts();
    for (const std::string &k : kernels) {
        if (std::find(known.begin(), known.end(), k) == known.end())
            continue;
        for (const ProfileRow &row : profile_layout(sample, k, light, 0, sides, tables, caches, placements)) {
            const bool b16 = row.cache.line_bytes == 16;
            std::map<std::string, double> &into = row.placement == Placement::naive     ? (b16 ? m.naive16 : m.naive)
                                                : row.placement == Placement::aligned ? (b16 ? m.aligned16 : m.aligned)
                                                                                      : (b16 ? m.shipped16 : m.shipped);
            into[k] = row.misses_per_voxel();
        }
    }
    return m;
}

} // namespace vsh
