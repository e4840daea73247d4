// report.cpp - formatting the analysis as plain-text tables, and as the Markdown table the README carries.
#include "report.hpp"

#include <algorithm>
#include <set>

#include "base/text_table.hpp"

namespace vsh::bench {
namespace {

std::string range(const Spread &s, int decimals, double scale = 1.0)
{
    return fixed(s.min * scale, decimals) + "-" + fixed(s.max * scale, decimals);
}

std::string percent(double ratio, int decimals) { return fixed(100.0 * ratio, decimals) + "%"; }

void print_volume(std::ostream &out, const VolumeSummary &v, const Analysis &a)
{
    out << "\n== " << v.label << ": " << v.dims << ", spacing " << v.aspect << ", " << v.voxels << " voxels, "
        << v.nonzero << " with a non-zero gradient\n   source: " << v.source << "\n\n";

    TextTable t({"kernel", "ns/voxel", "min-max", "cv", "of floor", "of lookup floor", "RMSE N·L", "max N·L", "RMSE RGB", "max RGB"});
    for (const KernelRow &k : a.kernels) {
        if (k.volume != v.label)
            continue;
        const bool nl = k.accuracy.has_nl;
        t.add({k.name, fixed(k.shade.per_voxel.median, 3), range(k.shade.per_voxel, 3),
               percent(k.shade.per_voxel.cv, 1), percent(k.fraction_of_floor, 1),
               percent(k.fraction_of_lookup_floor, 1), nl ? fixed(k.accuracy.nl.rmse, 5) : "-",
               nl ? fixed(k.accuracy.nl.max, 4) : "-", nl ? fixed(k.accuracy.rgb.rmse, 3) : "-",
               nl ? fixed(k.accuracy.rgb.max, 0) : "-"});
    }
    out << "   per-voxel shading, whole volume per iteration (median of the repetitions; \"of floor\" = the floor's\n"
           "   median time / this kernel's = its share of the floor's throughput; \"of lookup floor\" the same against\n"
           "   the lookup floor (voxel, offset-table and output-table loads, one store); errors against the exact-normal\n"
           "   float reference over the voxels with a non-zero gradient)\n";
    t.print(out);
    out << "   normal-code accuracy, RMS error of max(0, N·L) against exact normals (same voxels, same light):\n"
        << "     8+8-bit spherical codes (volshade), exact arithmetic:  " << fixed(v.quantization_rmse, 5) << " (max "
        << fixed(v.quantization_max, 4) << ")\n"
        << "     13-bit octahedral codes (VolPack vpNormalIndex, N.L from its vpShadeTable): " << fixed(v.volpack.nl.rmse, 5)
        << " (max " << fixed(v.volpack.nl.max, 4) << "), " << v.volpack.codes_used << " distinct codes in use\n"
        << "     self-check: vpShadeTable's N.L vs max(0, vpNormal(code)·L) over all 7,924 codes: max difference "
        << fixed(v.volpack.table_vs_decode, 7) << "\n";
    for (const std::string &n : v.notes)
        out << "   " << n << "\n";
    out << "   volpack_1mat shades every voxel with the scene's last material (a timing lower bound for VolPack):\n"
           "   its RGB error is not this scene's; its N·L is VolPack's, the same as volpack's.\n";

    TextTable m({"method", "rebuilds", "one move", "36 moves", "min-max", "cv", "model", "vs volpack"});
    double volpack_total = 0;
    for (const MoveRow &r : a.moves)
        if (r.volume == v.label && r.name == "volpack")
            volpack_total = r.scenario.seconds.median;
    for (const MoveRow &r : a.moves) {
        if (r.volume != v.label)
            continue;
        m.add({r.name, std::to_string(r.rebuilds), fixed(r.one_move.seconds.median * 1e6, 2) + " us",
               fixed(r.scenario.seconds.median * 1e3, 1) + " ms", range(r.scenario.seconds, 1, 1e3),
               percent(r.scenario.seconds.cv, 1), fixed(r.model_s * 1e3, 1) + " ms",
               volpack_total > 0 ? fixed(r.scenario.seconds.median / volpack_total, 2) + "x" : "-"});
    }
    out << "\n   light move: " << light_moves << " light directions, the whole volume shaded after each, every table "
        << "rebuild included (median of the repetitions; \"one move\" = the set-light benchmark; \"model\" = 36 x "
        << "(one move + voxels x steady-state ns/voxel))\n";
    m.print(out);

    out << "   crossover, per light move: total(N) = rebuild + N x ns/voxel (per-light table) vs N x ns/voxel "
           "(never rebuilt), from this run's medians:\n";
    for (const Crossover &c : a.crossovers)
        if (c.volume == v.label)
            out << "     " << c.verdict << "\n";
}

void print_markdown(std::ostream &out, const Analysis &a, const RunInfo &info)
{
    std::set<std::string> seen;
    std::vector<std::string> volumes;
    for (const VolumeSummary &v : a.volumes)
        if (seen.insert(v.label).second)
            volumes.push_back(v.label);

    out << "\n== README table (Markdown)\n\n";
    out << "Measured by `make bench` on " << info.machine.cpu_model << " (" << info.machine.cpu_id << ", "
        << info.machine.logical_cpus << " logical CPUs), " << info.machine.kernel << ", " << info.machine.compiler
        << ", " << info.machine.date_utc << "; " << info.build << ". Median ns/voxel of " << info.plan.repetitions
        << " interleaved repetitions.\n\n";
    out << "| kernel |";
    for (const std::string &v : volumes)
        out << " " << v << " ns/voxel | of floor | of lookup floor | RMSE N·L |";
    out << "\n|---|";
    for (size_t i = 0; i < volumes.size(); ++i)
        out << "---:|---:|---:|---:|";
    out << "\n";
    std::vector<std::string> names;
    for (const KernelRow &k : a.kernels)
        if (std::find(names.begin(), names.end(), k.name) == names.end())
            names.push_back(k.name);
    for (const std::string &n : names) {
        out << "| `" << n << "` |";
        for (const std::string &v : volumes) {
            const KernelRow *row = nullptr;
            for (const KernelRow &k : a.kernels)
                if (k.volume == v && k.name == n)
                    row = &k;
            if (!row) {
                out << " - | - | - | - |";
                continue;
            }
            out << " " << fixed(row->shade.per_voxel.median, 3) << " | " << percent(row->fraction_of_floor, 0) << " | "
                << percent(row->fraction_of_lookup_floor, 0) << " | "
                << (row->accuracy.has_nl ? fixed(row->accuracy.nl.rmse, 4) : "-") << " |";
        }
        out << "\n";
    }
    out << "\n| light move, 36 directions |";
    for (const std::string &v : volumes)
        out << " " << v << " total |";
    out << "\n|---|";
    for (size_t i = 0; i < volumes.size(); ++i)
        out << "---:|";
    out << "\n";
    names.clear();
    for (const MoveRow &r : a.moves)
        if (std::find(names.begin(), names.end(), r.name) == names.end())
            names.push_back(r.name);
    for (const std::string &n : names) {
        out << "| `" << n << "` |";
        for (const std::string &v : volumes) {
            const MoveRow *row = nullptr;
            for (const MoveRow &r : a.moves)
                if (r.volume == v && r.name == n)
                    row = &r;
            out << " " << (row ? fixed(row->scenario.seconds.median * 1e3, 1) + " ms" : std::string("-")) << " |";
        }
        out << "\n";
    }
}

} // namespace

void print_report(std::ostream &out, const Analysis &analysis, const Collector &collector, const RunInfo &info)
{
    out << "\n================================================================================\n"
        << "volshade benchmark summary\n"
        << "machine: " << info.machine.cpu_model << " (" << info.machine.cpu_id << "), " << info.machine.logical_cpus
        << " logical CPUs at ~" << fixed(collector.mhz, 0) << " MHz" << (collector.scaling ? ", frequency scaling on" : "")
        << "; caches " << collector.caches << "; load average " << collector.load_average << "\n"
        << "         SIMD: " << info.machine.cpu_flags << "; " << info.machine.kernel << "; " << info.machine.date_utc << "\n"
        << "build:   " << info.build << "\n"
        << "timing:  Google Benchmark; CPU time of the process (the machine is shared: time spent waiting for a CPU\n"
        << "         is not counted; wall times are in the JSON); " << info.plan.repetitions << " repetitions of each per-voxel and "
        << "set-light benchmark (>= " << fixed(info.plan.min_time, 2) << " s each), " << info.plan.move_repetitions
        << " of each light-move scenario, all interleaved in random order in this one run\n"
        << "light:   " << info.light << "\n"
        << "moves:   " << info.light_path << "\n"
        << "VolPack: " << info.volpack << "\n";

    out << "(Google Benchmark's \"Library was built as DEBUG\" warning is about Debian's libbenchmark itself: its\n"
           " bookkeeping runs outside the timed loops, which are compiled into this binary with the flags above.)\n";
    out << "\nwhat one voxel of each kernel does (and what is timed):\n";
    std::set<std::string> shown;
    for (const KernelRow &k : analysis.kernels)
        if (shown.insert(k.name).second)
            out << "  " << k.name << " [" << k.family << "]: " << k.timed << "\n";

    for (const VolumeSummary &v : analysis.volumes)
        print_volume(out, v, analysis);

    out << "\n== trad_float, as the compiler built it (objdump of its object)\n";
    if (info.simd_report.empty())
        out << "   (no report: run tools/bench/simd-report.sh, or pass --simd-report FILE)\n";
    else
        out << info.simd_report << (info.simd_report.back() == '\n' ? "" : "\n");

    out << "\n== targets of issue 9 (measured in this run)\n";
    for (const Target &t : analysis.targets)
        out << "   [" << (t.informative ? (t.met ? "info: yes" : "info: no") : (t.met ? "MET" : "MISSED")) << "] " << t.name
            << ": " << t.measured << "\n";

    print_markdown(out, analysis, info);
    out.flush();
}

} // namespace vsh::bench
