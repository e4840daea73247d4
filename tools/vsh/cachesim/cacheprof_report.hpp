// cacheprof_report.hpp - the cache profiler's outputs: means over lights, text tables, the JSON document and the plot.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cachesim/cacheprof.hpp"

namespace vsh {

// The simulated caches of `vsh cacheprof`: R3000-style direct-mapped write-through no-allocate
// with 4 and 16 B lines x 16, 32, 64, 128, 256 KiB, then a modern 32 KiB 8-way 64 B write-back L1.
std::vector<CacheConfig> cacheprof_caches();
// "R3000-style" for the write-through direct-mapped ones, "modern L1" for the other.
std::string cache_family(const CacheConfig &cache);

// One (volume, layout, placement, cache) over every light: means of the per-voxel figures.
struct ProfileSummary {
    std::string volume, layout;
    Placement placement = Placement::naive;
    CacheConfig cache;
    std::string arena;
    uint64_t table_bytes = 0, material_bytes = 0, voxel_bytes = 0, voxels = 0;
    size_t lights = 0;
    double lines_touched = 0, accesses = 0, misses = 0, min_misses = 0, max_misses = 0;
    double miss_rate = 0, write_arounds = 0, writebacks = 0; // per voxel except miss_rate
    std::array<double, region_count> region_misses{};         // per voxel

    double cycles(const CycleModel &m) const { return m.base_of(layout) + misses * m.fill_penalty(cache.line_bytes); }
    bool fits() const { return table_bytes + material_bytes <= cache.size_bytes; }
};

// Groups rows by (volume, layout, placement, cache), in first-seen order.
std::vector<ProfileSummary> summarize(const std::vector<ProfileRow> &rows);

struct ReportContext {
    CycleModel model;
    std::string sides;                     // "one-sided max(0, N·L)"
    std::vector<std::string> light_lines;  // one description per light
    std::vector<const VolumeSample *> samples;
};

// The text report: per volume an overview of misses/voxel by cache, one table per cache, and the
// 64 KiB direct-mapped cache-budget table.
void print_report(std::ostream &out, const ReportContext &ctx, const std::vector<ProfileSummary> &summary);

// The same as one JSON document: setup, every row ("results") and the means over lights ("summary").
nlohmann::json report_json(const ReportContext &ctx, const std::vector<ProfileRow> &rows,
                           const std::vector<ProfileSummary> &summary, const nlohmann::json &lights);

// Misses/voxel against cache size (log2 x) for the direct-mapped caches: one panel per volume and
// line size, one curve per layout (solid naive, dashed aligned).
void write_cacheprof_plot(const std::string &path, const ReportContext &ctx, const std::vector<ProfileSummary> &summary);

} // namespace vsh
