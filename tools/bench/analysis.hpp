// analysis.hpp - turning the measurements into the report: per-kernel rows, light-move totals, crossovers, targets.
#pragma once

#include <string>
#include <vector>

#include "accuracy.hpp"
#include "collector.hpp"
#include "registry.hpp"
#include "volpack_method.hpp"

namespace vsh::bench {

struct KernelRow {
    std::string volume, name, family, timed;
    Measured shade;               // per-voxel figures of "<volume>/shade/<name>"
    double fraction_of_floor = 0; // floor's median ns/voxel / this one's: the share of the floor's throughput
    double fraction_of_lookup_floor = 0; // the same against the lookup floor (two dependent loads per voxel)
    Accuracy accuracy;
};

struct MoveRow {
    std::string volume, name, family;
    Measured scenario;      // "<volume>/move36/<name>": seconds per scenario
    Measured one_move;      // "<volume>/set_light/<name>": seconds per light move
    int rebuilds = 0;       // table rebuilds in one scenario
    double model_s = 0;     // 36 x (one move + voxels x steady-state ns/voxel), from the medians
};

// total(N) per light move: rebuild + N t_rebuild for a per-light method against N t_never.
struct Crossover {
    std::string volume, per_light, never;
    double rebuild_s = 0;           // median set_light of per_light minus never's (offsets only)
    double per_light_ns = 0, never_ns = 0;
    bool exists = false;            // never is slower per voxel, so the rebuild pays off above n_star
    double n_star = 0, side = 0;    // voxels, and the side of a cube with that many
    size_t volume_voxels = 0;
    std::string verdict;            // one sentence
};

struct Target {
    std::string name;
    bool met = false;
    bool informative = false; // measured for context, not one of the targets
    std::string measured;
};

struct VolumeSummary {
    std::string label, source, dims, aspect;
    size_t voxels = 0, nonzero = 0;
    double quantization_rmse = 0, quantization_max = 0; // 8+8 codes, exact arithmetic
    VolpackAccuracy volpack;                            // 13-bit codes
    std::vector<std::string> notes;
};

struct Analysis {
    std::vector<VolumeSummary> volumes;
    std::vector<KernelRow> kernels;
    std::vector<MoveRow> moves;
    std::vector<Crossover> crossovers;
    std::vector<Target> targets;
};

struct VolumeInputs {
    const VolumeRun *run;
    const AccuracyReport *accuracy;
    VolpackAccuracy volpack;
    bool is_head; // the CT head (or its phantom stand-in): the light-move target is judged on it
};

Analysis analyse(const std::vector<VolumeInputs> &volumes, const Collector &collector);

const char *family_name(Family f);

} // namespace vsh::bench
