// plan_cost.cpp - the cost table's measurements on the host, its qemu runs, its checks, the text and JSON reports.
#include "plan/plan_cost.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <system_error>

#include "base/error.hpp"
#include "base/progress.hpp"
#include "base/text_table.hpp"

namespace vsh {
namespace {

std::string thousands(uint64_t v)
{
    std::string s = std::to_string(v);
    for (int i = int(s.size()) - 3; i > 0; i -= 3)
        s.insert(size_t(i), ",");
    return s;
}

std::string hex32(uint32_t v)
{
    char b[16];
    std::snprintf(b, sizeof b, "0x%08x", v);
    return b;
}

std::string label_of(const std::string &s)
{
    std::string out = s;
    for (char &c : out)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_')
            c = '_';
    return out;
}

} // namespace

void measure_scene(SceneCost &c, PlanVolumes &volumes, const LayoutTables &tables, const CostSetup &setup)
{
    const SceneFile &s = c.scene;
    const std::shared_ptr<const PlanVolume> pv = volumes.get(s);
    const size_t n = pv->packed.size();
    c.volume = pv->volume.name + " " + pv->volume.dims_string();
    c.voxels = n;
    const BuiltPlan plan(s, tables);
    c.effects = plan.plan().effects;
    c.family = plan.plan().family;
    c.lights = c.family == VSH_PLAN_AMBIENT ? 0 : plan.plan().n_lights; // lights the kernel shades
    c.plan_table_bytes = plan.plan_table_bytes();
    c.fg_table_bytes = plan.fg_table_bytes();

    progress(s.name + ": the plan (" + effects_string(c.effects) + ", " + family_name(c.family) + ") over "
             + std::to_string(n) + " voxels, counted and timed");
    std::vector<uint32_t> rgba(n), counted(n);
    plan.shade(pv->packed.data(), rgba.data(), n);
    vsh_mul_count = 0;
    plan.shade_counted(pv->packed.data(), counted.data(), n);
    c.mults_per_voxel = double(vsh_mul_count) / double(n);
    c.counted_matches = counted == rgba;
    if (setup.runs > 0) {
        std::vector<double> ns;
        for (int r = 0; r < setup.runs; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            plan.shade(pv->packed.data(), counted.data(), n);
            const auto t1 = std::chrono::steady_clock::now();
            ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / double(n));
        }
        c.host_ns = spread_of(ns);
    }

    progress(s.name + ": float reference with the same effects (GLM, double, exact gradients)");
    c.errors = compare_with_reference(s, *pv, plan.plan(), rgba);

    const std::vector<size_t> picked = choose_sample(n, setup.trace_voxels);
    c.sample.resize(picked.size());
    std::vector<uint32_t> out(picked.size());
    for (size_t j = 0; j < picked.size(); ++j) {
        c.sample[j] = pv->packed[picked[j]];
        out[j] = rgba[picked[j]];
    }
    c.sample_fnv = vsh_fnv1a_words(VSH_FNV_OFFSET, out.data(), out.size());

    if (setup.target) {
        const std::filesystem::path dir = setup.work_dir / label_of(s.name);
        std::error_code ec;
        std::filesystem::create_directories(dir, ec);
        if (ec)
            throw Error(dir.string(), "cannot create the work folder: " + ec.message());
        const std::filesystem::path sample = dir / "sample.vshn", job = dir / "plan.job";
        write_plan_job(plan.scene(), c.sample, sample, job);
        c.run.label = "plan " + label_of(s.name);
        c.run.units = c.sample.size();
        c.run.expected_key = "rgba_fnv";
        c.run.expected = c.sample_fnv;
        std::vector<std::string> objects = plan_kernel_objects();
        objects.insert(objects.end(), plan_dispatch_objects().begin(), plan_dispatch_objects().end());
        setup.target->plan_runner(c.run, {"plan", sample.string(), job.string()}, objects,
                                  double(c.sample.size()) * (10.0 + 40.0 * c.lights));
    }
}

void finish_costs(std::deque<SceneCost> &costs, const std::set<std::string> &dispatch)
{
    for (SceneCost &c : costs)
        if (c.run.planned)
            c.trace = split_trace(c.run, dispatch, c.family);
}

std::vector<std::pair<std::string, std::string>> cost_checks(const std::deque<SceneCost> &costs, bool target)
{
    std::vector<std::pair<std::string, std::string>> out;
    for (const SceneCost &c : costs) {
        const std::string who = c.scene.name + ": ";
        {
            std::string why;
            for (const std::string &f : c.errors.failures)
                why += (why.empty() ? "" : "; ") + f;
            char what[200];
            std::snprintf(what, sizeof what,
                          "within its error bound (every channel within B <= %u of the code oracle, max %u; RMSE %.4f <= "
                          "%.4f = floor %.4f + RMS B %.4f)",
                          c.errors.max_bound, c.errors.max_code_error, c.errors.rmse, c.errors.rmse_bound,
                          c.errors.floor_rmse, c.errors.bound_rms);
            out.emplace_back(who + what, why);
        }
        {
            std::string why;
            if (c.mults_per_voxel != 0.0)
                why = "counted " + fixed(c.mults_per_voxel, 4) + " multiplications per voxel";
            if (!c.counted_matches)
                why += std::string(why.empty() ? "" : "; ") + "the counted build's output differs from the plain build's";
            if (target && c.trace.ran && c.trace.multiplies != 0)
                why += std::string(why.empty() ? "" : "; ") + std::to_string(c.trace.multiplies)
                     + " multiply instructions executed on MIPS I";
            out.emplace_back(who + "no multiplication per voxel (counted on the host"
                                 + std::string(target ? ", executed on MIPS I" : "") + ")",
                             why);
        }
        if (target)
            out.emplace_back(who + "host plan = MIPS I plan under qemu, bit for bit (FNV-1a " + hex32(c.sample_fnv) + " of "
                                 + std::to_string(c.sample.size()) + " voxels)",
                             c.trace.error);
    }
    return out;
}

