// cmd_tradeoff.cpp - `vsh tradeoff`: options, the volumes, the host and MIPS halves, the checks, the table, JSON and plot.
#include "cli/cmd_tradeoff.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/parse.hpp"
#include "base/progress.hpp"
#include "io/generate.hpp"
#include "io/shared_data.hpp"
#include "shading/scene.hpp"
#include "tradeoff/tradeoff_measure.hpp"
#include "tradeoff/tradeoff_report.hpp"
#include "tradeoff/tradeoff_target.hpp"

namespace vsh {
namespace {

std::vector<std::string> split_volumes(const std::string &text)
{
    std::vector<std::string> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ','))
        if (!item.empty()) {
            if (item != "sphere" && item != "phantom" && item != "cthead")
                throw Error("--volumes", "unknown volume '" + item + "' (known: sphere, phantom, cthead)");
            out.push_back(item);
        }
    return out;
}

// The paper's soft sphere at a third of the size (for --quick): R = 15, W = 8, centre 23.5.
Volume quick_sphere()
{
    Volume v("sphere48", 48, 48, 48, VSH_SCALAR_U8, {1, 1, 1});
    for (uint32_t z = 0; z < 48; ++z)
        for (uint32_t y = 0; y < 48; ++y)
            for (uint32_t x = 0; x < 48; ++x) {
                const double r = std::sqrt((x - 23.5) * (x - 23.5) + (y - 23.5) * (y - 23.5) + (z - 23.5) * (z - 23.5));
                const double t = std::min(1.0, std::max(0.0, (15.0 - r) / 8.0 + 0.5));
                v.set(v.index(x, y, z), int32_t(std::lround(255.0 * t)));
            }
    return v;
}

void write_text_file(const std::string &path, const std::string &text)
{
    AtomicFile file(path);
    {
        std::ofstream out(file.temp_path(), std::ios::trunc);
        if (!out)
            throw Error(path, "cannot create " + file.temp_path().string());
        out << text;
        out.close();
        if (!out)
            throw Error(path, "write failed (disk full?)");
    }
    file.commit();
}

// What --check holds the figures to: layouts of one (A, E) give the same bits, so the same
// errors; float shading of the exact normal is the reference itself; the 8+8-bit figures are
// the main library's (checked bit for bit while measuring).
std::vector<std::string> failed_invariants(const TradeoffRun &run)
{
    std::vector<std::string> fail;
    for (size_t v = 0; v < run.volumes.size(); ++v) {
        std::map<std::string, const ConfigResult *> first;
        for (const ConfigResult &r : run.results) {
            const VolumeFigures10 &f = r.volumes[v];
            if (std::isnan(f.rmse_nl))
                fail.push_back(run.volumes[v] + " " + r.config.name + ": RMSE not measured");
            if (r.config.family == "trad_float" && f.rmse_nl > 1e-6)
                fail.push_back(run.volumes[v] + " trad_float: RMSE " + std::to_string(f.rmse_nl) + " against its own formula");
            if (r.config.family != "spherical")
                continue;
            const std::string key = r.config.ops->name;
            if (!first.count(key)) {
                first[key] = &r;
                continue;
            }
            const VolumeFigures10 &g = first[key]->volumes[v];
            if (f.rmse_nl != g.rmse_nl || f.max_err_nl != g.max_err_nl || f.psnr_db != g.psnr_db)
                fail.push_back(run.volumes[v] + " " + r.config.name + ": errors differ from " + first[key]->config.name
                               + " (the layouts must give the same bits)");
        }
    }
    return fail;
}

} // namespace

CLI::App *add_tradeoff_command(CLI::App &app, TradeoffOptions &o)
{
    CLI::App *c = app.add_subcommand(
        "tradeoff", "What accuracy costs: every angle width (6..10 bits), entry width (8, 16), layout and the LUT, "
                    "the octahedral code and the float/fixed baselines - N.L error, image PSNR, host time, modelled "
                    "R3000 cycles, table bytes, multiplications - and the Pareto front");
    c->add_option("--volumes", o.volumes, "comma-separated: sphere, phantom, cthead (absent CT head: skipped)")
        ->capture_default_str();
    c->add_option("--shared", o.shared_dir, "shared folder holding data/cthead/ (default: $VSH_SHARED_DIR, else ../shared)");
    c->add_option("--light", o.light, "light direction X,Y,Z")->capture_default_str();
    c->add_flag("--two-sided", o.two_sided, "two-sided lighting (|N.L|)");
    c->add_flag("--quick", o.quick, "small run: a 48^3 sphere instead of the volumes, 3 runs, 128x128 renders");
    c->add_option("--runs", o.runs, "interleaved timing rounds (median per configuration)")->capture_default_str();
    c->add_option("--render-size", o.render_size, "render width = height for the PSNR")->capture_default_str();
    c->add_option("--trace-voxels", o.trace_voxels, "voxels of the MIPS trace sample")->capture_default_str();
    c->add_option("--cache-slices", o.cache_slices, "evenly spaced slices through the cache simulator (0: all)")
        ->capture_default_str();
    c->add_option("--miss-penalty", o.miss_penalty, "R3000 cycles per data-cache miss")->capture_default_str();
    c->add_flag("--no-octa", o.no_octa, "leave the octahedral 16-bit code out");
    c->add_flag("--no-target", o.no_target, "no qemu traces: no modelled R3000 cycles");
    c->add_flag("--check", o.check, "exit 1 when an invariant of the figures fails (layouts equal, float exact)");
    c->add_option("--jobs", o.jobs, "qemu runs at once")->capture_default_str();
    c->add_option("--build", o.build, "build folder holding the MIPS runners")->capture_default_str();
    c->add_option("--qemu", o.qemu, "qemu user-mode emulator for MIPS big-endian")->capture_default_str();
    c->add_flag("--json", o.json, "print JSON instead of the table");
    c->add_option("--json-file", o.json_file, "also write the JSON to this file");
    c->add_option("--plot", o.plot, "write the error-against-time plot (PNG)");
    return c;
}

