// cmd_cacheprof.cpp - `vsh cacheprof`: options, volumes and lights, the parallel traced runs, then the report, JSON and plot.
#include "cli/cmd_cacheprof.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "base/error.hpp"
#include "base/parse.hpp"
#include "base/progress.hpp"
#include "base/text_table.hpp"
#include "cachesim/cacheprof.hpp"
#include "cachesim/cacheprof_report.hpp"
#include "io/generate.hpp"
#include "io/raw_io.hpp"
#include "io/shared_data.hpp"

namespace vsh {
namespace {

const char *const help_footer = R"(What is measured
  Every load and store of each kernel, exactly as the kernel makes it: the kernels are the
  library's own, compiled again with VSH_TRACE_MEM (volshade/tracemem.h).  Each access is
  classified by host address into a region (voxels, tables, LUT, material table, output),
  placed in a simulated arena (--placement) and fed at once to every simulated cache:
    R3000-style: direct-mapped, write-through, no write-allocate, 4 B and 16 B lines,
                 16, 32, 64, 128 and 256 KiB;
    modern L1:   32 KiB, 8-way LRU, 64 B lines, write-back with write-allocate.
  A miss is a line fill (a load miss; with write-allocate also a store miss).  A store that
  misses a no-allocate cache goes to memory through the write buffer (no stall): it is
  reported as write-around, not as a miss.  Caches start cold for each run; instruction
  fetch and the LUT's per-light rebuild are not simulated.

Cycles
  cycles/voxel = base + misses/voxel x the fill penalty: --miss-penalty for a 4-byte line, and
  for a line of k words (a block refill, as an R3000A system configured for 4-word D-cache
  refill) --miss-penalty + (k - 1) x --refill-word, the CPU waiting for the whole line: 16-byte
  lines cost 6 + 3 x 1 = 9 cycles by default.  Both are assumptions.
  Default base cycles per voxel are the MIPS I kernels with every access hitting, measured once: qemu-mips exec traces of the
  r3000-be kernels over 16,384 voxels of the sphere's and the CT head's middle slices
  (one-sided, light 0.3,0.5,0.81), costed with tools/vsh/r3000_model (one cycle per
  instruction, 12-cycle MULT->MFLO interlock, R3010 FPU latencies), mean of the two volumes:
    trad_fixed 133.8 (78.8 instructions + 55 MULT/MFLO stall cycles);
    trad_float 133.6 (121.6 instructions + 12 R3010 stall cycles; hard-float build).
  The table kernels are the tuned loops (VSH_OPT_TUNED=1, the default), from make crosscheck's
  dynamic traces over 65,536 sampled voxels (the same on both volumes; instructions, no stalls):
    paper768 33.5, paper128 43.5, quarter 52.5, lut 26.75, lut_levels 17.75
  (lut_levels: lut with its level table attached).  The reference loops (VSH_OPT_TUNED=0), by
  the first method: paper768 41.4, paper128 46.1, quarter 62.6, lut 29.4; they also load the
  phi byte of the voxel word (lbu) beside the word itself, a load that always hits.  The tuned
  quarter loop reads two words of constant row folds per voxel (3,068 bytes, kernel_quarter.c)
  that the traced stream leaves out.

Placement
  naive    one arena, regions back to back (tables or LUT, materials, voxels, output).
  aligned  materials and tables from a way boundary; the voxel and output streams coloured
           into the cache sets the resident data does not use (span k of a stream at k x the
           way size), so a direct-mapped cache never evicts a table line for a voxel.  When the
           resident data does not fit, the streams get only the last 1 KiB of each way.

Sampling
  --slices N shades every voxel of N evenly spaced slices (kept contiguous), instead of the
  whole volume.  A full run (sphere + CT head, one light, all caches) takes about a minute or
  two on two cores.)";

std::vector<std::array<double, 3>> sweep_directions(int n)
{
    // A Fibonacci spiral: n directions spread evenly over the sphere, deterministic.
    std::vector<std::array<double, 3>> out;
    const double golden = std::acos(-1.0) * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - (2.0 * i + 1.0) / n, r = std::sqrt(std::max(0.0, 1.0 - z * z)), a = golden * i;
        out.push_back({r * std::cos(a), r * std::sin(a), z});
    }
    return out;
}

