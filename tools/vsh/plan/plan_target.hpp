// plan_target.hpp - a plan under qemu: the sample and plan job the runner reads, and its trace split into kernel and dispatch.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "crosscheck/crosscheck.hpp"
#include "crosscheck/crosscheck_target.hpp"

namespace vsh {

// Writes the words as a .vshn sample (nx = count, ny = nz = 1, big-endian) and the scene as a
// plan job (tools/crosscheck/job_format.h, "VXP1"), each replaced atomically.
void write_plan_job(const vsh_scene &scene, const std::vector<uint32_t> &words, const std::filesystem::path &sample_file,
                    const std::filesystem::path &job_file);

// The objects a plan's run is traced in: every kernel a plan can bind (kernel_*.o,
// plan_kernels.o) and the dispatch to them (plan.o: vsh_plan_shade, shader.o: vsh_shade).
const std::vector<std::string> &plan_kernel_objects();
const std::vector<std::string> &plan_dispatch_objects();

// The functions of the dispatch objects, by the names qemu's log gives their blocks.
std::set<std::string> dispatch_symbols(const Target &target);

// One traced run, its instructions split by symbol into the kernel's and the dispatch's.
struct PlanTrace {
    bool ran = false;
    std::string error;               // why the run failed or its checksum differs
    uint64_t units = 0;              // voxels
    uint64_t kernel = 0;             // instructions executed in the kernel objects
    uint64_t dispatch = 0;           // instructions in vsh_plan_shade / vsh_shade (per call, not per voxel)
    uint64_t multiplies = 0;         // multiply instructions executed, both
    std::string target_fnv;          // the runner's rgba_fnv
    double per_voxel() const { return units ? double(kernel) / double(units) : 0.0; }
};
// `family`: the plan family the host built, which the runner must report too (0: a plain run).
PlanTrace split_trace(const TargetRun &run, const std::set<std::string> &dispatch, uint32_t family = 0);

} // namespace vsh
