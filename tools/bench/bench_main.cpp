// bench_main.cpp - `bench`: every kernel, VolPack and the floor timed side by side on the sphere and the CT head; summary and JSON.
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <memory>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <benchmark/benchmark.h>

#include "accuracy.hpp"
#include "cli_main.hpp"
#include "analysis.hpp"
#include "collector.hpp"
#include "base/error.hpp"
#include "shading/layout_tables.hpp"
#include "light_path.hpp"
#include "progress_line.hpp"
#include "registry.hpp"
#include "report.hpp"
#include "results_json.hpp"
#include "base/text_table.hpp"
#include "volpack_method.hpp"

namespace vsh::bench {
namespace {

struct Options {
    std::string json = "build/bench/results.json";
    std::string shared;
    std::string simd_report;
    std::string build = "bench and library compiled with -O2 (no -march)";
    std::string volumes = "sphere,head";
    Plan plan;
    bool quick = false;
};

std::string read_text(const std::string &path)
{
    if (path.empty())
        return {};
    std::ifstream in(path);
    if (!in)
        throw Error(path, "cannot read the SIMD report");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string describe_light(const LightSetup &l)
{
    return "towards (" + fixed(l.requested.x, 3) + ", " + fixed(l.requested.y, 3) + ", " + fixed(l.requested.z, 3) +
           ") -> codes phi " + std::to_string(l.light.phi) + ", theta " + std::to_string(l.light.theta) +
           ", exact grid direction (" + fixed(l.grid.x, 4) + ", " + fixed(l.grid.y, 4) + ", " + fixed(l.grid.z, 4) +
           ") used by every method and the reference; one-sided max(0, N·L)";
}

int run(const Options &o)
{
    bool want_sphere = false, want_head = false;
    {
        std::istringstream in(o.volumes);
        std::string item;
        while (std::getline(in, item, ','))
            if (item == "sphere")
                want_sphere = true;
            else if (item == "head")
                want_head = true;
            else if (!item.empty())
                throw Error("--volumes", "unknown volume '" + item + "' (known: sphere, head)");
    }
    Plan plan = o.plan;
    if (o.quick) {
        plan.repetitions = 2;
        plan.min_time = 0.01;
        plan.move_repetitions = 2;
    }
    if (plan.repetitions < 2 || plan.move_repetitions < 2)
        throw Error("--repetitions", "at least 2 repetitions are needed for a spread");

    const LightSetup headline = headline_light();
    const std::vector<LightSetup> path = light_path();

    // Held by pointer: the methods keep references to their volume.
    std::vector<std::unique_ptr<BenchVolume>> volumes;
    if (want_sphere)
        volumes.push_back(std::make_unique<BenchVolume>(load_sphere(headline)));
    if (want_head)
        volumes.push_back(std::make_unique<BenchVolume>(load_head(shared_folder(o.shared), headline)));
    if (volumes.empty())
        throw Error("--volumes", "no volume selected");

    progress_line("building the tables of every layout");
    const LayoutTables tables;

    std::vector<VolumeRun> runs(volumes.size());
    std::vector<std::shared_ptr<VolpackVolume>> vp_volumes;
    std::vector<AccuracyReport> accuracy(volumes.size());
    std::vector<VolumeInputs> inputs;
    for (size_t i = 0; i < volumes.size(); ++i) {
        VolumeRun &r = runs[i];
        const BenchVolume &v = *volumes[i];
        r.volume = &v;
        r.rgba.assign(v.voxels(), 0);
        r.methods = make_volshade_methods(v, tables);
        progress_line(v.label + ": VolPack normal codes (vpNormalIndex) and contexts");
        vp_volumes.push_back(make_volpack_volume(v));
        r.methods.push_back(make_volpack_method(vp_volumes.back(), false));
        r.methods.push_back(make_volpack_method(vp_volumes.back(), true));
        accuracy[i] = measure_accuracy(r, headline);
        inputs.push_back({&r, &accuracy[i], volpack_accuracy(*vp_volumes.back(), headline), v.label != "sphere"});
    }

    for (VolumeRun &r : runs)
        register_volume(r, headline, path, plan);

    progress_line("running the benchmarks (repetitions interleaved at random)");
    Collector collector;
    benchmark::RunSpecifiedBenchmarks(&collector);
    benchmark::Shutdown();

    RunInfo info;
    info.machine = describe_machine();
    info.plan = plan;
    info.build = o.build;
    info.light = describe_light(headline);
    info.light_path = light_path_description();
    info.simd_report = read_text(o.simd_report);
    info.volpack = volpack_setup_note();

    const Analysis analysis = analyse(inputs, collector);
    print_report(std::cout, analysis, collector, info);
    if (!o.json.empty()) {
        write_results_json(o.json, analysis, collector, info);
        std::cout << "\nwrote " << o.json << "\n";
    }
    return 0;
}

} // namespace
} // namespace vsh::bench

int main(int argc, char **argv)
{
    return vsh::bench::run_guarded("bench", [&] {
        // Google Benchmark gets its own --benchmark_* flags (interleaving on unless overridden), the
        // command-line parser below everything else, --help included.
        static char interleave[] = "--benchmark_enable_random_interleaving=true";
        std::vector<char *> bench_args{argv[0], interleave}, own_args{argv[0]};
        for (int i = 1; i < argc; ++i)
            (std::string(argv[i]).rfind("--benchmark_", 0) == 0 ? bench_args : own_args).push_back(argv[i]);
        int bargc = static_cast<int>(bench_args.size());
        bench_args.push_back(nullptr);
        benchmark::Initialize(&bargc, bench_args.data());
        if (bargc > 1) {
            std::cerr << "bench: command line: Google Benchmark does not know " << bench_args[1] << "\n";
            return 1;
        }

        vsh::bench::Options o;
        CLI::App app{"bench - volshade's kernels, VolPack's lookup shading and the memory floor, timed side by side "
                     "(Google Benchmark; --benchmark_* flags are passed to it)"};
        app.add_option("--json", o.json, "results file (written to a temporary name, then renamed; empty: none)")
            ->capture_default_str();
        app.add_option("--shared", o.shared, "shared folder holding data/cthead/ (default: $VSH_SHARED_DIR, else ../shared)");
        app.add_option("--volumes", o.volumes, "comma-separated: sphere, head (the CT head, or the phantom if absent)")
            ->capture_default_str();
        app.add_option("--repetitions", o.plan.repetitions, "repetitions of each per-voxel and set-light benchmark")
            ->capture_default_str();
        app.add_option("--min-time", o.plan.min_time, "minimum seconds per repetition of those")->capture_default_str();
        app.add_option("--move-repetitions", o.plan.move_repetitions, "repetitions of each 36-move scenario")
            ->capture_default_str();
        app.add_flag("--quick", o.quick, "2 short repetitions of everything (a smoke test, not a measurement)");
        app.add_option("--simd-report", o.simd_report, "text file from tools/bench/simd-report.sh to print and keep");
        app.add_option("--build", o.build, "how the binary and the library were compiled (for the report)")
            ->capture_default_str();
        const int parsed =
            vsh::bench::parse_command_line(app, static_cast<int>(own_args.size()), own_args.data(), "bench");
        return parsed >= 0 ? parsed : vsh::bench::run(o);
    });
}
