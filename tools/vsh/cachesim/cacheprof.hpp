// cacheprof.hpp - the cache profiler's core: regions of a kernel's memory, arena placements, simulator banks fed by the traced kernels.
//
// A traced kernel (volshade/tracemem.h) reports each load and store with its host address.  The
// profiler classifies it by host address range into a region (packed voxels, N.L tables, LUT,
// quarter's fold table, material table, output), turns (region, offset in region) into an address of a simulated arena
// laid out by a placement, and feeds that to every cache simulator at once - the trace is never
// stored.  Host addresses never reach a simulator, so results do not depend on the host's malloc.
//
// Placements (per simulated cache; W = the cache's way size = size / ways):
//   naive    one arena, regions back to back in the order a simple program allocates them:
//            tables (or LUT), material table, voxels, output, each 64-byte aligned.  The voxel
//            stream is far larger than the cache and sweeps every set.
//   aligned  material table at a way boundary, tables right after it; the streams confined to the
//            sets neither uses: the window [footprint, W), or the last 1 KiB of the way (a quarter
//            of it for ways under 4 KiB) when the footprint leaves less.  Voxels and output each
//            get a power-of-two chunk of half the window (at least 64 B), and chunk k of a stream
//            lies at k * W past the stream's origin - a coloured layout: shading span by span,
//            the spans' voxel and output words never map onto a table line.
//   shipped  the R3000 firmware's carving (tools/firmware/demo_main.c): the same rule
//            (port/vsh_placement.h) computed by the functions the firmware calls - tables at a
//            way boundary, the material table at the next address at set offset -R, the
//            streams in the same window relative to the tables.  A translation of aligned by
//            -R in set space, so a cold cache misses exactly as often on both.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cachesim/cache_sim.hpp"
#include "cachesim/cacheprof_trace.hpp"
#include "shading/layout_tables.hpp"
#include "shading/light_setup.hpp"
#include "shading/scene.hpp"

namespace vsh {

// folds: the tuned quarter loop's constant row-fold table (3,068 B), placed right after the tables.
enum class Region : uint8_t { voxels, tables, lut, folds, materials, output, other };
constexpr size_t region_count = 7;
const char *region_name(Region region); // "voxels", "tables", "lut", "folds", "materials", "output", "other"
inline size_t index_of(Region r) { return static_cast<size_t>(r); }
// Regions that stay resident if they fit (tables, lut, folds, materials), as opposed to the streams.
bool is_resident(Region region);

enum class Placement : uint8_t { naive, aligned, shipped };
const char *placement_name(Placement placement);
Placement parse_placement(const std::string &text, const std::string &option); // naive | aligned | shipped

using RegionBytes = std::array<uint64_t, region_count>;

// The simulated address of every (region, offset) for one placement and one cache.
class ArenaLayout {
public:
    ArenaLayout(Placement placement, const CacheConfig &cache, const RegionBytes &bytes);

    uint64_t address(Region region, uint64_t offset) const
    {
        const Part &p = parts_[index_of(region)];
        if (p.chunk_shift == 0)
            return p.base + offset;
        return p.base + ((offset >> p.chunk_shift) << p.stride_shift) + (offset & ((uint64_t{1} << p.chunk_shift) - 1));
    }
    // "materials @0, tables @2112, streams in [35456, 65536) of each 65536 B, 16384 B chunks".
    const std::string &describe() const { return description_; }
    // The stream window within a way (aligned; for naive, the whole way).
    uint64_t window_begin() const { return window_begin_; }
    uint64_t window_end() const { return window_end_; }

private:
    struct Part {
        uint64_t base = 0;
        uint32_t chunk_shift = 0; // 0: contiguous
        uint32_t stride_shift = 0;
    };
    std::array<Part, region_count> parts_{};
    uint64_t window_begin_ = 0, window_end_ = 0;
    std::string description_;
};

struct RegionCounts {
    uint64_t loads = 0, stores = 0;
    uint64_t load_misses = 0, store_misses = 0;
    uint64_t fills = 0, writebacks = 0;
    uint64_t accesses() const { return loads + stores; }
};

// Host memory of one kernel run: where each region starts and how many bytes it has (0: unused).
struct KernelMemory {
    std::array<const void *, region_count> base{};
    RegionBytes bytes{};
};

// Every simulated cache of a run, in every placement, fed at once from the trace.
class SimulatorBank final : public TraceSink {
public:
    struct Sim {
        Placement placement;
        CacheSim cache;
        ArenaLayout layout;
        std::array<RegionCounts, region_count> counts{};
    };

    SimulatorBank(const KernelMemory &memory, const std::vector<CacheConfig> &caches,
                  const std::vector<Placement> &placements);
    void access(const void *address, uint32_t bytes, bool is_write) override;

