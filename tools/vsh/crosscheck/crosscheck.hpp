// crosscheck.hpp - the cross-check's figures for every kernel and volume, and its host half (counted, errors, times).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "base/stats.hpp"
#include "mips/mips_static.hpp"
#include "mips/mips_trace.hpp"
#include "mips/r3000_model.hpp"
#include "shading/layout_tables.hpp"
#include "shading/light_setup.hpp"
#include "shading/scene.hpp"

namespace vsh {

// Error of one quantity against the float reference, over the voxels with a non-zero exact gradient.
struct Fidelity {
    double rmse = 0.0, max = 0.0, mse = 0.0;
    double psnr_db = 0.0;              // 10 log10(full_scale^2 / MSE)
    double e_signal_percent = 0.0;         // 100 MSE / mean(reference^2)
    double e_full_scale_percent = 0.0;     // 100 MSE / full_scale^2
    double e_rms_signal_percent = 0.0;     // 100 RMSE / rms(reference)
    double e_rms_full_scale_percent = 0.0; // 100 RMSE / full_scale
    size_t samples = 0;
};

// full_scale: 1 for N·L, 255 for an RGB8 channel.
Fidelity make_fidelity(const ErrorStats &e, double reference_mean_square, double full_scale);
double mean_square_nl(const std::vector<double> &ref, const std::vector<uint8_t> &mask);
double mean_square_rgb(const std::vector<uint32_t> &ref, const std::vector<uint8_t> &mask);

// Median and spread of repeated measurements (quartiles by linear interpolation).
struct Spread {
    double median = 0.0, min = 0.0, max = 0.0, q1 = 0.0, q3 = 0.0;
    int runs = 0;
};
Spread spread_of(std::vector<double> samples);

// One traced run of a MIPS runner under qemu and what it reported.
struct TargetRun {
    bool planned = false, ran = false;
    std::string label;
    uint64_t units = 0;       // what the counts are divided by: voxels, table entries, or 1
    TraceCounts trace;
    std::map<std::string, std::string> report; // the runner's "xc KEY VALUE" lines
    std::string expected_key; // the checksum the host computed, to compare with report[key]
    uint32_t expected = 0;
    std::string error;        // why the run failed, empty if it did not
    double seconds = 0.0;
    double per_unit(uint64_t v) const { return units ? double(v) / double(units) : 0.0; }
};

struct KernelFigures {
    std::string name;
    std::optional<uint64_t> stated; // multiplications per voxel its header states (trad.h, host.h, shade.h)
    uint64_t counted_total = 0;     // vsh_mul_count over the whole volume (counted build)
    double mults_counted = 0.0;     // per voxel
    bool counted_matches_plain = true;
    Fidelity nl, rgb;
    Spread host_ns;                 // ns per voxel
    uint32_t sample_fnv = 0;        // host output over the traced sample
    std::vector<std::string> notes;

    // Target side (crosscheck_target.cpp).
    bool has_target = false;
    std::string object;             // the MIPS object the static count reads
    std::optional<StaticObject> static_count;
    TargetRun dynamic;              // the kernel once over the sample
    double input_words = 0.0;       // words of voxel input per voxel (streamed-miss estimate)
    // Data-cache misses per voxel from the cache simulator (crosscheck_cache.hpp), per placement.
    std::optional<double> misses_naive, misses_aligned;
    std::optional<double> misses16_naive, misses16_aligned; // the same cache with 16-byte lines
    std::optional<double> misses_shipped, misses16_shipped; // the R3000 firmware's placement (cacheprof.hpp)
};

struct VolumeFigures {
    std::string name, dims;
    size_t voxels = 0, nonzero = 0;
    size_t traced = 0;              // voxels in the traced sample
    uint32_t materials = 0;
    std::vector<vsh_material> material_defs;
    Fidelity floor_nl, floor_rgb;
    // The floor with N·L also rounded to the material table's 2^VSH_OPT_NL_BITS + 1 levels, as
    // every table kernel rounds it before the colour: the RGB a table kernel can reach at best.
    Fidelity levels_nl, levels_rgb;
    std::vector<KernelFigures> kernels;
    std::string cache16;               // the same cache with 16-byte lines
    std::string cache, cache_sampling; // the simulated data cache, and what it was fed (empty: not run)
    std::filesystem::path sample_file, job_file;             // the traced sample
    std::filesystem::path setup_sample_file, setup_job_file; // one voxel: light moves, material tables
    // Once per volume (its materials): the table kernels' material table, trad_fixed's constants.
    TargetRun material_table, trad_materials;
};

// Table building and light moves: the same for every volume.
struct TableBuild {
    std::string layout;
    uint64_t entries = 0, bytes = 0;
    uint64_t static_mults = 0;   // multiply instructions in tables.o + trig.o
    TargetRun run;
};
struct LightMove {
    std::string kernel;
    std::string what;            // the call a light move is, or why it is not traced
    uint64_t static_mults = 0;   // multiply instructions in the objects the light move runs
    std::string objects;
    TargetRun run;
};
struct SharedFigures {
    std::vector<TableBuild> tables;
    std::vector<LightMove> light_moves;
    uint64_t material_static_mults = 0, trad_material_static_mults = 0;
};

// What every volume is measured with.
struct HostSetup {
    const LightSetup *light = nullptr;
    const LayoutTables *tables = nullptr;
    vsh_sides sides = VSH_ONE_SIDED;
    int runs = 11;
    size_t trace_voxels = 65536;
    std::vector<std::string> kernels;    // names, in order (kernels.hpp, plus "garbage" on request)
    std::filesystem::path work_dir;      // sample and job files go to work_dir/<volume>/
    bool write_target_files = true;
    uint32_t cache_slices = 8;           // slices the cache simulator shades (0: all)
    bool simulate_cache = true;
};

// The kernels the harness knows the stated count of; others get only mutual agreement.
std::optional<uint64_t> stated_multiplications(const std::string &kernel);

// A uniform random sample of m of n indices (all when m >= n), sorted, from a fixed seed.
std::vector<size_t> choose_sample(size_t n, size_t m);

// The host half on one volume: reference and floor, every kernel counted, timed, compared;
// the traced sample and the runners' job files written.
VolumeFigures measure_host(const Scene &scene, const HostSetup &setup);

// Every check the harness makes, as failure messages (empty: all passed).  `target` says whether
// the MIPS side ran.
std::vector<std::string> failed_checks(const std::vector<VolumeFigures> &volumes, const SharedFigures &shared,
                                       bool target);

// Why one MIPS run failed (it did not run, or its output checksum is not the host's), if it did.
std::optional<std::string> run_failure(const TargetRun &run);

// Agreement of the three multiplication counts of one kernel: "yes", or what differs.
std::string count_agreement(const KernelFigures &k, const VolumeFigures &v);

constexpr double floor_tolerance = 1.05;

} // namespace vsh
