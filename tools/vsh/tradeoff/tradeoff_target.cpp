// tradeoff_target.cpp - the trade-off's qemu runs: runner and object per configuration, link-map ranges, parallel traces, checksums.
#include "tradeoff/tradeoff_target.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>

#include "base/error.hpp"
#include "base/progress.hpp"
#include "mips/crosscheck_process.hpp"
#include "mips/mips_trace.hpp"
#include "mips/qemu_run.hpp"

namespace vsh {
namespace {

struct Runner {
    std::filesystem::path path;
    TextRanges ranges;
    const char *cpu;
};

std::string fnv_text(uint32_t v)
{
    char b[16];
    std::snprintf(b, sizeof b, "0x%08x", v);
    return b;
}

struct Run {
    const TargetJob *job;
    std::vector<std::string> argv;
    TraceCounts counts;
    std::string fnv, error;
};

} // namespace

void run_tradeoff_target(const TradeoffTarget &t, const std::vector<TargetJob> &jobs, std::vector<ConfigResult> &results,
                         std::vector<std::string> &notes)
{
    const std::filesystem::path xc = t.build / "crosscheck" / "r3000-be";
    const std::filesystem::path variant = t.build / "tradeoff" / "r3000-be" / "variant_runner";
    std::map<std::string, Runner> runners;
    auto runner = [&](const std::string &key, const std::filesystem::path &p, const char *cpu) -> Runner & {
        auto it = runners.find(key);
        if (it != runners.end())
            return it->second;
        std::error_code ec;
        if (!std::filesystem::is_regular_file(p, ec))
            throw Error(p.string(), "MIPS runner not built: run `make tradeoff` (or pass --no-target)");
        return runners[key] = Runner{p, read_text_ranges(p.string() + ".map", "make tradeoff"), cpu};
    };
    std::vector<Run> runs;
    for (const TargetJob &j : jobs) {
        const ConfigResult *cr = nullptr;
        for (const ConfigResult &r : results)
            if (r.config.name == j.config)
                cr = &r;
        if (!cr)
            continue;
        const TradeoffConfig &c = cr->config;
        Run r;
        r.job = &j;
        const Runner *rn = nullptr;
        std::vector<std::string> args, objects;
        if (c.family == "spherical") {
            rn = &runner("variant", variant, "4Kc");
            args = {"kernel", c.ops->name, c.layout, j.sample_file.string(), j.job_file.string(),
                    std::to_string(j.light_phi), std::to_string(j.light_theta)};
            objects = {std::string(c.ops->name) + "_variant_kernels.o"};
        } else if (c.family == "octahedral") {
            rn = &runner("variant", variant, "4Kc");
            args = {"octa", j.sample_file.string(), j.job_file.string()};
            objects = {"kernel_lut.o"};
        } else if (c.family == "trad_fixed") {
            rn = &runner("trad", xc / "trace_runner", "4Kc");
            args = {"kernel", "trad_fixed", j.sample_file.string(), j.job_file.string()};
            objects = {"kernel_trad_fixed.o"};
        } else {
            rn = &runner("trad_fp", xc / "trace_runner_fp", "24Kf");
            args = {"kernel", "trad_float", j.sample_file.string(), j.job_file.string()};
            objects = {"kernel_trad_float.o"};
        }
        objects.push_back("runner_mark.o");
        const std::string filter = dfilter_of(rn->ranges, objects, rn->path);
        r.argv = {t.qemu, "-cpu", rn->cpu, "-d", "in_asm,exec,nochain", "-dfilter", filter, rn->path.string()};
        r.argv.insert(r.argv.end(), args.begin(), args.end());
        runs.push_back(std::move(r));
    }

    const std::filesystem::path work = t.build / "tradeoff" / "work";
    std::error_code ec;
    std::filesystem::create_directories(work, ec);
    std::atomic<size_t> done{0};
    std::mutex mutex;
    auto execute = [&](Run &r) {
        const std::filesystem::path out = work / (r.job->volume + "_" + r.job->config + ".out");
        try {
            TraceAnalyzer analyzer(t.model);
            const int status = run_streaming_stderr(r.argv, out, [&](std::string_view c) { analyzer.feed(c); });
            const RunnerReport report = read_runner_report(out);
            if (const auto it = report.values.find("rgba_fnv"); it != report.values.end())
                r.fnv = it->second;
            const std::string &error = report.error;
            if (status != 0 || !error.empty())
                throw Error(r.job->config, "runner failed (exit status " + std::to_string(status) + ") " + error
                                               + "; command: " + command_line(r.argv));
            r.counts = analyzer.finish();
        } catch (const std::exception &e) {
            r.error = e.what();
        }
        std::lock_guard<std::mutex> lock(mutex);
        progress("qemu trace " + std::to_string(++done) + "/" + std::to_string(runs.size()) + ": " + r.job->volume + " "
                 + r.job->config + (r.error.empty() ? "" : " FAILED"));
    };
    run_in_parallel(runs.size(), t.jobs, [&](size_t i) { execute(runs[i]); });

    for (const Run &r : runs) {
        for (ConfigResult &cr : results) {
            if (cr.config.name != r.job->config)
                continue;
            for (VolumeFigures10 &f : cr.volumes) {
                if (f.volume != r.job->volume)
                    continue;
                if (!r.error.empty()) {
                    notes.push_back(r.job->volume + " " + r.job->config + ": MIPS run failed: " + r.error);
                    continue;
                }
                const double n = double(r.job->voxels);
                f.core_cycles = double(r.counts.cycles) / n;
                if (f.mults_source.empty()) {
                    f.mults_per_voxel = double(r.counts.multiplies) / n;
                    f.mults_source = "MIPS trace";
                }
                f.target_matches = r.fnv == fnv_text(r.job->expected_fnv);
                if (!f.target_matches)
                    notes.push_back(r.job->volume + " " + r.job->config + ": qemu checksum " + r.fnv + " != host "
                                    + fnv_text(r.job->expected_fnv));
                if (!std::isnan(f.misses_per_voxel))
                    f.r3000_cycles = r3000::with_misses(f.core_cycles, f.misses_per_voxel, t.model);
            }
        }
    }
}

} // namespace vsh