    const std::vector<Sim> &sims() const { return sims_; }
    // Distinct lines of `line_bytes` (4, 16 or 64) of the resident regions that were touched.
    uint64_t lines_touched(uint32_t line_bytes) const;
    uint64_t lines_touched(Region region, uint32_t line_bytes) const;
    uint64_t accesses() const { return accesses_; }
    uint64_t other_accesses() const { return other_; }

private:
    struct Range {
        uintptr_t begin = 0, end = 0;
        Region region = Region::other;
    };
    static constexpr std::array<uint32_t, 3> touch_lines{4, 16, 64};
    std::vector<Range> ranges_;
    size_t last_ = 0;
    std::vector<Sim> sims_;
    std::array<std::array<std::vector<uint64_t>, touch_lines.size()>, region_count> touched_{};
    uint64_t accesses_ = 0, other_ = 0;
};

// Cycles per voxel = base cycles of the layout's kernel + misses per voxel * the penalty of one
// line fill.  A fill of a one-word line costs miss_penalty; a multi-word block refill (an R3000A
// system configured for 4-word D-cache refill) delivers the first word after miss_penalty and each
// further word refill_word cycles later, and the CPU waits for the whole line: 16-byte lines cost
// miss_penalty + 3 * refill_word.  Both are stated assumptions (no classic system's figures are
// confirmed: a few to about 10 cycles).
struct CycleModel {
    double miss_penalty = 6.0;
    double refill_word = 1.0;
    std::map<std::string, double> base; // per layout name
    double base_of(const std::string &layout) const;
    double fill_penalty(uint32_t line_bytes) const
    {
        return miss_penalty + (line_bytes > 4 ? double(line_bytes / 4 - 1) * refill_word : 0.0);
    }
};

// The documented defaults (MIPS I cycles per voxel with no miss; see cmd_cacheprof.cpp's help).
std::map<std::string, double> default_base_cycles();
// "paper128=46,quarter=62.5": overrides on top of `into`; throws Error(option, ...) on a bad item.
void parse_base_cycles(const std::string &text, const std::string &option, std::map<std::string, double> &into);

// "paper768", "paper128", "quarter", "lut", "lut_levels" (lut with its level table), "trad_fixed", "trad_float".
const std::vector<std::string> &cacheprof_layouts();

// What every layout shades for one volume: the sampled voxels in each kernel's input format
// (contiguous, slice after slice) and the material tables.
struct VolumeSample {
    std::string name, dims;
    uint64_t volume_voxels = 0;
    std::vector<uint32_t> slices; // z of each sampled slice, in order
    std::vector<uint32_t> packed;
    std::vector<vsh_trad_voxel> trad_fixed;
    std::vector<vsh_float_voxel> trad_float;
    uint32_t n_materials = 0;
    std::vector<uint32_t> material_table;
    std::vector<vsh_trad_material> trad_materials;
    std::vector<vsh_trad_float_material> float_materials;
    size_t voxels() const { return packed.size(); }
    std::string sampling() const; // "all 113 slices" or "8 of 113 slices (z = 6, 20, ...)"
};

// Normalizes the scene (integer encoder) and builds the trad normals; `slices` 0 = every slice,
// else that many evenly spaced slices (every voxel of each).
VolumeSample sample_volume(const Scene &scene, uint32_t slices);

// One row of results: one layout, light, placement and cache.
struct ProfileRow {
    std::string volume;
    size_t light_index = 0;
    vsh_light light{};
    std::string layout;
    Placement placement = Placement::naive;
    CacheConfig cache;
    std::string arena;
    uint64_t table_bytes = 0, material_bytes = 0, voxel_bytes = 0; // voxel_bytes per voxel
    uint64_t voxels = 0;
    uint64_t lines_touched = 0; // resident regions, at the cache's line size
    std::array<RegionCounts, region_count> regions{};

    uint64_t accesses() const;
    uint64_t misses() const;        // line fills: what stalls an in-order CPU
    uint64_t write_arounds() const; // stores that missed a no-allocate cache (to memory, no stall)
    uint64_t writebacks() const;
    double per_voxel(uint64_t count) const { return voxels ? double(count) / double(voxels) : 0.0; }
    double misses_per_voxel() const { return per_voxel(misses()); }
    double miss_rate() const { return accesses() ? double(misses()) / double(accesses()) : 0.0; }
    double cycles_per_voxel(const CycleModel &model) const
    {
        return model.base_of(layout) + misses_per_voxel() * model.fill_penalty(cache.line_bytes);
    }
};

// Shades the whole sample with the traced build of `layout`'s kernel under `light`, through every
// cache in every placement.  Returns one row per (placement, cache), in the bank's order.
std::vector<ProfileRow> profile_layout(const VolumeSample &sample, const std::string &layout, const LightSetup &light,
                                       size_t light_index, vsh_sides sides, const LayoutTables &tables,
                                       const std::vector<CacheConfig> &caches, const std::vector<Placement> &placements);

} // namespace vsh
