// cmd_plan_cost.hpp - `vsh plan-cost SCENE...`: its options, how it registers with CLI11, how it runs.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace vsh {

struct PlanCostOptions {
    std::vector<std::string> scenes; // scene files (scene_json.hpp)
    bool json = false;
    std::string json_file;
    bool prove = false;              // the instruction-count proof (plan_proof.hpp), for make check
    int runs = 11;                   // timed host runs per scene (none with --prove)
    size_t trace_voxels = 65536;
    std::string shared_dir;          // empty: $VSH_SHARED_DIR, else ../shared
    int jobs = 2;
    std::string build = "build";
    std::string cross = "mips-linux-gnu-";
    std::string qemu = "qemu-mips";
    bool no_target = false;
};

CLI::App *add_plan_cost_command(CLI::App &app, PlanCostOptions &options);
void run_plan_cost(const PlanCostOptions &options);

} // namespace vsh
