// cmd_demo.cpp - `vsh demo`: options, the list of volumes (built-in, CT head, --raw), the shared tables and light, the figures, the light-orbit GIF.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <system_error>

#include "base/error.hpp"
#include "base/parse.hpp"
#include "base/progress.hpp"
#include "base/text_table.hpp"
#include "cli/commands.hpp"
#include "image/anim_out.hpp"
#include "io/generate.hpp"
#include "io/raw_io.hpp"
#include "io/shared_data.hpp"
#include "render/figures.hpp"
#include "render/render_frames.hpp"
#include "render/render_run.hpp"
#include "shading/demo.hpp"

namespace vsh {
namespace {

struct Selection {
    bool sphere = false, phantom = false, cthead = false;
};

Selection parse_selection(const std::string &list)
{
    Selection s;
    std::string item;
    std::istringstream in(list);
    while (std::getline(in, item, ',')) {
        if (item == "sphere")
            s.sphere = true;
        else if (item == "phantom")
            s.phantom = true;
        else if (item == "cthead")
            s.cthead = true;
        else if (!item.empty())
            throw Error("--volumes", "unknown volume '" + item + "' (known: sphere, phantom, cthead)");
    }
    return s;
}

int resolved_runs(const DemoOptions &o)
{
    const bool given = o.runs_option && o.runs_option->count() > 0;
    if (given && o.runs < 1)
        throw Error("--runs", "must be at least 1, got " + std::to_string(o.runs));
    if (given)
        return o.runs;
    return o.quick ? 1 : 7;
}

void print_setup(const LightSetup &l, const LayoutTables &tables, vsh_sides sides, int runs)
{
    std::cout << "light: towards (" << fixed(l.requested.x, 4) << ", " << fixed(l.requested.y, 4) << ", "
              << fixed(l.requested.z, 4) << "), integer vector (" << l.integer[0] << ", " << l.integer[1] << ", "
              << l.integer[2] << ") -> codes phi " << int(l.light.phi) << ", theta " << int(l.light.theta)
              << "; grid direction (" << fixed(l.grid.x, 4) << ", " << fixed(l.grid.y, 4) << ", " << fixed(l.grid.z, 4)
              << ") is " << fixed(l.error_degrees, 3) << " degrees from the requested one; Q1.14 (" << l.q14[0] << ", "
              << l.q14[1] << ", " << l.q14[2] << ")\n";
    std::cout << "lighting: " << (sides == VSH_TWO_SIDED ? "two-sided |N·L|" : "one-sided max(0, N·L)")
              << "; timing: median of " << runs << " run" << (runs == 1 ? "" : "s") << "\n";
    std::cout << "tables:";
    for (vsh_layout layout : LayoutTables::layouts()) {
        const char *name = vsh_layout_name(layout);
        std::cout << " " << (name ? name : "?") << " " << tables.bytes(layout) << " B;";
    }
    std::cout << " lut " << VSH_LUT_BYTES << " B per light (rebuilt from quarter tables)\n\n";
}

} // namespace

CLI::App *add_demo_command(CLI::App &app, DemoOptions &o)
{
    CLI::App *demo = app.add_subcommand(
        "demo", "Normalize, shade with every kernel, compare with a float reference; print tables, write PNGs");
    demo->add_option("--out", o.out_dir, "folder for the PNGs")->capture_default_str();
    o.runs_option = demo->add_option("--runs", o.runs, "timed runs per kernel; the median is reported (default 7)");
    demo->add_flag("--quick", o.quick, "one timed run per kernel unless --runs is given (for tests)");
    demo->add_option("--shared", o.shared_dir,
                     "shared folder holding data/cthead/ (default: $VSH_SHARED_DIR, else ../shared)");
    demo->add_flag("--two-sided", o.two_sided, "two-sided lighting |N·L| instead of one-sided max(0, N·L)");
    demo->add_option("--light", o.light, "light direction X,Y,Z (any scale)")->capture_default_str();
    demo->add_option("--raw", o.raw, "also shade this raw volume (needs --dims and --type)");
    demo->add_option_function<std::string>(
        "--max-voxels", [](const std::string &t) { set_max_voxels(parse_max_voxels(t, "--max-voxels")); },
        "most voxels an input volume may have (default: $VSH_MAX_VOXELS, else 1073741824 = 1024^3)");
    demo->add_option("--dims", o.dims, "dimensions of --raw, NXxNYxNZ (e.g. 256x256x113)");
    demo->add_option("--type", o.type, "sample type of --raw: u8, s8, u16, s16");
    demo->add_option("--endian", o.endian, "byte order of --raw: little or big")->capture_default_str();
    demo->add_option("--aspect", o.aspect, "voxel spacing of --raw, X:Y:Z (e.g. 1:1:2)")->capture_default_str();
    demo->add_option("--volumes", o.volumes,
                     "comma-separated built-in volumes to shade: sphere, phantom, cthead (may be empty)")
        ->capture_default_str();
    demo->add_flag("--no-figures", o.no_figures,
                   "skip the paper's figures (fig3_tables.png, fig5_sphere.png, fig6_cthead.png or fig6_phantom.png)");
    return demo;
}

// A light orbit of the CT head (else the phantom), table method, as an animated GIF: what the
// viewer shows, for a reader without a window.
static void write_orbit_gif(const std::filesystem::path &out_dir, const std::string &shared)
{
    std::error_code ec;
    const std::filesystem::path ct = cthead_path(shared_dir(shared));
    const bool have_ct = std::filesystem::exists(ct, ec);
    progress(have_ct ? "light orbit: the CT head" : "light orbit: no CT head; the phantom");
    Volume volume = have_ct ? read_cthead(ct) : make_phantom();
    const RenderScene scene = make_render_scene(volume, "cthead");
    RenderInput input(std::move(volume), scene);
    RenderSettings s;
    s.view = parse_view("oblique", "", "cthead");
    s.light = resolve_light("auto", s.view);
    s.width = s.height = 256;
    s.progress = false;
    const uint32_t frames = 36;
    const FrameSeries f = render_frames(input, s, frames, Orbit::light, true);
    const std::string gif = (out_dir / (have_ct ? "orbit_cthead.gif" : "orbit_phantom.gif")).string();
    write_animation(f.images, gif, 25);
    std::vector<double> ms = f.frame_ms;
    std::sort(ms.begin(), ms.end());
    std::cout << "light orbit: " << gif << ": " << (have_ct ? "CT head" : "phantom") << ", " << frames
              << " frames at 256x256, table method, oblique view; median " << fixed(ms[ms.size() / 2], 1)
              << " ms/frame\n";
}

void run_demo(const DemoOptions &o)
{
    const int runs = resolved_runs(o);
    const vsh_sides sides = o.two_sided ? VSH_TWO_SIDED : VSH_ONE_SIDED;
    const LightSetup light = make_light(parse_vector(o.light, "--light"), "--light");

    const Selection wanted = parse_selection(o.volumes);

    // The --raw volume is read (and its size checked) before any long step starts.
    std::optional<Volume> raw = read_raw_option({o.raw, o.dims, o.type, o.endian, o.aspect, ""});

    const std::filesystem::path out_dir = o.out_dir;
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec)
        throw Error(o.out_dir, "cannot create the output folder: " + ec.message());