void print_cost_table(std::ostream &out, const std::deque<SceneCost> &costs, bool target)
{
    TextTable t({"scene", "effects", "kernel", "lights", "mults/voxel", "MIPS I insns/voxel", "host ns/voxel",
                 "table bytes", "RMSE", "bound", "host = qemu"});
    for (const SceneCost &c : costs) {
        const bool traced = target && c.trace.ran && c.trace.error.empty();
        t.add({c.scene.name, effects_string(c.effects), family_name(c.family), std::to_string(c.lights),
               fixed(c.mults_per_voxel, 0), traced ? fixed(c.trace.per_voxel(), 2) : "-",
               c.host_ns ? fixed(c.host_ns->median, 2) : "-", thousands(c.table_bytes()), fixed(c.errors.rmse, 3),
               fixed(c.errors.rmse_bound, 3), !target ? "-" : c.trace.error.empty() ? "yes" : "NO"});
    }
    t.print(out);
    if (costs.empty())
        return;
    out << "\nvolumes:";
    std::string last;
    for (const SceneCost &c : costs)
        if (c.volume != last) {
            out << (last.empty() ? " " : ", ") << c.volume;
            last = c.volume;
        }
    out << ".  MIPS I: kernel instructions per voxel over a sample of " << costs.front().sample.size()
        << " voxels (qemu-mips -cpu 4Kc dynamic trace; the call's dispatch, vsh_plan_shade and vsh_shade, is a "
           "constant per call, not per voxel).\n";
    out << "table bytes: the plan's tables plus the F/G tables the kernel reads (none for ambient only).  RMSE: RGB "
           "levels of 255 against the float reference with the same effects over the visible voxels; bound = the "
           "8+8-bit code floor's RMSE + the RMS of the derived per-voxel bound.\n";
}

nlohmann::ordered_json cost_json(const std::deque<SceneCost> &costs, bool target)
{
    nlohmann::ordered_json scenes = nlohmann::ordered_json::array();
    for (const SceneCost &c : costs) {
        const bool traced = target && c.trace.ran && c.trace.error.empty();
        nlohmann::ordered_json j;
        j["name"] = c.scene.name;
        j["file"] = c.scene.file.string();
        j["volume"] = c.volume;
        j["layout"] = vsh_layout_name(c.scene.layout);
        j["effects"] = effect_names(c.effects);
        j["family"] = family_name(c.family);
        j["lights"] = c.lights;
        j["voxels"] = c.voxels;
        j["mults_per_voxel"] = c.mults_per_voxel;
        j["mips_insns_per_voxel"] = traced ? nlohmann::ordered_json(c.trace.per_voxel()) : nlohmann::ordered_json(nullptr);
        j["mips_kernel_insns"] = traced ? nlohmann::ordered_json(c.trace.kernel) : nlohmann::ordered_json(nullptr);
        j["mips_dispatch_insns_per_call"] = traced ? nlohmann::ordered_json(c.trace.dispatch) : nlohmann::ordered_json(nullptr);
        j["mips_mults_executed"] = traced ? nlohmann::ordered_json(c.trace.multiplies) : nlohmann::ordered_json(nullptr);
        j["traced_voxels"] = c.sample.size();
        if (c.host_ns) {
            j["host_ns_per_voxel"] = c.host_ns->median;
            j["host_ns_per_voxel_range"] = {c.host_ns->min, c.host_ns->max};
            j["host_runs"] = c.host_ns->runs;
        } else {
            j["host_ns_per_voxel"] = nullptr;
        }
        j["table_bytes"] = c.table_bytes();
        j["plan_table_bytes"] = c.plan_table_bytes;
        j["fg_table_bytes"] = c.fg_table_bytes;
        j["rmse"] = c.errors.rmse;
        j["rmse_bound"] = c.errors.rmse_bound;
        j["floor_rmse"] = c.errors.floor_rmse;
        j["bound_rms"] = c.errors.bound_rms;
        j["max_code_error"] = c.errors.max_code_error;
        j["max_bound"] = c.errors.max_bound;
        j["visible_voxels"] = c.errors.visible;
        j["host_sample_fnv"] = hex32(c.sample_fnv);
        j["target_sample_fnv"] = target && !c.trace.target_fnv.empty() ? nlohmann::ordered_json(c.trace.target_fnv)
                                                                        : nlohmann::ordered_json(nullptr);
        j["bit_identical"] = target ? nlohmann::ordered_json(c.trace.error.empty()) : nlohmann::ordered_json(nullptr);
        scenes.push_back(std::move(j));
    }
    return scenes;
}

} // namespace vsh
