// cmd_crosscheck.cpp - `vsh crosscheck`: options, the volumes, host half then MIPS half, the report and the exit status.
#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>
#include <system_error>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/parse.hpp"
#include "base/progress.hpp"
#include "cli/commands.hpp"
#include "cli/target_options.hpp"
#include "crosscheck/crosscheck.hpp"
#include "crosscheck/crosscheck_report.hpp"
#include "crosscheck/crosscheck_target.hpp"
#include "io/generate.hpp"
#include "io/raw_io.hpp"
#include "io/shared_data.hpp"
#include "shading/kernels.hpp"

extern "C" {
#include "../../crosscheck/job_format.h"
}

namespace vsh {
namespace {

// 32^3: the smallest traced sample the harness accepts (unless the volume itself is smaller).
constexpr size_t min_trace_voxels = 32768;

std::vector<std::string> chosen_kernels(const CrosscheckOptions &o)
{
    const std::vector<std::string> &known = kernel_names();
    std::vector<std::string> out;
    if (o.kernels.empty()) {
        out = known;
    } else {
        for (const std::string &k : split_nonempty(o.kernels, ',')) {
            if (std::find(known.begin(), known.end(), k) == known.end()) {
                std::string list;
                for (const std::string &n : known)
                    list += (list.empty() ? "" : ", ") + n;
                throw Error("--kernels", "unknown kernel '" + k + "' (known: " + list + ")");
            }
            out.push_back(k);
        }
    }
    if (o.garbage)
        out.push_back("garbage");
    return out;
}

void check_options(const CrosscheckOptions &o)
{
    if (o.runs < 1)
        throw Error("--runs", "must be at least 1, got " + std::to_string(o.runs));
    if (o.trace_voxels < min_trace_voxels || o.trace_voxels > XC_MAX_VOXELS)
        throw Error("--trace-voxels", "must be " + std::to_string(min_trace_voxels) + " (32^3) .. "
                                          + std::to_string(XC_MAX_VOXELS) + " (the runners' buffers), got "
                                          + std::to_string(o.trace_voxels));
    if (o.miss_penalty < 0 || o.miss_penalty > 1000)
        throw Error("--miss-penalty", "must be 0 .. 1000 cycles, got " + std::to_string(o.miss_penalty));
    if (o.refill_word < 0 || o.refill_word > 1000)
        throw Error("--refill-word", "must be 0 .. 1000 cycles, got " + std::to_string(o.refill_word));
    check_jobs(o.jobs);
    for (const std::string &v : split_nonempty(o.volumes, ','))
        if (v != "sphere" && v != "phantom" && v != "cthead")
            throw Error("--volumes", "unknown volume '" + v + "' (known: sphere, phantom, cthead)");
}

} // namespace

CLI::App *add_crosscheck_command(CLI::App &app, CrosscheckOptions &o)
{
    CLI::App *c = app.add_subcommand(
        "crosscheck", "Every kernel three ways: multiplications counted / static (MIPS I object) / dynamic (qemu "
                      "trace), error against float, host time and modelled R3000 cycles, the paper's table 1");
    c->add_option("--volumes", o.volumes, "comma-separated built-in volumes: sphere, phantom, cthead (may be empty)")
        ->capture_default_str();
    c->add_option("--kernels", o.kernels, "comma-separated kernels (default: all of them)");
    c->add_option("--shared", o.shared_dir,
                  "shared folder holding data/cthead/ (default: $VSH_SHARED_DIR, else ../shared)");
    c->add_option("--raw", o.raw, "also check this raw volume (needs --dims and --type)");
    c->add_option_function<std::string>(
        "--max-voxels", [](const std::string &t) { set_max_voxels(parse_max_voxels(t, "--max-voxels")); },
        "most voxels an input volume may have (default: $VSH_MAX_VOXELS, else 1073741824 = 1024^3)");
    c->add_option("--dims", o.dims, "dimensions of --raw, NXxNYxNZ");
    c->add_option("--type", o.type, "sample type of --raw: u8, s8, u16, s16");
    c->add_option("--endian", o.endian, "byte order of --raw: little or big")->capture_default_str();
    c->add_option("--aspect", o.aspect, "voxel spacing of --raw, X:Y:Z")->capture_default_str();
    c->add_option("--light", o.light, "light direction X,Y,Z (any scale)")->capture_default_str();
    c->add_flag("--two-sided", o.two_sided, "two-sided lighting |N·L|");
    c->add_option("--runs", o.runs, "timed host runs per kernel (median and spread)")->capture_default_str();
    c->add_option("--trace-voxels", o.trace_voxels,
                  "voxels traced on MIPS I per kernel: a uniform random sample, at least 32^3")
        ->capture_default_str();
    c->add_option("--miss-penalty", o.miss_penalty, "R3000 data-cache miss penalty in cycles (an assumption)")
        ->capture_default_str();
    c->add_option("--refill-word", o.refill_word,
                  "cycles per further word of a 16-byte (4-word) block refill: such a miss costs "
                  "--miss-penalty + 3 x this (an assumption)")
        ->capture_default_str();
    c->add_option("--cache-slices", o.cache_slices,
                  "evenly spaced slices the data-cache simulator shades per volume (0: all)")
        ->capture_default_str();
    c->add_flag("--no-cache-sim", o.no_cache_sim,
                "no data-cache simulation: assume one miss per streamed input word instead");
    add_target_options(c, o.jobs, o.build, o.cross, o.qemu);
    c->add_flag("--no-target", o.no_target, "host half only: no static or dynamic count, no R3000 model");
    c->add_flag("--json", o.json, "print the figures as one JSON document instead of the tables");
    c->add_option("--json-file", o.json_file, "also write the JSON document to this file");
    c->add_flag("--self-test", o.self_test, "test the harness itself (counting methods, statistics, failure) and exit");
    c->add_flag("--garbage-kernel", o.garbage, "add a kernel that returns noise: the run must fail (for --self-test)")
        ->group("");
    return c;
}

void run_crosscheck(const CrosscheckOptions &o)
{
    if (o.self_test) {
        run_crosscheck_selftest(o);
        return;
    }
    check_options(o);
    const std::vector<std::string> kernels = chosen_kernels(o);
    const vsh_sides sides = o.two_sided ? VSH_TWO_SIDED : VSH_ONE_SIDED;
    const LightSetup light = make_light(parse_vector(o.light, "--light"), "--light");
    std::optional<Volume> raw = read_raw_option({o.raw, o.dims, o.type, o.endian, o.aspect, ""});

    TargetConfig tc = target_config(o.build, o.cross, o.qemu, o.jobs);
    tc.model.miss_penalty = o.miss_penalty;
    tc.model.refill_word = o.refill_word;
    std::optional<Target> target;
    if (!o.no_target)
        target.emplace(tc); // fails now, before the long host half, if the runners are missing

    progress("building the tables of every layout");
    const LayoutTables tables;
    HostSetup setup;
    setup.light = &light;
    setup.tables = &tables;
    setup.sides = sides;
    setup.runs = o.runs;
    setup.trace_voxels = o.trace_voxels;
    setup.kernels = kernels;
    setup.work_dir = target ? target->work_dir() : std::filesystem::path(o.build) / "crosscheck" / "work";
    setup.write_target_files = target.has_value();
    setup.cache_slices = o.cache_slices;
    setup.simulate_cache = !o.no_cache_sim && target.has_value();

    RunInfo info;
    info.light = &light;
    info.sides = sides;
    info.runs = o.runs;
    info.trace_voxels = o.trace_voxels;
    info.target = target.has_value();
    info.model = tc.model;

    std::vector<VolumeFigures> volumes;
    auto measure = [&](Volume v) { volumes.push_back(measure_host(make_scene(std::move(v)), setup)); };
    for (const std::string &name : split_nonempty(o.volumes, ',')) {
        if (name == "sphere") {
            progress("generating sphere");
            measure(make_sphere());
        } else if (name == "phantom") {
            progress("generating phantom");
            measure(make_phantom());
        } else if (name == "cthead") {
            const std::filesystem::path ct = cthead_path(shared_dir(o.shared_dir));
            std::error_code ec;
            if (std::filesystem::exists(ct, ec)) {
                progress("reading " + ct.string());
                measure(read_cthead(ct));
            } else {
                info.skipped.push_back("cthead: " + ct.string() + " not found; skipped (set --shared or VSH_SHARED_DIR)");
            }
        }
    }
    if (raw)
        measure(std::move(*raw));
    if (volumes.empty())
        throw Error("--volumes", "no volume to check (see --volumes and --raw)");

    SharedFigures shared;
    if (target) {
        for (VolumeFigures &v : volumes)
            target->plan_volume(v);
        target->plan_shared(shared, volumes.front(), tables, light, sides);
        target->run();
    }
    const std::vector<std::string> failures = failed_checks(volumes, shared, target.has_value());
    if (o.json)
        write_json(std::cout, info, volumes, shared, failures);
    else
        print_report(std::cout, info, volumes, shared, failures);
    std::cout.flush();
    if (!o.json_file.empty()) {
        std::ostringstream doc;
        write_json(doc, info, volumes, shared, failures);
        write_file_atomically(o.json_file, doc.str());
    }
    if (!failures.empty())
        throw Error("crosscheck", std::to_string(failures.size()) + " check(s) FAILED; the first: " + failures.front());
}

} // namespace vsh