void run_tradeoff(const TradeoffOptions &o)
{
    if (o.runs < 1 || o.runs > 1000)
        throw Error("--runs", "must be 1 .. 1000, got " + std::to_string(o.runs));
    if (o.render_size < 16 || o.render_size > 4096)
        throw Error("--render-size", "must be 16 .. 4096, got " + std::to_string(o.render_size));
    if (o.trace_voxels < 256 || o.trace_voxels > 262144)
        throw Error("--trace-voxels", "must be 256 .. 262144 (the runners' buffers), got " + std::to_string(o.trace_voxels));
    if (o.miss_penalty < 0 || o.miss_penalty > 1000)
        throw Error("--miss-penalty", "must be 0 .. 1000 cycles, got " + std::to_string(o.miss_penalty));
    if (o.jobs < 1 || o.jobs > 64)
        throw Error("--jobs", "must be 1 .. 64, got " + std::to_string(o.jobs));
    if (!o.plot.empty() && o.plot.size() < 5)
        throw Error("--plot", "needs a file name ending in .png, got '" + o.plot + "'");

    TradeoffSettings s;
    s.light = parse_vector(o.light, "--light");
    s.sides = o.two_sided ? VSH_TWO_SIDED : VSH_ONE_SIDED;
    s.runs = o.quick ? std::min(o.runs, 3) : o.runs;
    s.render_size = uint32_t(o.quick ? std::min(o.render_size, 128) : o.render_size);
    s.trace_voxels = o.quick ? std::min<size_t>(o.trace_voxels, 4096) : o.trace_voxels;
    s.cache_slices = o.cache_slices;
    const bool target = !o.no_target;
    if (target)
        s.work_dir = std::filesystem::path(o.build) / "tradeoff" / "work";

    TradeoffRun run;
    run.miss_penalty = o.miss_penalty;
    run.target = target;
    for (const TradeoffConfig &c : tradeoff_configs(!o.no_octa))
        run.results.push_back({c, 0, {}});
    run.notes.push_back("the reference light of a configuration is the direction of its own light code (each "
                        "angle width snaps the light to its grid); errors are over voxels with a non-zero gradient");
    std::vector<TargetJob> jobs;
    auto measure = [&](Volume v) {
        const Scene scene = make_scene(std::move(v));
        measure_volume(scene, s, run.results, jobs);
        run.volumes.push_back(scene.volume.name);
    };
    if (o.quick) {
        measure(quick_sphere());
    } else {
        for (const std::string &name : split_volumes(o.volumes)) {
            if (name == "cthead") {
                const std::filesystem::path ct = cthead_path(shared_dir(o.shared_dir));
                std::error_code ec;
                if (std::filesystem::is_regular_file(ct, ec))
                    measure(read_cthead(ct));
                else
                    run.notes.push_back("cthead: " + ct.string() + " not found; skipped");
            } else {
                measure(make_builtin(name, "--volumes"));
            }
        }
    }
    if (run.volumes.empty())
        throw Error("--volumes", "no volume was measured");
    run.headline = run.volumes.size() - 1;
    for (size_t i = 0; i < run.volumes.size(); ++i)
        if (run.volumes[i] == "cthead")
            run.headline = i;

    if (target) {
        TradeoffTarget t;
        t.build = o.build;
        t.qemu = o.qemu;
        t.jobs = o.jobs;
        t.model.miss_penalty = o.miss_penalty;
        progress("MIPS traces: " + std::to_string(jobs.size()) + " runs, " + std::to_string(o.jobs) + " at a time");
        run_tradeoff_target(t, jobs, run.results, run.notes);
    } else {
        run.notes.push_back("--no-target: no qemu traces, so no modelled R3000 cycles and no executed-multiplication "
                            "count for the table configurations");
    }
    mark_pareto(run.results);

    const nlohmann::json j = tradeoff_json(run);
    std::ostringstream text;
    print_tradeoff(run, text);
    if (o.json)
        std::cout << j.dump(2) << "\n";
    else
        std::cout << text.str();
    if (!o.json_file.empty())
        write_text_file(o.json_file, j.dump(2) + "\n");
    if (!o.plot.empty()) {
        write_tradeoff_plot(run, o.plot);
        progress("plot written: " + o.plot);
    }
    if (o.check) {
        std::vector<std::string> fail = failed_invariants(run);
        if (target)
            for (const ConfigResult &r : run.results)
                for (const VolumeFigures10 &f : r.volumes)
                    if (!f.target_matches)
                        fail.push_back(f.volume + " " + r.config.name + ": the MIPS run does not match the host");
        for (const std::string &f : fail)
            std::cerr << "vsh: tradeoff --check: " << f << "\n";
        if (!fail.empty())
            throw Error("tradeoff --check", std::to_string(fail.size()) + " invariant(s) failed");
        std::cerr << "[vsh] tradeoff --check: every invariant holds\n";
    }
}

} // namespace vsh
