// cmd_framecost.cpp - `vsh framecost`: the R3000 frame's modelled cycles by part, as a table and as frames_r3000 JSON.
#include "cli/cmd_framecost.hpp"

#include <iostream>
#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/progress.hpp"
#include "base/text_table.hpp"
#include "base/vsh_api.hpp"
#include "cli/target_options.hpp"
#include "mips/framecost.hpp"

extern "C" {
#include "../../crosscheck/frame_scene.h"
}

namespace vsh {
namespace {

constexpr double kClockHz = 40e6; // the R3000 board of the issue

const FrameTrace &find_trace(const std::vector<FrameTrace> &traces, const std::string &build, uint32_t frame)
{
    for (const FrameTrace &t : traces)
        if (t.build == build && t.frame == frame)
            return t;
    throw Error("framecost", "no " + build + " trace of frame " + std::to_string(frame));
}

std::string count(uint64_t n) { return std::to_string(n); }

std::string share(uint64_t part, uint64_t total) { return total ? fixed(100.0 * double(part) / double(total), 1) + "%" : "-"; }

// The unit each part's work is counted in, and its number in this frame.
struct Unit {
    const char *name;
    uint32_t n;
};

Unit unit_of(FramePart p, const FrameReference &r, uint32_t f)
{
    switch (p) {
    case FramePart::traversal: return {"visited voxel", r.visited[f]};
    case FramePart::shading: return {"shaded voxel", r.shaded[f]};
    case FramePart::compositing: return {"sample", r.samples[f]};
    case FramePart::warp: return {"output pixel", XC_FRAME_WIDTH * XC_FRAME_WIDTH};
    }
    return {"", 1};
}

void print_frame(std::ostream &out, const FrameTrace &ool, const FrameTrace &prod, const FrameReference &r)
{
    const uint32_t f = ool.frame;
    out << "\nframe " << f << (f == 0 ? " (first light)" : " (the light moved: vsh_shader_set_light, no rebuild)")
        << "\n";
    TextTable t({"part (out-of-line build)", "instructions", "multiplies", "cycles", "share", "cycles per unit"});
    for (size_t p = 0; p < kFrameParts; ++p) {
        const PartCost &c = ool.parts[p];
        const Unit u = unit_of(FramePart(p), r, f);
        t.add({part_name(FramePart(p)), count(c.instructions), count(c.multiplies), count(c.cycles),
               share(c.cycles, ool.counts.cycles),
               u.n ? fixed(double(c.cycles) / u.n, 1) + " per " + u.name : "-"});
    }
    t.add({"total", count(ool.counts.instructions), count(ool.counts.multiplies), count(ool.counts.cycles), "100%",
           fixed(kClockHz / double(ool.counts.cycles), 2) + " frames/s at 40 MHz"});
    t.print(out);
    const PartCost &pt = prod.parts[size_t(FramePart::traversal)], &pc = prod.parts[size_t(FramePart::compositing)],
                   &ps = prod.parts[size_t(FramePart::shading)], &pw = prod.parts[size_t(FramePart::warp)];
    TextTable p({"part (production build)", "instructions", "multiplies", "cycles", "share"});
    p.add({"traversal + compositing (inlined)", count(pt.instructions + pc.instructions),
           count(pt.multiplies + pc.multiplies), count(pt.cycles + pc.cycles),
           share(pt.cycles + pc.cycles, prod.counts.cycles)});
    p.add({"shading", count(ps.instructions), count(ps.multiplies), count(ps.cycles), share(ps.cycles, prod.counts.cycles)});
    p.add({"warp", count(pw.instructions), count(pw.multiplies), count(pw.cycles), share(pw.cycles, prod.counts.cycles)});
    p.add({"total", count(prod.counts.instructions), count(prod.counts.multiplies), count(prod.counts.cycles), "100%"});
    p.print(out);
    const double extra = double(ool.counts.cycles) / double(prod.counts.cycles) - 1.0;
    out << "production: " << fixed(kClockHz / double(prod.counts.cycles), 2) << " frames/s at 40 MHz; the out-of-line "
        << "build costs " << fixed(100.0 * extra, 1) << "% more (calls, spills)\n";
}

nlohmann::ordered_json part_json(const PartCost &c)
{
    return {{"instructions", c.instructions}, {"cycles", c.cycles}, {"multiplies", c.multiplies}};
}

nlohmann::ordered_json frame_json(const std::vector<FrameTrace> &traces, const FrameReference &r)
{
    const uint32_t f = 1;
    const FrameTrace &ool = find_trace(traces, kOutOfLineBuild, f), &prod = find_trace(traces, kProductionBuild, f);
    const FrameTrace &prod_first = find_trace(traces, kProductionBuild, 0);
    nlohmann::ordered_json split, detail, prod_split;
    for (size_t p = 0; p < kFrameParts; ++p) {
        split[part_name(FramePart(p))] = ool.parts[p].cycles;
        detail[part_name(FramePart(p))] = part_json(ool.parts[p]);
    }
    const PartCost &pt = prod.parts[size_t(FramePart::traversal)], &pc = prod.parts[size_t(FramePart::compositing)];
    prod_split["traversal_and_compositing"] = pt.cycles + pc.cycles;
    prod_split["shading"] = prod.parts[size_t(FramePart::shading)].cycles;
    prod_split["warp"] = prod.parts[size_t(FramePart::warp)].cycles;
    return {{"volume", "sphere"},
            {"width", XC_FRAME_WIDTH},
            {"height", XC_FRAME_WIDTH},
            {"scenario", "light orbit"},
            {"kernel", "quarter"},
            {"frame", f},
            {"cycles", prod.counts.cycles},
            {"fps_40mhz", kClockHz / double(prod.counts.cycles)},
            {"split", split},
            {"split_build", "out-of-line"},
            {"split_total_cycles", ool.counts.cycles},
            {"split_detail", detail},
            {"production_split", prod_split},
            {"instructions", prod.counts.instructions},
            {"multiplies", prod.counts.multiplies},
            {"stall_cycles", prod.counts.stall_cycles},
            {"first_frame_cycles", prod_first.counts.cycles},
            {"visited", r.visited[f]},
            {"shaded", r.shaded[f]},
            {"samples", r.samples[f]},
            {"skipped", r.skipped[f]},
            {"kept", r.kept},
            {"rle_bytes", r.rle_bytes},
            {"model", "core cycles: 1 per instruction, MULT 12 with the MFLO interlock, DIV 35; "
                      "no data-cache misses"}};
}

} // namespace

CLI::App *add_framecost_command(CLI::App &app, FrameCostOptions &o)
{
    CLI::App *c = app.add_subcommand(
        "framecost", "The R3000 frame: modelled cycles of one shaded 128^3 sphere frame at 128x128 (run-length "
                     "shear-warp, quarter kernel, light orbit) from qemu traces of the firmware, split into "
                     "traversal, shading, compositing and warp; frames/s at 40 MHz");
    c->add_option("--build", o.build, "build folder (crosscheck/r3000-be/frame_runner*, from make framecost)")
        ->capture_default_str();
    c->add_option("--qemu", o.qemu, "qemu user-mode emulator for big-endian MIPS")->capture_default_str();
    c->add_option("--jobs", o.jobs, "qemu traces run at once (four in all)")->capture_default_str();
    c->add_option("--json-file", o.json_file, "also write {\"frames_r3000\": [...]} (results.json's format) here");
    return c;
}

void run_framecost(const FrameCostOptions &o)
{
    check_jobs(o.jobs);
    progress("host reference: the same scene and frames on the host library");
    const FrameReference ref = render_frame_reference();
    FrameCostConfig cfg;
    cfg.build = o.build;
    cfg.qemu = o.qemu;
    cfg.jobs = o.jobs;
    const std::vector<FrameTrace> traces = trace_frames(cfg, ref);
    std::cout << "R3000 frame: 128^3 sphere, " << XC_FRAME_WIDTH << "x" << XC_FRAME_WIDTH
              << ", run-length shear-warp (vsh_render_rle), quarter kernel, one light, light orbit\n"
              << "kept " << ref.kept << " voxels (" << ref.rle_bytes << " bytes of runs, both copies); per frame: "
              << ref.visited[1] << " visited, " << ref.shaded[1] << " shaded, " << ref.samples[1] << " samples, "
              << ref.skipped[1] << " skips over terminated pixels\n"
              << "qemu = host: sphere, words, runs, counts and both images bit for bit\n"
              << "model: core cycles (1 per instruction, MULT 12 with the MFLO interlock, DIV 35), no data-cache "
                 "misses\n";
    for (uint32_t f = 0; f < 2; ++f)
        print_frame(std::cout, find_trace(traces, kOutOfLineBuild, f), find_trace(traces, kProductionBuild, f), ref);
    if (!o.json_file.empty()) {
        nlohmann::ordered_json doc;
        doc["frames_r3000"] = nlohmann::ordered_json::array({frame_json(traces, ref)});
        write_file_atomically(o.json_file, doc.dump(2) + "\n");
        progress("wrote " + o.json_file);
    }
}

} // namespace vsh
