// plan_cost.hpp - what a scene's plan costs: counted multiplications, MIPS I instructions, host time, table bytes, error.
#pragma once

#include <deque>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "crosscheck/crosscheck.hpp"
#include "crosscheck/crosscheck_target.hpp"
#include "plan/plan_reference.hpp"
#include "plan/plan_scene.hpp"
#include "plan/plan_target.hpp"
#include "scene/scene_json.hpp"
#include "shading/layout_tables.hpp"

namespace vsh {

struct CostSetup {
    int runs = 11;                  // timed host runs (0: not timed)
    size_t trace_voxels = 65536;    // the traced sample
    Target *target = nullptr;       // nullptr: host only
    std::filesystem::path work_dir; // sample and job files go to work_dir/<scene>/
};

struct SceneCost {
    SceneFile scene;
    std::string volume;             // name and size
    uint32_t effects = 0;           // in use (plan.effects)
    vsh_plan_kernel family = VSH_PLAN_AMBIENT;
    uint32_t lights = 0;            // lights the plan shades
    size_t voxels = 0;
    double mults_per_voxel = 0.0;   // vsh_plan_shade_counted over the whole volume
    bool counted_matches = true;    // the counted build's output is the plain build's
    std::optional<Spread> host_ns;  // ns per voxel of vsh_plan_shade over the whole volume
    size_t plan_table_bytes = 0, fg_table_bytes = 0;
    PlanErrors errors;
    std::vector<uint32_t> sample;   // the traced voxels (packed words)
    uint32_t sample_fnv = 0;        // the host's output over them
    TargetRun run;                  // the plan under qemu
    PlanTrace trace;                // filled by finish_costs
    size_t table_bytes() const { return plan_table_bytes + fg_table_bytes; }
};

// The host half of one scene (plan, counted build, timing, reference); with a target, writes the
// sample and job and plans the qemu run.
void measure_scene(SceneCost &cost, PlanVolumes &volumes, const LayoutTables &tables, const CostSetup &setup);

// After Target::run(): each scene's trace split into kernel and dispatch.
void finish_costs(std::deque<SceneCost> &costs, const std::set<std::string> &dispatch);

// Every check the cost table makes (bit identity host/qemu, error bounds, no multiplication), as
// (description, failure or empty) pairs in order.
std::vector<std::pair<std::string, std::string>> cost_checks(const std::deque<SceneCost> &costs, bool target);

void print_cost_table(std::ostream &out, const std::deque<SceneCost> &costs, bool target);
nlohmann::ordered_json cost_json(const std::deque<SceneCost> &costs, bool target);

} // namespace vsh
