// frames_main.cpp - `frames`: volshade's run-length renderer and VolPack, frame by frame on three volumes; table, PNGs, JSON.
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_volume.hpp"
#include "cli_main.hpp"
#include "base/error.hpp"
#include "frames_report.hpp"
#include "frames_run.hpp"
#include "frames_volume.hpp"
#include "shading/layout_tables.hpp"
#include "machine.hpp"
#include "progress_line.hpp"
#include "base/text_table.hpp"

namespace vsh::bench {
namespace {

struct Options {
    std::string json = "build/bench/results.json";
    std::string shared;
    std::string den = brainsmall_default_path().string();
    std::string png_dir = "build/bench";
    std::string volumes = "cthead,sphere,brainsmall";
    int rounds = 3;
    std::string copies = "per-axis";
    bool den_given = false; // --den on the command line
};

std::string load_average()
{
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    in >> a >> b >> c;
    return a + " " + b + " " + c;
}

std::string ramps_text(const FrameVolume &v)
{
    const FrameRamps &r = v.ramps;
    return "value ramp " + std::to_string(r.value_lo) + " -> " + std::to_string(r.value_hi) + ", gradient code ramp " +
           std::to_string(r.grad_lo) + " -> " + std::to_string(r.grad_hi);
}

int run(const Options &o)
{
    if (o.rounds < 1)
        throw Error("--rounds", "at least 1 timed pass is needed");
    std::vector<std::string> names;
    {
        std::istringstream in(o.volumes);
        std::string item;
        while (std::getline(in, item, ','))
            if (item == "cthead" || item == "sphere" || item == "brainsmall")
                names.push_back(item);
            else if (!item.empty())
                throw Error("--volumes", "unknown volume '" + item + "' (known: cthead, sphere, brainsmall)");
    }
    if (names.empty())
        throw Error("--volumes", "no volume selected");

    const Machine m = describe_machine();
    FramesInfo info;
    info.clock = "thread CPU time (CLOCK_THREAD_CPUTIME_ID) per frame; wall time kept in the JSON; " +
                 std::to_string(o.rounds) + " timed passes of the 36 frames after one warm-up pass, the three "
                 "renderers one after another within each frame, in an order rotating from frame to frame";
    info.volpack_setup = VolpackFrames::setup_note();
    info.volshade_setup =
        "vsh_rle_build once (the run copies the cameras' principal axes read, rle.h) from the packed voxels and a 256 x 256 opacity table that keeps "
        "exactly the voxels VolPack keeps (value ramp x gradient ramp >= 0.05); ERT 62259 (0.95 in Q16); paper128 "
        "tables; plan: material = value, 256 scene materials (alpha = value ramp, mag_lo/mag_hi = gradient ramp, Ka "
        "0.15 Kd 0.85, one white light, one-sided), vsh_plan_build per light, vsh_rle_span_plan; table: material = "
        "classified opacity, vsh_material_table_build of 256 materials with alpha = index, paper128 kernel, "
        "vsh_shader_set_light per light, vsh_rle_span_shader; per frame vsh_render_rle (+ vsh_render_view_init for a "
        "view move)";
    info.orbits = orbit_description();

    progress_line("building the N.L tables");
    const LayoutTables tables;
    std::vector<FrameRow> rows;
    for (const std::string &name : names) {
        // A missing default input skips its volume (said on stderr and in the JSON); a missing
        // file named on the command line is an error (read below).
        std::error_code ec;
        const std::filesystem::path input = name == "cthead" ? cthead_file(shared_folder(o.shared))
                                            : name == "brainsmall" ? std::filesystem::path(o.den)
                                                                   : std::filesystem::path();
        const bool named = name == "cthead" ? !o.shared.empty() : name == "brainsmall" && o.den_given;
        if (!input.empty() && !named && !std::filesystem::exists(input, ec)) {
            progress_line(name + ": " + input.string() + " not found; skipped");
            info.volume_notes.push_back(name + ": skipped, " + input.string() + " not found");
            continue;
        }
        FrameVolume v = name == "cthead"   ? load_frame_cthead(shared_folder(o.shared))
                        : name == "sphere" ? load_frame_sphere()
                                           : load_frame_brainsmall(o.den);
        VolumeFrames f = run_volume_frames(v, tables, o.rounds, o.copies == "two");
        rows.insert(rows.end(), f.rows.begin(), f.rows.end());
        std::string note = v.label + ": " + v.source + "; " + v.volume.dims_string() + ", spacing " +
                           v.volume.aspect_string() + "; " + ramps_text(v) + "; kept " +
                           std::to_string(f.rows.front().kept) + " of " + std::to_string(v.volume.voxels()) +
                           " voxels; vpClassifyVolume " + fixed(f.volpack_classify_s * 1e3, 1) + " ms (raw voxels " +
                           std::to_string(f.volpack_raw_bytes) + " B), vsh_rle_measure + build " +
                           fixed(f.rle_build_s * 1e3, 1) + " ms";
        for (const std::string &n : f.image_notes)
            note += "; " + n;
        info.volume_notes.push_back(note);
        if (!o.png_dir.empty()) {
            const std::string png = o.png_dir + "/frames_" + v.label + ".png";
            std::vector<const RgbImage *> panels;
            for (const RgbImage &p : f.pictures)
                panels.push_back(&p);
            write_png(side_by_side(panels, f.captions), png);
            progress_line("wrote " + png);
        }
    }
    if (rows.empty())
        throw Error("--volumes", "none of the selected volumes could be read");
    info.machine = m.cpu_model + ", " + std::to_string(m.logical_cpus) + " logical CPUs, load average " +
                   load_average() + " at the end, " + m.compiler + ", started " + m.date_utc;

    print_frames_report(std::cout, rows, info);
    if (!o.json.empty()) {
        merge_frames_json(o.json, rows, info);
        std::cout << "\nwrote frames[] into " << o.json << "\n";
    }
    return 0;
}

} // namespace
} // namespace vsh::bench

int main(int argc, char **argv)
{
    return vsh::bench::run_guarded("frames", [&] {
        vsh::bench::Options o;
        CLI::App app{"frames - volshade's run-length shear-warp (vsh_render_rle) and VolPack "
                     "(vpShadeTable + vpRenderClassifiedVolume), frame by frame, same classification, view and light"};
        app.add_option("--json", o.json, "results file to merge frames[] into (written atomically; empty: none)")
            ->capture_default_str();
        app.add_option("--shared", o.shared, "shared folder holding data/cthead/ (default: $VSH_SHARED_DIR, else ../shared)");
        app.add_option("--den", o.den, "VolPack's brainsmall.den (Debian package libvolpack1-dev)")->capture_default_str();
        app.add_option("--volumes", o.volumes, "comma-separated: cthead, sphere, brainsmall")->capture_default_str();
        app.add_option("--rounds", o.rounds, "timed passes over each orbit's 36 frames")->capture_default_str();
        app.add_option("--copies", o.copies,
                       "run copies: per-axis (the copy whose lines are adjacent for each camera's principal axis) or "
                       "two (VSH_RLE_BOTH: x and y runs, a y-axis view reads its lines ny apart)")
            ->check(CLI::IsMember({"per-axis", "two"}))
            ->capture_default_str();
        app.add_option("--png-dir", o.png_dir, "folder for frames_<volume>.png, one frame of each renderer "
                                               "(empty: none)")
            ->capture_default_str();
        const int parsed = vsh::bench::parse_command_line(app, argc, argv, "frames");
        o.den_given = app.count("--den") > 0;
        return parsed >= 0 ? parsed : vsh::bench::run(o);
    });
}
