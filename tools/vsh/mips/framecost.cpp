// framecost.cpp - the frame runners' qemu traces, the host reference of the same frames, and the parts of the count.
#include "mips/framecost.hpp"

#include <cstring>
#include <mutex>
#include <system_error>

#include "base/error.hpp"
#include "base/progress.hpp"
#include "base/vsh_api.hpp"
#include "io/generate.hpp"
#include "mips/crosscheck_process.hpp"
#include "mips/qemu_run.hpp"

extern "C" {
#include "../../crosscheck/frame_scene.h"
}

namespace vsh {
namespace {

// What the traced frame executes (checked against the objects' relocations: render_rle.o calls
// vsh_shade, vshi_render_view_ok and vshi_render_warp_image; shader.o the quarter kernel;
// render_warp.o nothing outside these; no libgcc or memset call), and the two markers.
const std::vector<std::string> kFrameObjects = {"render_rle.o", "render_warp.o", "render_view.o",
                                                "shader.o",     "kernel_quarter.o", "runner_mark.o"};

struct PartEntry {
    const char *function;
    FramePart part;
};

// Functions by part.  Traversal: walking the runs, finding open pixels (links), choosing the
// sample intervals, placing the slice, clearing buffers, the checks.  Shading: the light move and
// the span function down to the kernel.  Compositing: the per-sample arithmetic
// (render_sample.h).  Warp: the 2-D resampling into the output image.
const PartEntry kParts[] = {
    {"vsh_render_rle", FramePart::traversal},
    {"vsh_render_rle_composite", FramePart::traversal},
    {"composite_slice", FramePart::traversal},
    {"gather_row", FramePart::traversal},  /* which voxels a slice needs, copied for one kernel call */
    {"scatter_row", FramePart::traversal}, /* their colours into the scanline buffers */
    {"clear_row", FramePart::traversal},
    {"sample_row", FramePart::traversal},
    {"cursor_init", FramePart::traversal},
    {"cursor_next", FramePart::traversal},
    {"next_open", FramePart::traversal},
    {"next_open_slow", FramePart::traversal},
    {"first_open_col", FramePart::traversal}, /* the first open column of two link rows */
    {"open_at", FramePart::traversal},
    {"lines_for", FramePart::traversal},
    {"vsh_rle_copy_for_axis", FramePart::traversal}, /* which run-length copy the view's axis reads */
    {"rle_ok", FramePart::traversal},
    {"rle_workspace_bytes", FramePart::traversal},
    {"vshi_render_view_ok", FramePart::traversal},
    {"vshi_render_image_check", FramePart::traversal}, /* the entry checks (render_view.c) */
    {"vshi_workspace_check", FramePart::traversal},
    {"vshi_render_bytes", FramePart::traversal},
    {"vshi_slice_place", FramePart::traversal},
    {"vshi_offset_q8", FramePart::traversal},
    {"vshi_slice_offsets_ok", FramePart::traversal},
    {"vsh_shader_set_light", FramePart::shading},
    {"vsh_rle_span_shader", FramePart::shading},
    {"vsh_shade", FramePart::shading},
    {"vsh_kernel_quarter", FramePart::shading},
    {"sample", FramePart::compositing},
    {"alpha9", FramePart::compositing},
    {"store_sat", FramePart::compositing},
    {"over_pixel", FramePart::compositing},
    {"sample_columns", FramePart::compositing},   /* the separable sample (render_sample.h) */
    {"column_sums_of", FramePart::compositing},
    {"lerp_columns", FramePart::compositing},
    {"vshi_row_weights", FramePart::compositing}, /* the slice's row-weight tables */
    {"vshi_render_warp_image", FramePart::warp},
    {"lerp_q15", FramePart::warp},
    {"out_byte", FramePart::warp},
    {"inter_at", FramePart::warp},
    {"pos_advance", FramePart::warp},
    {"pos_split", FramePart::warp},
    {"warp_edge", FramePart::warp},   /* border pixels, bounds-checked */
    {"warp_inside", FramePart::warp}, /* pixels with all four neighbours inside */
    {"bilinear", FramePart::warp},
    {"fill_black", FramePart::warp},
    {"first_reaching", FramePart::warp}, /* a row's spans */
    {"span_within", FramePart::warp},
    {"row_span", FramePart::warp},
};

uint32_t report_u32(const FrameTrace &t, const std::string &key)
{
    const auto it = t.report.find(key);
    if (it == t.report.end())
        throw Error(t.build + " frame " + std::to_string(t.frame), "the runner reported no '" + key + "'");
    try {
        return uint32_t(std::stoul(it->second, nullptr, 0));
    } catch (const std::exception &) {
        throw Error(t.build + " frame " + std::to_string(t.frame), "'" + key + "' is not a number: " + it->second);
    }
}

uint32_t fnv_bytes(const uint8_t *p, size_t n)
{
    uint32_t h = VSH_FNV_OFFSET;
    for (size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 16777619u;
    }
    return h;
}

// The runner's results must be the host library's, bit for bit and count for count.
void compare_with_reference(const FrameTrace &t, const FrameReference &r)
{
    const uint32_t f = t.frame;
    const std::pair<const char *, uint32_t> want[] = {
        {"sphere_fnv", r.sphere_fnv}, {"words_fnv", r.words_fnv},         {"rle_bytes", r.rle_bytes},
        {"kept", r.kept},             {"inter_w", r.inter_w},             {"inter_h", r.inter_h},
        {"image_fnv_0", r.image_fnv[0]}, {"image_fnv_1", r.image_fnv[1]}, {"slices", r.slices[f]},
        {"visited", r.visited[f]},    {"shaded", r.shaded[f]},            {"samples", r.samples[f]},
        {"skipped", r.skipped[f]},
    };
    for (const auto &[key, value] : want) {
        const uint32_t got = report_u32(t, key);
        if (got != value)
            throw Error(t.build + " frame " + std::to_string(f),
                        std::string("qemu's ") + key + " " + std::to_string(got) + " is not the host's "
                            + std::to_string(value));
    }
}

void split_by_part(FrameTrace &t)
{
    for (const auto &[function, s] : t.counts.per_symbol) {
        FramePart p;
        if (!part_of(function, p))
            throw Error(t.build + " frame " + std::to_string(t.frame),
                        "the trace ran '" + function + "', which is in no part (tools/vsh/mips/framecost.cpp kParts)");
        PartCost &c = t.parts[size_t(p)];
        c.instructions += s.instructions;
        c.cycles += s.cycles;
        c.multiplies += s.multiplies;
        c.functions.push_back(function);
    }
}

} // namespace

const char *part_name(FramePart p)
{
    switch (p) {
    case FramePart::traversal: return "traversal";
    case FramePart::shading: return "shading";
    case FramePart::compositing: return "compositing";
    case FramePart::warp: return "warp";
    }
    return "?";
}

bool part_of(const std::string &function, FramePart &part)
{
    const std::string base = function.substr(0, function.find('.'));
    for (const PartEntry &e : kParts)
        if (base == e.function) {
            part = e.part;
            return true;
        }
    return false;
}

FrameReference render_frame_reference()
{
    FrameReference r;
    std::vector<uint8_t> samples(XC_FRAME_VOXELS);
    xc_frame_sphere(samples.data());
    const Volume sphere = make_sphere();
    if (sphere.bytes.size() != samples.size() || std::memcmp(sphere.bytes.data(), samples.data(), samples.size()) != 0)
        throw Error("frame_scene.h", "its integer sphere is not make_sphere's (tools/vsh/io/generate.cpp)");
    r.sphere_fnv = fnv_bytes(samples.data(), samples.size());

    uint8_t map[256];
    xc_frame_classify_map(map);
    vsh_volume vol{samples.data(), VSH_SCALAR_U8, XC_FRAME_N, XC_FRAME_N, XC_FRAME_N};
    vsh_normalize_params np{};
    np.classify = map;
    np.weight_q8[0] = np.weight_q8[1] = np.weight_q8[2] = 256; // 1.0 in UQ8.8
    std::vector<uint32_t> words(XC_FRAME_VOXELS);
    check(vsh_normalize(&vol, &np, words.data(), words.size()), "vsh_normalize", "the frame's sphere");
    r.words_fnv = vsh_fnv1a_words(VSH_FNV_OFFSET, words.data(), words.size());

    std::vector<uint8_t> opacity(XC_FRAME_MATERIALS * 256u);
    xc_frame_opacity(opacity.data());
    size_t need = 0;
    check(vsh_rle_measure(words.data(), words.size(), XC_FRAME_N, XC_FRAME_N, XC_FRAME_N, opacity.data(),
                          XC_FRAME_MATERIALS, VSH_RLE_BOTH, &need),
          "vsh_rle_measure");
    std::vector<uint32_t> rle_memory((need + 3) / 4);
    vsh_rle_volume rle;
    check(vsh_rle_build(&rle, words.data(), words.size(), XC_FRAME_N, XC_FRAME_N, XC_FRAME_N, opacity.data(),
                        XC_FRAME_MATERIALS, VSH_RLE_BOTH, rle_memory.data(), rle_memory.size() * 4),
          "vsh_rle_build");
    r.rle_bytes = uint32_t(rle.bytes);
    r.kept = rle.kept;

    vsh_material m[XC_FRAME_MATERIALS];
    xc_frame_materials(m);
    std::vector<uint32_t> material_table(XC_FRAME_MATERIALS * VSH_MATERIAL_ROW_WORDS);
    check(vsh_material_table_build(m, XC_FRAME_MATERIALS, material_table.data(), material_table.size() * 4),
          "vsh_material_table_build");
    vsh_shader_config c{};
    c.kernel = VSH_KERNEL_QUARTER;
    c.layout = VSH_LAYOUT_QUARTER;
    c.tables = vsh_rom_tables(VSH_LAYOUT_QUARTER);
    c.table_bytes = vsh::size_of(vsh_tables_size, "vsh_tables_size", VSH_LAYOUT_QUARTER);
    c.materials = material_table.data();
    c.material_bytes = material_table.size() * 4;
    c.n_materials = XC_FRAME_MATERIALS;
    c.sides = VSH_ONE_SIDED;
    if (!c.tables)
        throw Error("host library", "built without ROM tables (VSH_OPT_ROM_TABLES)");
    vsh_shader shader;
    check(vsh_shader_init(&shader, &c), "vsh_shader_init");

    vsh_render_params rp{};
    xc_frame_view_params(&rp);
    vsh_render_view view;
    check(vsh_render_view_init(&view, &rp), "vsh_render_view_init");
    r.inter_w = view.inter_w;
    r.inter_h = view.inter_h;
    size_t ws_bytes = 0;
    check(vsh_render_rle_workspace_size(&view, &ws_bytes), "vsh_render_rle_workspace_size");
    std::vector<uint32_t> workspace((ws_bytes + 3) / 4);
    std::vector<uint8_t> image(size_t(XC_FRAME_WIDTH) * XC_FRAME_WIDTH * 3);
    for (uint32_t f = 0; f < 2; ++f) {
        vsh_light light;
        check(xc_frame_light(f, &light), "vsh_light_from_codes");
        check(vsh_shader_set_light(&shader, light), "vsh_shader_set_light");
        vsh_rle_stats st{};
        check(vsh_render_rle(&view, &rle, vsh_rle_span_shader, &shader, workspace.data(), workspace.size() * 4,
                             image.data(), image.size(), &st),
              "vsh_render_rle", "frame " + std::to_string(f));
        r.image_fnv[f] = fnv_bytes(image.data(), image.size());
        r.slices[f] = st.slices;
        r.visited[f] = uint32_t(st.visited);
        r.shaded[f] = uint32_t(st.shaded);
        r.samples[f] = uint32_t(st.samples);
        r.skipped[f] = uint32_t(st.skipped);
    }
    return r;
}

std::vector<FrameTrace> trace_frames(const FrameCostConfig &config, const FrameReference &reference)
{
    struct Run {
        FrameTrace trace;
        std::vector<std::string> argv;
        std::filesystem::path out;
        std::string error;
    };
    const std::filesystem::path xc = config.build / "crosscheck" / "r3000-be";
    const std::filesystem::path work = config.build / "framecost" / "work";
    std::error_code ec;
    std::filesystem::create_directories(work, ec);
    if (ec)
        throw Error(work.string(), "cannot create the folder: " + ec.message());
    std::vector<Run> runs;
    struct Build {
        const char *name, *file;
    };
    const Build builds[] = {{kProductionBuild, "frame_runner"}, {kOutOfLineBuild, "frame_runner_ool"}};
    for (const auto &[build, file] : builds) {
        const std::filesystem::path runner = xc / file;
        const TextRanges ranges = read_text_ranges(runner.string() + ".map", "make framecost");
        const std::string filter = dfilter_of(ranges, kFrameObjects, runner);
        for (uint32_t f = 0; f < 2; ++f) {
            Run r;
            r.trace.build = build;
            r.trace.frame = f;
            r.argv = {config.qemu, "-cpu", "4Kc", "-d", "in_asm,exec,nochain", "-dfilter", filter, runner.string(),
                      std::to_string(f)};
            r.out = work / (std::string(file) + "_" + std::to_string(f) + ".out");
            runs.push_back(std::move(r));
        }
    }
    std::mutex mutex;
    run_in_parallel(runs.size(), config.jobs, [&](size_t i) {
        Run &r = runs[i];
        const std::string label = r.trace.build + " frame " + std::to_string(r.trace.frame);
        {
            std::lock_guard<std::mutex> lock(mutex);
            progress("qemu trace: " + label);
        }
        try {
            TraceAnalyzer analyzer(config.model);
            const int status = run_streaming_stderr(r.argv, r.out, [&](std::string_view c) { analyzer.feed(c); });
            const RunnerReport report = read_runner_report(r.out);
            if (status != 0 || !report.error.empty())
                throw Error(label, "runner failed (exit status " + std::to_string(status) + ")"
                                       + (report.error.empty() ? std::string() : ": " + report.error)
                                       + "; command: " + command_line(r.argv));
            r.trace.report = report.values;
            r.trace.counts = analyzer.finish();
        } catch (const Error &e) {
            r.error = e.subject() + ": " + e.what();
        } catch (const std::exception &e) {
            r.error = label + ": " + e.what();
        }
        std::lock_guard<std::mutex> lock(mutex);
        progress("qemu trace: " + label + (r.error.empty() ? " done" : " FAILED"));
    });
    std::vector<FrameTrace> traces;
    for (Run &r : runs) {
        if (!r.error.empty())
            throw Error("framecost", r.error);
        if (r.trace.counts.scopes != 1)
            throw Error(r.trace.build + " frame " + std::to_string(r.trace.frame),
                        "expected one measured frame, the trace has " + std::to_string(r.trace.counts.scopes));
        compare_with_reference(r.trace, reference);
        split_by_part(r.trace);
        traces.push_back(std::move(r.trace));
    }
    return traces;
}

} // namespace vsh