struct Task {
    const VolumeSample *sample;
    size_t light;
    std::string layout;
    double cost;
};

} // namespace

CLI::App *add_cacheprof_command(CLI::App &app, CacheprofOptions &o)
{
    CLI::App *c = app.add_subcommand(
        "cacheprof", "Simulate data caches on every kernel's exact load/store stream: misses and cycles per voxel by layout");
    c->add_option("--volumes", o.volumes, "comma-separated built-in volumes: sphere, phantom, cthead (may be empty)")
        ->capture_default_str();
    c->add_option("--shared", o.shared_dir, "shared folder holding data/cthead/ (default: $VSH_SHARED_DIR, else ../shared)");
    c->add_option("--raw", o.raw, "also profile this raw volume (needs --dims and --type)");
    c->add_option("--dims", o.dims, "dimensions of --raw, NXxNYxNZ");
    c->add_option("--type", o.type, "sample type of --raw: u8, s8, u16, s16");
    c->add_option("--endian", o.endian, "byte order of --raw: little or big")->capture_default_str();
    c->add_option("--aspect", o.aspect, "voxel spacing of --raw, X:Y:Z")->capture_default_str();
    c->add_option("--light", o.light, "light direction X,Y,Z (any scale)")->capture_default_str();
    c->add_option("--sweep", o.sweep, "profile N light directions spread over the sphere instead of --light; "
                                      "figures are means over them (ranges in the tables)");
    c->add_flag("--two-sided", o.two_sided, "two-sided lighting |N·L|");
    c->add_option("--slices", o.slices, "shade every voxel of N evenly spaced slices per volume (0: all)")
        ->capture_default_str();
    c->add_option("--placement", o.placement, "arena placement: naive, aligned or both")->capture_default_str();
    c->add_option("--layouts", o.layouts, "comma-separated layouts to profile")->capture_default_str();
    c->add_option("--miss-penalty", o.miss_penalty, "cycles per miss of a 4-byte line (the first word of a longer one)")
        ->capture_default_str();
    c->add_option("--refill-word", o.refill_word, "cycles per further word of a multi-word line fill (see Cycles)")
        ->capture_default_str();
    c->add_option("--base-cycles", o.base_cycles,
                  "LAYOUT=CYCLES,... base cycles per voxel with no miss, over the defaults (see below)");
    c->add_flag("--json", o.json, "print one JSON document instead of the tables");
    c->add_option("--plot", o.plot, "write misses/voxel against cache size as a PNG (written atomically)");
    c->add_option("--jobs", o.jobs, "threads (0: one per core)")->capture_default_str();
    c->footer(help_footer);
    return c;
}

