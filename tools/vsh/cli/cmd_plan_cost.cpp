// cmd_plan_cost.cpp - `vsh plan-cost`: the scenes, host half then MIPS half, the cost table, the proof, the exit status.
#include "cli/cmd_plan_cost.hpp"

#include <deque>
#include <iostream>
#include <filesystem>
#include <optional>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/progress.hpp"
#include "cli/target_options.hpp"
#include "crosscheck/crosscheck_target.hpp"
#include "plan/plan_cost.hpp"
#include "plan/plan_proof.hpp"

extern "C" {
#include "../../crosscheck/job_format.h"
}

namespace vsh {
namespace {

void check_options(const PlanCostOptions &o)
{
    if (o.scenes.empty())
        throw Error("plan-cost", "give at least one scene file (for example tools/scenes/cost_*.json)");
    if (o.runs < 1 || o.runs > 1000)
        throw Error("--runs", "must be 1 .. 1000, got " + std::to_string(o.runs));
    if (o.trace_voxels < 1 || o.trace_voxels > XC_MAX_VOXELS)
        throw Error("--trace-voxels", "must be 1 .. " + std::to_string(XC_MAX_VOXELS) + " (the runner's buffers), got "
                                          + std::to_string(o.trace_voxels));
    check_jobs(o.jobs);
    if (o.prove && o.no_target)
        throw Error("--prove", "counts instructions on MIPS I: it cannot run with --no-target");
}

} // namespace

CLI::App *add_plan_cost_command(CLI::App &app, PlanCostOptions &o)
{
    CLI::App *c = app.add_subcommand(
        "plan-cost", "What each scene's shading plan costs: effects, multiplications per voxel (counted), MIPS I "
                     "instructions per voxel (qemu trace), host ns per voxel, table bytes, error against a float "
                     "reference with the same effects; host and MIPS output compared bit for bit");
    c->add_option("scenes", o.scenes, "scene files (JSON, see tools/vsh/scene/scene_json.hpp and tools/scenes/)")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_flag("--json", o.json, "print one JSON document (an array `scenes`, the checks) instead of the table");
    c->add_option("--json-file", o.json_file, "also write the JSON document to this file");
    c->add_flag("--prove", o.prove,
                "the instruction-count proof on MIPS I: the one-light diffuse plan = the plain kernel, a constant per "
                "added light, specular off = diffuse; prints 'N passed, N failed' (no timing)");
    c->add_option("--runs", o.runs, "timed host runs per scene (median)")->capture_default_str();
    c->add_option("--trace-voxels", o.trace_voxels, "voxels traced on MIPS I per scene (a uniform random sample)")
        ->capture_default_str();
    c->add_option("--shared", o.shared_dir,
                  "shared folder holding data/cthead/ (default: $VSH_SHARED_DIR, else ../shared)");
    add_target_options(c, o.jobs, o.build, o.cross, o.qemu);
    c->add_flag("--no-target", o.no_target, "host only: no MIPS instruction counts, no bit-identity check");
    return c;
}

void run_plan_cost(const PlanCostOptions &o)
{
    check_options(o);
    std::deque<SceneCost> costs;
    for (const std::string &f : o.scenes) {
        SceneFile s = read_scene(f);
        for (const SceneCost &c : costs)
            if (c.scene.name == s.name)
                throw Error(f, "scene name \"" + s.name + "\" is also " + c.scene.file.string()
                                   + "'s: names must differ (set \"name\")");
        costs.emplace_back().scene = std::move(s);
    }

    std::optional<Target> target;
    if (!o.no_target) // fails now, before the host half, if the runners are missing
        target.emplace(target_config(o.build, o.cross, o.qemu, o.jobs));

    progress("building the tables of every layout");
    const LayoutTables tables;
    PlanVolumes volumes(o.shared_dir);
    CostSetup setup;
    setup.runs = o.prove ? 0 : o.runs;
    setup.trace_voxels = o.trace_voxels;
    setup.target = target ? &*target : nullptr;
    setup.work_dir = target ? target->work_dir() / "plan" : std::filesystem::path(o.build) / "plan-cost";
    for (SceneCost &c : costs)
        measure_scene(c, volumes, tables, setup);

    std::optional<PlanProof> proof;
    if (o.prove)
        proof.emplace(costs, tables, *target, setup.work_dir);
    if (target) {
        target->run();
        const std::set<std::string> dispatch = dispatch_symbols(*target);
        finish_costs(costs, dispatch);
        if (proof)
            proof->finish(dispatch);
    }

    std::vector<std::pair<std::string, std::string>> checks = cost_checks(costs, target.has_value());
    if (proof)
        for (auto &c : proof->checks())
            checks.push_back(std::move(c));
    size_t passed = 0, failed = 0;
    std::string first;
    for (const auto &[what, why] : checks) {
        if (why.empty()) {
            ++passed;
        } else {
            ++failed;
            if (first.empty())
                first = what + ": " + why;
        }
    }

    nlohmann::ordered_json doc;
    doc["scenes"] = cost_json(costs, target.has_value());
    doc["target"] = target ? nlohmann::ordered_json(o.qemu + " -cpu 4Kc, MIPS I big-endian") : nlohmann::ordered_json(nullptr);
    if (proof)
        doc["proof"] = proof->json();
    doc["checks"] = nlohmann::ordered_json::array();
    for (const auto &[what, why] : checks)
        doc["checks"].push_back({{"check", what}, {"passed", why.empty()}, {"failure", why}});
    doc["passed"] = passed;
    doc["failed"] = failed;

    if (o.json) {
        std::cout << doc.dump(2) << "\n";
    } else {
        print_cost_table(std::cout, costs, target.has_value());
        if (proof) {
            std::cout << "\n== the proof: nothing is paid for what is not used\n";
            proof->print_runs(std::cout);
        }
        std::cout << "\n";
        for (const auto &[what, why] : checks)
            std::cout << (why.empty() ? "PASS " : "FAIL ") << what << (why.empty() ? "" : "\n     " + why) << "\n";
        std::cout << passed << " passed, " << failed << " failed\n";
    }
    std::cout.flush();
    if (!o.json_file.empty())
        write_file_atomically(o.json_file, doc.dump(2) + "\n");
    if (failed)
        throw Error("plan-cost", std::to_string(failed) + " check(s) FAILED; the first: " + first);
}

} // namespace vsh