    progress("building the tables of every layout");
    const LayoutTables tables;
    print_setup(light, tables, sides, runs);

    DemoContext ctx;
    ctx.out_dir = out_dir;
    ctx.runs = runs;
    ctx.sides = sides;
    ctx.light = &light;
    ctx.tables = &tables;

    bool all_ok = true;
    int shaded = 0;
    auto run = [&](Volume volume) {
        all_ok = demo_volume(make_scene(std::move(volume)), ctx, std::cout) && all_ok;
        ++shaded;
    };

    if (wanted.sphere) {
        progress("generating sphere");
        run(make_sphere());
    }
    if (wanted.phantom) {
        progress("generating phantom");
        run(make_phantom());
    }
    if (wanted.cthead) {
        const std::filesystem::path ct = cthead_path(shared_dir(o.shared_dir));
        if (std::filesystem::exists(ct, ec)) {
            progress("reading " + ct.string());
            run(read_cthead(ct));
        } else {
            std::cout << "== cthead: " << ct.string() << " not found; skipped (set --shared or VSH_SHARED_DIR)\n\n";
        }
    }
    if (raw)
        run(std::move(*raw));

    if (shaded == 0)
        std::cout << "no volume shaded (see --volumes and --raw)\n";
    else
        std::cout << "all " << shaded << " volumes: every table kernel within 1.05 x the floor's RMSE N·L: "
                  << (all_ok ? "yes" : "NO") << "\n";

    if (!o.no_figures) {
        std::cout << "\n";
        FigureSet figures;
        figures.out_dir = out_dir;
        figures.shared_dir = o.shared_dir;
        write_figures(figures, std::cout);
        write_orbit_gif(out_dir, o.shared_dir);
    }
}

} // namespace vsh