void run_cacheprof(const CacheprofOptions &o)
{
    const auto started = std::chrono::steady_clock::now();
    const vsh_sides sides = o.two_sided ? VSH_TWO_SIDED : VSH_ONE_SIDED;
    if (!(o.miss_penalty >= 0.0) || !std::isfinite(o.miss_penalty))
        throw Error("--miss-penalty", "must be a non-negative number of cycles");
    if (!(o.refill_word >= 0.0) || !std::isfinite(o.refill_word))
        throw Error("--refill-word", "must be a non-negative number of cycles");
    if (o.sweep < 0 || o.sweep > 4096)
        throw Error("--sweep", "must be 0 (use --light) or 1 ... 4096 directions, got " + std::to_string(o.sweep));
    if (o.jobs < 0)
        throw Error("--jobs", "must be 0 (one per core) or more");

    std::vector<Placement> placements;
    if (o.placement == "both")
        placements = {Placement::naive, Placement::aligned};
    else
        placements = {parse_placement(o.placement, "--placement")};

    const auto &known = cacheprof_layouts();
    std::vector<std::string> layouts;
    for (const std::string &l : split_nonempty(o.layouts, ',')) {
        if (std::find(known.begin(), known.end(), l) == known.end())
            throw Error("--layouts", "unknown layout '" + l
                                         + "' (known: paper768, paper128, quarter, lut, lut_levels, trad_fixed, trad_float)");
        if (std::find(layouts.begin(), layouts.end(), l) == layouts.end())
            layouts.push_back(l);
    }
    if (layouts.empty())
        throw Error("--layouts", "no layout to profile");

    ReportContext ctx;
    ctx.model.miss_penalty = o.miss_penalty;
    ctx.model.refill_word = o.refill_word;
    ctx.model.base = default_base_cycles();
    parse_base_cycles(o.base_cycles, "--base-cycles", ctx.model.base);
    ctx.sides = o.two_sided ? "two-sided |N·L|" : "one-sided max(0, N·L)";

    std::vector<LightSetup> lights;
    if (o.sweep > 0) {
        for (const auto &d : sweep_directions(o.sweep))
            lights.push_back(make_light(d, "--sweep"));
    } else {
        lights.push_back(make_light(parse_vector(o.light, "--light"), "--light"));
    }
    nlohmann::json lights_json = nlohmann::json::array();
    for (size_t i = 0; i < lights.size(); ++i) {
        const LightSetup &l = lights[i];
        ctx.light_lines.push_back("light " + std::to_string(i + 1) + ": towards (" + fixed(l.requested.x, 4) + ", "
                                  + fixed(l.requested.y, 4) + ", " + fixed(l.requested.z, 4) + ") -> codes phi "
                                  + std::to_string(l.light.phi) + ", theta " + std::to_string(l.light.theta));
        lights_json.push_back({{"index", i},
                               {"requested", {l.requested.x, l.requested.y, l.requested.z}},
                               {"phi", l.light.phi},
                               {"theta", l.light.theta},
                               {"grid", {l.grid.x, l.grid.y, l.grid.z}}});
    }

    // Volumes: the --raw one is read (and its size checked) before any long step.
    std::optional<Volume> raw;
    if (!o.raw.empty()) {
        if (o.dims.empty() || o.type.empty())
            throw Error(o.dims.empty() ? "--dims" : "--type", "required with --raw");
        const auto dims = parse_dims(o.dims, "--dims");
        const vsh_scalar type = parse_scalar(o.type, "--type");
        const ByteOrder order = parse_byte_order(o.endian, "--endian");
        const auto aspect = parse_aspect(o.aspect, "--aspect");
        progress("reading " + o.raw);
        raw = read_raw(o.raw, "raw_" + std::filesystem::path(o.raw).stem().string(), dims, type, order, aspect);
    } else if (!o.dims.empty() || !o.type.empty()) {
        throw Error(o.dims.empty() ? "--type" : "--dims", "only means something with --raw FILE");
    }
    std::vector<Scene> scenes;
    std::vector<std::string> skipped;
    for (const std::string &v : split_nonempty(o.volumes, ',')) {
        if (v == "sphere") {
            progress("generating sphere");
            scenes.push_back(make_scene(make_sphere()));
        } else if (v == "phantom") {
            progress("generating phantom");
            scenes.push_back(make_scene(make_phantom()));
        } else if (v == "cthead") {
            std::error_code ec;
            const std::filesystem::path ct = cthead_path(shared_dir(o.shared_dir));
            if (std::filesystem::exists(ct, ec)) {
                progress("reading " + ct.string());
                scenes.push_back(make_scene(
                    read_raw(ct.string(), "cthead", {256, 256, 113}, VSH_SCALAR_S16, ByteOrder::big, {1.0, 1.0, 2.0})));
            } else {
                skipped.push_back("cthead: " + ct.string() + " not found; skipped (set --shared or VSH_SHARED_DIR)");
            }
        } else {
            throw Error("--volumes", "unknown volume '" + v + "' (known: sphere, phantom, cthead)");
        }
    }
    if (raw)
        scenes.push_back(make_scene(std::move(*raw)));
    for (const std::string &s : skipped)
        std::cerr << "[vsh] " << s << "\n";
    if (scenes.empty())
        throw Error("--volumes", "no volume to profile");

    progress("building the tables of every layout");
    const LayoutTables tables;
    std::vector<VolumeSample> samples;
    samples.reserve(scenes.size());
    for (const Scene &s : scenes) {
        progress(s.volume.name + ": normalizing and sampling");
        samples.push_back(sample_volume(s, o.slices));
    }
    for (const VolumeSample &s : samples)
        ctx.samples.push_back(&s);

    const std::vector<CacheConfig> caches = cacheprof_caches();
    std::vector<Task> tasks;
    for (const VolumeSample &s : samples)
        for (size_t li = 0; li < lights.size(); ++li)
            for (const std::string &l : layouts)
                tasks.push_back({&s, li, l, double(s.voxels()) * (l.rfind("trad", 0) == 0 ? 3.0 : 1.0)});
    // Longest first, so the threads finish together.
    std::vector<size_t> order(tasks.size());
    for (size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return tasks[a].cost > tasks[b].cost; });

    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const size_t threads = std::min<size_t>(tasks.size(), o.jobs > 0 ? size_t(o.jobs) : cores);
    progress("simulating " + std::to_string(caches.size()) + " caches x " + std::to_string(placements.size())
             + " placements on " + std::to_string(tasks.size()) + " traced runs, " + std::to_string(threads) + " threads");
    std::vector<std::vector<ProfileRow>> results(tasks.size());
    std::atomic<size_t> next{0};
    std::atomic<size_t> done{0};
    std::mutex lock;
    std::exception_ptr failure;
    auto worker = [&] {
        for (;;) {
            const size_t k = next.fetch_add(1);
            if (k >= order.size())
                return;
            {
                std::lock_guard<std::mutex> g(lock);
                if (failure)
                    return;
            }
            const Task &t = tasks[order[k]];
            try {
                const auto t0 = std::chrono::steady_clock::now();
                results[order[k]] = profile_layout(*t.sample, t.layout, lights[t.light], t.light, sides, tables, caches, placements);
                const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                std::lock_guard<std::mutex> g(lock);
                progress("cacheprof: " + t.sample->name + " " + t.layout + " light " + std::to_string(t.light + 1) + "/"
                         + std::to_string(lights.size()) + ": " + std::to_string(t.sample->voxels()) + " voxels in "
                         + fixed(secs, 1) + " s (" + std::to_string(++done) + "/" + std::to_string(tasks.size()) + ")");
            } catch (...) {
                std::lock_guard<std::mutex> g(lock);
                if (!failure)
                    failure = std::current_exception();
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    for (size_t i = 0; i < threads; ++i)
        pool.emplace_back(worker);
    for (std::thread &t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);

    std::vector<ProfileRow> rows;
    for (auto &r : results)
        for (ProfileRow &row : r)
            rows.push_back(std::move(row));
    const std::vector<ProfileSummary> summary = summarize(rows);

    if (o.json) {
        std::cout << report_json(ctx, rows, summary, lights_json).dump(2) << "\n";
    } else {
        for (const std::string &s : skipped)
            std::cout << "== " << s << "\n\n";
        print_report(std::cout, ctx, summary);
    }
    if (!o.plot.empty()) {
        write_cacheprof_plot(o.plot, ctx, summary);
        if (!o.json)
            std::cout << "plot: " << o.plot << "\n";
        progress("wrote " + o.plot);
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    progress("cacheprof: done in " + fixed(total, 1) + " s");
}

} // namespace vsh
