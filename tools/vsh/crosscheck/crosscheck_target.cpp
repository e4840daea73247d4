// crosscheck_target.cpp - kernel-to-runner table, link-map ranges for -dfilter, static counts, parallel qemu traces.
#include "crosscheck/crosscheck_target.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>
#include <mutex>
#include <sstream>
#include <system_error>

#include "base/error.hpp"
#include "base/progress.hpp"
#include "base/text_table.hpp"
#include "base/vsh_api.hpp"
#include "mips/crosscheck_process.hpp"
#include "mips/qemu_run.hpp"

namespace vsh {
namespace {

// What the harness knows about each kernel's MIPS side.  input_words: words of voxel input the
// kernel reads per voxel (the streamed-miss estimate): a packed voxel is one word; a trad_fixed
// voxel 8 bytes (normal and material: 2 words); a trad_float voxel 16 bytes, of which it reads
// the 3 floats and the material byte (4 words).
struct KernelSpec {
    const char *name;
    const char *object;        // basename; the fp runner's is built by crosscheck.mk
    bool fp;                   // traced by trace_runner_fp on an FPU CPU
    double input_words;
    const char *light_objects; // objects a light move runs in (nullptr: no light move on target)
    const char *light_note;
};

const KernelSpec specs[] = {
    {"trad_float", "kernel_trad_float.o", true, 4.0, nullptr,
     "host only: vsh_trad_float_shader_init uses double trigonometry"},
    {"trad_fixed", "kernel_trad_fixed.o", false, 2.0, "trad.o light.o trig.o", "vsh_trad_shader_init (light in Q1.14)"},
    {"paper768", "kernel_paper768.o", false, 1.0, "shader.o", "vsh_shader_set_light: new table origin only"},
    {"paper128", "kernel_paper128.o", false, 1.0, "shader.o", "vsh_shader_set_light: new table origin only"},
    {"quarter", "kernel_quarter.o", false, 1.0, "shader.o", "vsh_shader_set_light: new table origin only"},
    {"lut", "kernel_lut.o", false, 1.0, "shader.o", "vsh_shader_set_light: LUT rebuild, 65,536 entries"},
    {"lut_levels", "kernel_lut.o", false, 1.0, "shader.o",
     "vsh_shader_set_light: LUT and level-table rebuild, 2 x 65,536 entries"},
};

const KernelSpec *spec_of(const std::string &name)
{
    for (const KernelSpec &s : specs)
        if (name == s.name)
            return &s;
    return nullptr;
}

const char *const cpu_integer = "4Kc"; // runs MIPS I; no FPU
const char *const cpu_fp = "24Kf";     // runs MIPS I with the FPU (qemu has no R3000 model)
const char *const marker_object = "runner_mark.o";

std::vector<std::string> words(const char *list)
{
    std::vector<std::string> out;
    std::istringstream in(list);
    std::string w;
    while (in >> w)
        out.push_back(w);
    return out;
}

// The runner's link map, which must place some .text.
TextRanges runner_ranges(const std::filesystem::path &runner)
{
    const std::filesystem::path map = runner.string() + ".map";
    TextRanges ranges = read_text_ranges(map, "make crosscheck");
    if (ranges.empty())
        throw Error(map.string(), "no .text input sections in the link map");
    return ranges;
}

uint32_t fnv_q14(const vsh_q14 *v, size_t n)
{
    std::vector<uint32_t> w(n);
    for (size_t i = 0; i < n; ++i)
        w[i] = static_cast<uint16_t>(v[i]);
    return vsh_fnv1a_words(VSH_FNV_OFFSET, w.data(), n);
}

std::string file_label(std::string s)
{
    for (char &c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_')
            c = '_';
    return s;
}

std::mutex progress_mutex;

} // namespace

Target::Target(const TargetConfig &config) : cfg_(config)
{
    obj_dir_ = cfg_.build / "r3000-be" / "obj";
    xc_dir_ = cfg_.build / "crosscheck" / "r3000-be";
    work_ = cfg_.build / "crosscheck" / "work";
    runner_ = xc_dir_ / "trace_runner";
    runner_fp_ = xc_dir_ / "trace_runner_fp";
    std::error_code ec;
    // Run outside the clone, the default --build (a relative "build") names nothing: say so first.
    const std::string where = "--build " + cfg_.build.string() + " (" + std::filesystem::absolute(cfg_.build, ec).string() + ")";
    if (!std::filesystem::is_directory(cfg_.build / "r3000-be", ec) && !std::filesystem::is_directory(xc_dir_, ec))
        throw Error("--build", "no MIPS build under " + where + ": give --build the volshade clone's build folder "
                               "(e.g. --build ~/volshade/build, after `make crosscheck-build` there), or pass --no-target");
    for (const auto &p : {runner_, runner_fp_})
        if (!std::filesystem::is_regular_file(p, ec))
            throw Error(p.string(), "MIPS trace runner not built under " + where + ": build it in the clone (`make "
                                    "crosscheck-build`) or point --build at a build folder that has it, or pass --no-target");
    for (const KernelSpec &s : specs) {
        const auto obj = s.fp ? xc_dir_ / "fp" / s.object : obj_dir_ / s.object;
        if (!std::filesystem::is_regular_file(obj, ec))
            throw Error(obj.string(), "MIPS object missing under " + where + ": build it in the clone (`make "
                                      "crosscheck-build`) or point --build at a build folder that has it");
    }
    ranges_ = runner_ranges(runner_);
    ranges_fp_ = runner_ranges(runner_fp_);
    std::filesystem::create_directories(work_, ec);
    if (ec)
        throw Error(work_.string(), "cannot create the work folder: " + ec.message());
}

StaticObject Target::static_of(const std::string &object) const
{
    const KernelSpec *fp = nullptr;
    for (const KernelSpec &s : specs)
        if (s.fp && object == s.object)
            fp = &s;
    return analyze_object(fp ? xc_dir_ / "fp" / object : obj_dir_ / object, cfg_.cross);
}

uint64_t Target::static_mults(const std::vector<std::string> &objects) const
{
    uint64_t m = 0;
    for (const std::string &o : objects)
        m += static_of(o).multiplies;
    return m;
}

void Target::add_job(TargetRun &run, std::vector<std::string> runner_args, bool fp, const std::vector<std::string> &filter,
                     double weight)
{
    std::vector<std::string> argv = {cfg_.qemu, "-cpu", fp ? cpu_fp : cpu_integer, "-d", "in_asm,exec,nochain"};
    if (!filter.empty()) {
        argv.push_back("-dfilter");
        argv.push_back(dfilter_of(fp ? ranges_fp_ : ranges_, filter, fp ? runner_fp_ : runner_));
    }
    argv.push_back((fp ? runner_fp_ : runner_).string());
    argv.insert(argv.end(), runner_args.begin(), runner_args.end());
    run.planned = true;
    jobs_.push_back({&run, argv, weight});
}

void Target::plan_volume(VolumeFigures &v)
{
    for (KernelFigures &k : v.kernels) {
        const KernelSpec *s = spec_of(k.name);
        if (!s)
            continue;
        k.has_target = true;
        k.object = s->object;
        k.input_words = s->input_words;
        k.static_count = static_of(s->object);

        TargetRun &d = k.dynamic;
        d.label = v.name + "/" + k.name;
        d.units = v.traced;
        d.expected_key = "rgba_fnv";
        d.expected = k.sample_fnv;
        add_job(d, {"kernel", k.name, v.sample_file.string(), v.job_file.string()}, s->fp, {s->object, marker_object},
                double(v.traced) * (k.name == "quarter" ? 13 : 6));
    }
    bool table_kernel = false, trad_fixed = false;
    for (const KernelFigures &k : v.kernels) {
        table_kernel = table_kernel || (spec_of(k.name) && !spec_of(k.name)->fp && k.name != "trad_fixed");
        trad_fixed = trad_fixed || k.name == "trad_fixed";
    }
    if (table_kernel) {
        TargetRun &m = v.material_table;
        m.label = v.name + " material table";
        m.units = 1;
        m.expected_key = "materials_fnv";
        const size_t bytes = vsh::size_of(vsh_material_table_size, "vsh_material_table_size", v.materials);
        std::vector<uint32_t> table(bytes / 4);
        check(vsh_material_table_build(v.material_defs.data(), v.materials, table.data(), bytes),
              "vsh_material_table_build", v.name);
        m.expected = vsh_fnv1a_words(VSH_FNV_OFFSET, table.data(), table.size());
        add_job(m, {"materials", "quarter", v.setup_sample_file.string(), v.setup_job_file.string()}, false, {},
                double(v.materials) * 257 * 20);
    }
    if (trad_fixed) {
        TargetRun &m = v.trad_materials;
        m.label = v.name + " trad_fixed materials";
        m.units = 1;
        m.expected_key = "materials_fnv";
        const size_t bytes = vsh::size_of(vsh_trad_materials_size, "vsh_trad_materials_size", v.materials);
        std::vector<vsh_trad_material> rows(bytes / sizeof(vsh_trad_material));
        check(vsh_trad_materials_build(v.material_defs.data(), v.materials, rows.data(), bytes),
              "vsh_trad_materials_build", v.name);
        std::vector<uint32_t> w(bytes / 4);
        std::memcpy(w.data(), rows.data(), bytes);
        m.expected = vsh_fnv1a_words(VSH_FNV_OFFSET, w.data(), w.size());
        add_job(m, {"materials", "trad_fixed", v.setup_sample_file.string(), v.setup_job_file.string()}, false, {},
                1000.0);
    }
}

void Target::plan_shared(SharedFigures &s, const VolumeFigures &v, const LayoutTables &tables, const LightSetup &light,
                         vsh_sides sides)
{
    s.material_static_mults = static_mults({"material.o"});
    s.trad_material_static_mults = static_mults({"trad.o"});
    const uint64_t builder_mults = static_mults({"tables.o", "trig.o"});
    s.tables.clear();
    s.light_moves.clear();
    s.tables.reserve(LayoutTables::layouts().size());
    auto wanted = [&](const std::string &kernel) {
        return std::any_of(v.kernels.begin(), v.kernels.end(), [&](const KernelFigures &k) { return k.name == kernel; });
    };
    for (vsh_layout layout : LayoutTables::layouts()) {
        // Only the layouts the chosen kernels read (lut builds its LUT from quarter tables).
        const std::string name = vsh_layout_name(layout);
        if (!wanted(name) && !(name == "quarter" && (wanted("lut") || wanted("lut_levels"))))
            continue;
        TableBuild t;
        t.layout = vsh_layout_name(layout);
        t.bytes = vsh::size_of(vsh_tables_size, "vsh_tables_size", layout);
        t.entries = t.bytes / 2;
        t.static_mults = builder_mults;
        t.run.label = "table build " + t.layout;
        t.run.units = t.entries;
        t.run.expected_key = "tables_fnv";
        t.run.expected = fnv_q14(tables.data(layout), t.entries);
        s.tables.push_back(t);
    }
    for (size_t i = 0; i < s.tables.size(); ++i)
        add_job(s.tables[i].run, {"tables", s.tables[i].layout}, false, {}, double(s.tables[i].entries) * 36);

    s.light_moves.reserve(std::size(specs));
    for (const KernelSpec &spec : specs) {
        if (!wanted(spec.name))
            continue;
        LightMove l;
        l.kernel = spec.name;
        l.objects = spec.light_objects ? spec.light_objects : "-";
        l.what = spec.light_note;
        l.run.label = std::string("light move ") + spec.name;
        l.run.units = 1;
        if (spec.light_objects) {
            l.static_mults = static_mults(words(spec.light_objects));
            l.run.expected_key = "light_fnv";
            if (l.kernel == "lut" || l.kernel == "lut_levels") {
                // The runner reports the LUT's checksum for both (the level table is derived from it).
                vsh_shader shader{};
                vsh_shader_config c{};
                std::vector<vsh_q14> lut(VSH_LUT_ENTRIES);
                std::vector<uint32_t> mt(vsh::size_of(vsh_material_table_size, "vsh_material_table_size", v.materials) / 4);
                check(vsh_material_table_build(v.material_defs.data(), v.materials, mt.data(), mt.size() * 4),
                      "vsh_material_table_build");
                c.kernel = VSH_KERNEL_LUT;
                c.layout = VSH_LAYOUT_QUARTER;
                c.tables = tables.data(VSH_LAYOUT_QUARTER);
                c.table_bytes = tables.bytes(VSH_LAYOUT_QUARTER);
                c.lut = lut.data();
                c.lut_bytes = VSH_LUT_BYTES;
                c.materials = mt.data();
                c.material_bytes = mt.size() * 4;
                c.n_materials = v.materials;
                c.sides = sides;
                check(vsh_shader_init(&shader, &c), "vsh_shader_init (lut)");
                check(vsh_shader_set_light(&shader, light.light), "vsh_shader_set_light (lut)");
                l.run.expected = fnv_q14(lut.data(), lut.size());
            } else if (l.kernel == "trad_fixed") {
                l.run.expected = fnv_q14(light.q14.data(), 3);
            } else {
                l.run.expected = 0;
            }
        }
        s.light_moves.push_back(l);
    }
    for (LightMove &l : s.light_moves)
        if (const KernelSpec *spec = spec_of(l.kernel); spec && spec->light_objects)
            add_job(l.run, {"light", l.kernel, v.setup_sample_file.string(), v.setup_job_file.string()}, false, {},
                    l.kernel == "lut" || l.kernel == "lut_levels" ? 65536.0 * 10 : 1000.0);
}

void Target::plan_probe(TargetRun &run, uint32_t elements, uint32_t expected_fnv)
{
    run.label = "probe";
    run.units = elements;
    run.expected_key = "probe_fnv";
    run.expected = expected_fnv;
    add_job(run, {"probe", std::to_string(elements)}, false, {"probe_kernel.o", marker_object}, double(elements));
}

void Target::plan_runner(TargetRun &run, const std::vector<std::string> &runner_args, std::vector<std::string> objects,
                         double weight)
{
    objects.push_back(marker_object);
    add_job(run, runner_args, false, objects, weight);
}

StaticObject Target::static_probe() const { return analyze_object(xc_dir_ / "probe_kernel.o", cfg_.cross); }

void Target::execute(Job &job)
{
    TargetRun &r = *job.run;
    const auto t0 = std::chrono::steady_clock::now();
    const std::filesystem::path out = work_ / (file_label(r.label) + ".out");
    {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress("qemu trace: " + r.label);
    }
    try {
        TraceAnalyzer analyzer(cfg_.model);
        const int status = run_streaming_stderr(job.argv, out, [&](std::string_view c) { analyzer.feed(c); });
        const RunnerReport report = read_runner_report(out);
        for (const auto &[key, value] : report.values)
            r.report[key] = value;
        const std::string &xc_error = report.error;
        if (status != 0 || !xc_error.empty())
            throw Error(r.label, "runner failed (exit status " + std::to_string(status) + ")"
                                     + (xc_error.empty() ? std::string() : ": " + xc_error) + "; command: "
                                     + command_line(job.argv));
        r.trace = analyzer.finish();
        r.ran = true;
    } catch (const Error &e) {
        r.error = e.subject() + ": " + e.what();
    } catch (const std::exception &e) {
        r.error = std::string("internal error: ") + e.what();
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress("qemu trace: " + r.label + (r.error.empty() ? " done" : " FAILED") + " (" + fixed(r.seconds, 1) + " s)");
}

void Target::run()
{
    std::stable_sort(jobs_.begin(), jobs_.end(), [](const Job &a, const Job &b) { return a.weight > b.weight; });
    run_in_parallel(jobs_.size(), cfg_.jobs, [&](size_t j) { execute(jobs_[j]); });
    jobs_.clear();
}

} // namespace vsh
