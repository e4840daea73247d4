// frames_report.cpp - the frames table, the three targets per row, and frames[] in results.json.
#include "frames_report.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "json_file.hpp"
#include "base/text_table.hpp"

namespace vsh::bench {
namespace {

using nlohmann::json;

double ratio(double a, double b) { return b > 0 ? a / b : 0.0; }

std::string kb(size_t bytes) { return fixed(double(bytes) / 1024.0, 0); }

json spread(const FrameSpread &s) { return {{"median", s.median}, {"min", s.min}, {"max", s.max}, {"frames", s.count}}; }

json times(const RendererTimes &t)
{
    return {{"total_ms", spread(t.total)}, {"setup_ms", spread(t.setup)}, {"render_ms", spread(t.render)},
            {"wall_total_ms", spread(t.wall)}};
}

json split(const FrameSplit &s)
{
    return {{"composite_ms", s.composite_ms}, {"warp_ms", s.warp_ms}, {"span_calls", s.span_calls},
            {"span_replay_ms", s.span_ms}, {"span_one_call_ms", s.span_bulk_ms}};
}

json row_json(const FrameRow &r)
{
    return {{"volume", r.volume},
            {"scenario", r.scenario},
            {"width", r.width},
            {"height", r.height},
            {"volshade_ms", r.plan.total.median},
            {"volpack_ms", r.volpack.total.median},
            {"ratio", ratio(r.plan.total.median, r.volpack.total.median)},
            {"volshade_table_ms", r.table.total.median},
            {"ratio_table", ratio(r.table.total.median, r.volpack.total.median)},
            {"voxels_visited", r.visited},
            {"voxels_shaded", r.shaded},
            {"samples", r.samples},
            {"terminated_jumps", r.skipped},
            {"counts_range", {{"visited", {r.visited_min, r.visited_max}},
                              {"shaded", {r.shaded_min, r.shaded_max}},
                              {"samples", {r.samples_min, r.samples_max}}}},
            {"rle_bytes", r.rle_bytes},
            {"rle_copies", r.rle_copies},
            {"rle_bytes_all_copies", r.rle_bytes_all},
            {"volpack_bytes", r.volpack_bytes},
            {"kept_voxels", r.kept},
            {"volume_voxels", r.voxels},
            {"volshade_plan", times(r.plan)},
            {"volshade_plan_split", split(r.plan_split)},
            {"volshade_table_split", split(r.table_split)},
            {"volshade_table", times(r.table)},
            {"volpack", times(r.volpack)},
            {"timed_frames", r.plan.total.count},
            {"passes", r.rounds}};
}

} // namespace

void print_frames_report(std::ostream &out, const std::vector<FrameRow> &rows, const FramesInfo &info)
{
    out << "\n== Frames: volshade's run-length shear-warp (vsh_render_rle) against VolPack "
           "(vpShadeTable + vpRenderClassifiedVolume) ==\n"
        << info.machine << "\n" << info.clock << "\n\n";
    TextTable t({"volume", "scenario", "image", "volshade plan ms", "volshade table ms", "VolPack ms",
                 "ratio plan", "ratio table", "VolPack shade ms", "plan set-up ms", "visited", "shaded", "samples",
                 "rle KiB", "VolPack KiB"});
    for (const FrameRow &r : rows)
        t.add({r.volume, r.scenario, std::to_string(r.width) + "x" + std::to_string(r.height),
               fixed(r.plan.total.median, 3) + " (" + fixed(r.plan.total.min, 2) + ".." + fixed(r.plan.total.max, 2) + ")",
               fixed(r.table.total.median, 3) + " (" + fixed(r.table.total.min, 2) + ".." + fixed(r.table.total.max, 2) +
                   ")",
               fixed(r.volpack.total.median, 3) + " (" + fixed(r.volpack.total.min, 2) + ".." +
                   fixed(r.volpack.total.max, 2) + ")",
               fixed(ratio(r.plan.total.median, r.volpack.total.median), 2),
               fixed(ratio(r.table.total.median, r.volpack.total.median), 2), fixed(r.volpack.setup.median, 3),
               fixed(r.plan.setup.median, 3), fixed(r.visited, 0), fixed(r.shaded, 0), fixed(r.samples, 0),
               kb(r.rle_bytes), kb(r.volpack_bytes)});
    t.print(out);
    out << "\nms: median over the timed frames (min..max), thread CPU time; set-up = the light or view change "
           "(VolPack: vpSetLight or VP_VIEW + vpShadeTable; plan: vsh_plan_build or vsh_render_view_init; table: "
           "vsh_shader_set_light or vsh_render_view_init)\n";

    out << "\nWhere a volshade frame goes (separate pass, medians over the orbit; table shading | plan shading):\n";
    TextTable d({"volume", "scenario", "composite ms", "warp ms", "span calls", "voxels per call", "shading ms (replayed)", "same voxels, 1 call"});
    for (const FrameRow &r : rows) {
        const FrameSplit &t = r.table_split, &p = r.plan_split;
        d.add({r.volume, r.scenario, fixed(t.composite_ms, 3) + " | " + fixed(p.composite_ms, 3),
               fixed(t.warp_ms, 3) + " | " + fixed(p.warp_ms, 3), fixed(t.span_calls, 0),
               fixed(t.span_calls > 0 ? r.shaded / t.span_calls : 0.0, 2),
               fixed(t.span_ms, 3) + " | " + fixed(p.span_ms, 3),
               fixed(t.span_bulk_ms, 3) + " | " + fixed(p.span_bulk_ms, 3)});
    }
    d.print(out);

    out << "\nTargets (issue 15):\n";
    for (const FrameRow &r : rows) {
        const double rp = ratio(r.plan.total.median, r.volpack.total.median);
        const double rt = ratio(r.table.total.median, r.volpack.total.median);
        out << "  " << r.volume << " " << r.scenario << ": ratio <= 1.0: plan " << (rp <= 1.0 ? "met" : "MISSED")
            << " (" << fixed(rp, 2) << "), table " << (rt <= 1.0 ? "met" : "MISSED") << " (" << fixed(rt, 2) << ")";
        if (r.scenario == "light_orbit")
            out << "; <= 0.5: plan " << (rp <= 0.5 ? "met" : "MISSED") << ", table " << (rt <= 0.5 ? "met" : "MISSED");
        out << "\n";
    }
    for (const FrameRow &r : rows)
        if (r.scenario == "light_orbit")
            out << "  " << r.volume << ": rle_bytes <= volpack_bytes: "
                << (r.rle_bytes <= r.volpack_bytes ? "met" : "MISSED") << " (" << r.rle_bytes << " vs "
                << r.volpack_bytes << ", " << fixed(ratio(double(r.rle_bytes), double(r.volpack_bytes)), 2)
                << "x; copies " << r.rle_copies << "; all three copies " << r.rle_bytes_all << ", "
                << fixed(ratio(double(r.rle_bytes_all), double(r.volpack_bytes)), 2) << "x)\n";
    out << "\nSet-up:\n  VolPack: " << info.volpack_setup << "\n  volshade: " << info.volshade_setup << "\n  orbits: "
        << info.orbits << "\n";
    for (const std::string &n : info.volume_notes)
        out << "  " << n << "\n";
}

void merge_frames_json(const std::filesystem::path &path, const std::vector<FrameRow> &rows, const FramesInfo &info)
{
    json j = json::object();
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        json old = json::parse(text.str(), nullptr, false);
        if (old.is_object())
            j = std::move(old);
    }
    json frames = json::array();
    for (const FrameRow &r : rows)
        frames.push_back(row_json(r));
    j["frames"] = frames;
    j["frames_setup"] = {{"machine", info.machine},
                         {"clock", info.clock},
                         {"volpack", info.volpack_setup},
                         {"volshade", info.volshade_setup},
                         {"orbits", info.orbits},
                         {"volumes", info.volume_notes},
                         {"volshade_ms_is", "the plan shading (material = value); volshade_table_ms the table "
                                            "kernel on material = classified opacity"}};
    // The R3000 frame of `make framecost` (docs/r3000-frame.md), when it has been measured.
    const std::filesystem::path r3000 = path.parent_path().parent_path() / "framecost" / "frames_r3000.json";
    if (std::filesystem::exists(r3000, ec)) {
        std::ifstream in(r3000);
        std::stringstream text;
        text << in.rdbuf();
        const json r = json::parse(text.str(), nullptr, false);
        if (r.is_object() && r.contains("frames_r3000"))
            j["frames_r3000"] = r["frames_r3000"];
    }
    write_json_file(path, j);
}

} // namespace vsh::bench
