// cmd_render.cpp - `vsh render`: read the volume or scene, render with one method or compare two, write the PNG atomically.
#include "cli/cmd_render.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <sys/resource.h>

#include "base/atomic_file.hpp"
#include "base/error.hpp"
#include "base/exit_status.hpp"
#include "base/orientation.hpp"
#include "base/parse.hpp"
#include "base/text_table.hpp"
#include "image/anim_out.hpp"
#include "image/heatmap.hpp"
#include "io/nvol_io.hpp"
#include "render/anatomical_view.hpp"
#include "render/render_frames.hpp"
#include "render/render_run.hpp"
#include "render/render_sampling.hpp"
#include "render/render_scenefile.hpp"
#include "render/render_source.hpp"
#include "render/visibility.hpp"
#include "scene/scene_json.hpp"
#include "scene/transfer_cli.hpp"

namespace vsh {
namespace {

std::string vector_string(const std::array<double, 3> &v, int decimals = 3)
{
    return "(" + fixed(v[0], decimals) + ", " + fixed(v[1], decimals) + ", " + fixed(v[2], decimals) + ")";
}

const char *axis_name(vsh_axis a) { return a == VSH_AXIS_X ? "x" : a == VSH_AXIS_Y ? "y" : "z"; }

std::pair<RenderMethod, RenderMethod> parse_pair(const std::string &text)
{
    const size_t comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
        throw Error("--compare", "expected two methods like trad,table, got '" + text + "'");
    return {parse_method(text.substr(0, comma), "--compare"), parse_method(text.substr(comma + 1), "--compare")};
}

// A .vshn file carries material indices, not what they mean: the preset says; "auto" guesses
// from the largest index (0 .. 2: ct, else value).
std::string preset_for_words(const NormalizedVolume &w, const std::string &preset)
{
    if (preset != "auto")
        return preset;
    uint32_t top = 0;
    for (uint32_t v : w.words)
        top = std::max(top, vsh_voxel_material(v));
    return top <= 2 ? "cthead" : "value";
}

} // namespace

void add_render_options(CLI::App *r, RenderOptions &o)
{
    o.app = r;
    r->add_option("volume", o.inputs,
                  "VOLUME: a built-in (sphere, phantom, cthead, flat, planes_pole, planes_seam, noise, checkerboard), "
                  "a raw file (with --dims --type [--header-bytes]), *.nrrd, *.nhdr, *.nii, *.nii.gz, *.vshn, a DICOM file or series folder, slice images "
                  "or a folder of them; or SCENE: a *.json scene file (scene_json.hpp, e.g. tools/scenes/cthead.json): its "
                  "volume, materials, lights and view, each overridden by the option given")
        ->required();
    r->add_option("--method", o.method, "trad (exact float normals), trad_fixed, table (= quarter), paper768, paper128, lut")
        ->capture_default_str();
    r->add_option("--light", o.light, "towards the light, X,Y,Z; auto: up and left of the eye")->capture_default_str();
    r->add_option("--view", o.view, "front, back, left, right, top, bottom, oblique, down, auto, or X,Y,Z from the eye into the volume")
        ->capture_default_str();
    r->add_option("--orient", o.orient,
                  "XYZ: the patient directions the x, y, z indices grow towards, one each of R/L, A/P, S/I (e.g. RAS, "
                  "LPS); overrides the file's own axes (NRRD space directions, NIfTI sform/qform, DICOM orientation). "
                  "Default for raw data, built-ins and files without axes: RPI (the CT head: x right, face towards -y, "
                  "slice 0 at the top). front/back/left/right/top/bottom/oblique are anatomical through it");
    r->add_option("--up", o.up, "up on the screen, X,Y,Z (default: the view's own)");
    r->add_option("--size", o.size, "image size, N or WxH")->capture_default_str();
    r->add_option("--preset", o.preset, "materials: auto (16-bit: ct-hu if values go below -500, else cthead, or mri if "
                  "the 99th percentile is below 512; 8-bit: value for the built-ins, else mri; says why), value (opacity = "
                  "value, white), cthead (air, skin, bone at the CT head's raw 512 / 1360; ct is its old name), ct-hu (the "
                  "same at -400 / 304 Hounsfield units), mri (a surface at Otsu's threshold, with a gradient ramp); "
                  "--opacity/--window replace its classification (docs/transfer.md)")->capture_default_str();
    r->add_option("--opacity", o.transfer.opacity,
                  "V:A,V:A,...: opacity piecewise linear over the value in the file's units (e.g. HU), A 0 .. 1, values "
                  "in increasing order (equal values: a step); replaces the preset's classification");
    r->add_option("--gradient-opacity", o.transfer.gradient_opacity,
                  "M:A,...: opacity multiplied by a ramp piecewise linear over the gradient magnitude M (value units "
                  "per voxel), e.g. 16:0,160:1 (0 up to 16, rising to 1 at 160) or 16:0,160:1,800:1,1600:0.2");
    r->add_option("--color", o.transfer.colour, "V:#RRGGBB,...: colour piecewise linear over the value (with --opacity or --window)");
    r->add_option("--colormap", o.transfer.colormap,
                  "gray, bone, hot or viridis: colour over --window's range, else over --opacity's (instead of --color)");
    r->add_option("--window", o.transfer.window,
                  "CENTRE,WIDTH: opacity 0 at CENTRE - WIDTH/2 rising to 1 at CENTRE + WIDTH/2 (unless --opacity), "
                  "and the range --colormap spans");
    r->add_option("--gradient-filter", o.gradient_filter,
                  "central (default: differences of the two neighbours) or sobel (3x3x3 Sobel filter: smoother normals "
                  "on noisy or terraced data, 27 samples per voxel instead of 6; table methods; docs/rings.md)");
    r->add_option("--supersample", o.supersample,
                  "N = 1 .. 4: interpolate the values N x along the view's principal axis before classifying, with the "
                  "opacity corrected for the shorter step (fewer wood-grain rings, about N x the samples; default 1; "
                  "docs/rings.md)");
    r->add_flag("--strict", o.strict, "exit with status 2 when nothing is visible in the image (still written)");
    r->add_flag("--two-sided", o.two_sided, "two-sided lighting |N.L|");
    r->add_option("--ert", o.ert, "opacity that ends a ray, 0 .. 1")->capture_default_str();
    r->add_option("--dims", o.dims, "raw volume dimensions NXxNYxNZ");
    r->add_option("--type", o.type, "raw sample type: u8, s8, u16, s16");
    r->add_option("--endian", o.endian, "raw byte order: little or big")->capture_default_str();
    r->add_option("--header-bytes", o.header_bytes, "raw: N bytes of header skipped before the samples (default 0)");
    r->add_option("--aspect", o.aspect, "voxel spacing X:Y:Z (overrides the file's; raw default 1:1:1)");
    r->add_option("--shared", o.shared_dir, "shared folder holding data/cthead/ (default: $VSH_SHARED_DIR, else ../shared)");
    r->add_flag("--no-progress", o.no_progress, "no progress bar");
    r->add_option("--renderer", o.renderer,
                  "runs: the table methods composite a run-length volume classified once, skipping transparent runs "
                  "and terminated pixels (rle.h); slices: every voxel of every slice (render.h); same image bits")
        ->capture_default_str();
    r->add_option_function<std::string>(
        "--max-voxels", [](const std::string &t) { set_max_voxels(parse_max_voxels(t, "--max-voxels")); },
        "most voxels an input volume may have (default: $VSH_MAX_VOXELS, else 1073741824 = 1024^3)");
}

CLI::App *add_render_command(CLI::App &app, RenderOptions &o)
{
    CLI::App *r = app.add_subcommand("render", "Render a volume with the library's shear-warp renderer (one method, or two compared)");
    add_render_options(r, o);
    r->add_option("-o,--output", o.output, "PNG to write (written under a temporary name, then renamed)")->required();
    r->add_option("--compare", o.compare, "A,B: render with both (e.g. trad,table), write A | B | heat map, print PSNR");
    r->add_option("--gain", o.gain, "heat map amplification of --compare (levels x gain)")->capture_default_str();
    r->add_option("--write-vshn", o.write_vshn, "also write the normalized voxels rendered (.vshn, big-endian)");
    r->add_option("--slab", o.slab,
                  "N: stream a raw volume (--dims --type) N slices at a time with a one-slice halo, in bounded memory "
                  "(a z principal axis shades each slab as it comes; x or y go through an unlinked scratch file beside "
                  "the output); the image is bit-identical to the whole-volume render")
        ->check(CLI::Range(1u, VSH_RENDER_DIM_MAX));
    r->add_option("--frames", o.frames,
                  "N: render N frames with the light (or, --orbit view, the eye) going once round the view's up axis; "
                  "prints ms per frame (median, min, max) and the voxels visited, shaded and samples composited; "
                  "frame 0 is written")
        ->check(CLI::Range(1u, 3600u));
    r->add_option("--orbit", o.orbit,
                  "light or view (with --frames N), or light:N / view:N for N frames; with -o NAME.gif every "
                  "frame is written, an animated GIF (25 frames/s, looping)")
        ->capture_default_str()
        ->each([&o](const std::string &) { o.orbit_given = true; });
    return r;
}

namespace {

// True when the process runs under an address-space limit (ulimit -v), the usual reason an
// allocation of a volume that fits the machine still fails.
bool address_space_limited()
{
    struct rlimit r;
    return ::getrlimit(RLIMIT_AS, &r) == 0 && r.rlim_cur != RLIM_INFINITY;
}

bool is_scene_file_name(const std::string &path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".json";
}

// The process's peak resident memory (VmHWM of /proc/self/status) in KiB; 0 if unknown.
unsigned long peak_rss_kib()
{
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0)
            return std::strtoul(line.c_str() + 6, nullptr, 10);
    return 0;
}

// --slab: a raw file given by --dims and --type, read slab by slab, never whole.
// --supersample N: the held volume replaced by its values interpolated N x along the view's
// principal axis, the scene following (render_sampling.hpp); returns what was done, for the report.
std::string supersample_held(PreparedRender &p, uint32_t factor, const std::string &subject)
{
    if (!p.held || !p.held->has_scalar())
        throw Error(subject, "needs the volume's values");
    const Volume &v = p.held->volume();
    const int axis = principal_axis(p.settings.view.dir, v.aspect);
    Volume finer = supersample_volume(v, axis, factor, VSH_RENDER_DIM_MAX);
    RenderScene scene = p.held->scene();
    supersample_scene(scene, axis, factor, finer.aspect, subject);
    const std::string what = "values interpolated " + std::to_string(factor) + "x along " + "xyz"[axis] + " before "
                           + "classification: " + finer.dims_string() + ", spacing " + finer.aspect_string()
                           + ", alphas corrected for the shorter step, gradient weights " + q8_triple(scene.weights);
    p.aspect = finer.aspect;
    p.scene = scene;
    p.held.emplace(std::move(finer), scene);
    return what;
}

RenderInput slab_input(const RenderOptions &o, const TransferSpec &transfer, RenderScene &scene,
                       vsh_gradient_filter filter)
{
    if (o.inputs.size() != 1 || is_scene_file_name(o.inputs[0]))
        throw Error("--slab", "streams one raw volume file (with --dims and --type); got "
                                  + (o.inputs.size() == 1 ? "a scene file" : std::to_string(o.inputs.size()) + " inputs"));
    if (o.dims.empty() || o.type.empty())
        throw Error("--slab", "needs a raw volume: give --dims NXxNYxNZ and --type");
    if (!o.write_vshn.empty())
        throw Error("--write-vshn", "needs the whole normalized volume, which --slab never holds");
    if (!o.header_bytes.empty())
        throw Error("--header-bytes", "is not read with --slab (give the whole-volume render, or an .nhdr with byte skip)");
    SlabInput in;
    in.path = o.inputs[0];
    in.name = std::filesystem::path(in.path).filename().string();
    in.dims = parse_dims(o.dims, "--dims");
    in.type = parse_scalar(o.type, "--type");
    in.order = parse_byte_order(o.endian, "--endian");
    in.slab = o.slab;
    const std::filesystem::path out(o.output);
    in.temp_folder = out.has_parent_path() ? out.parent_path().string() : ".";
    const std::array<double, 3> aspect = o.aspect.empty() ? std::array<double, 3>{1, 1, 1} : parse_aspect(o.aspect, "--aspect");
    scene = make_render_scene(in.type, aspect, transfer.classifies() && o.preset == "mri" ? "value" : o.preset, in.path);
    apply_transfer(scene, in.type, transfer);
    scene.gradient_filter = filter;
    std::cout << "vsh render: " << in.name << ": raw " << o.dims << " " << o.type << ", streamed in slabs of " << in.slab
              << " slices (+1 of halo each side)\n";
    return RenderInput(std::move(in), scene);
}

} // namespace

NormalizedVolume vshn_of_render(RenderInput &input, const std::array<double, 3> &aspect)
{
    NormalizedVolume n;
    n.name = input.name();
    n.nx = input.dims()[0];
    n.ny = input.dims()[1];
    n.nz = input.dims()[2];
    n.words = input.packed();
    n.aspect = aspect;
    return n;
}

void prepare_render(const RenderOptions &o, PreparedRender &p, const std::string &command)
{
    auto given = [&](const char *name) { return o.app && o.app->get_option(name)->count() > 0; };
    set_max_axis(VSH_RENDER_DIM_MAX); // a volume the renderer cannot draw is refused by its reader
    RenderMethod method = parse_method(o.method, "--method");
    const auto size = parse_size(o.size, "--size");
    if (!(o.ert > 0.0 && o.ert <= 1.0))
        throw Error("--ert", "must be within (0, 1], got " + std::to_string(o.ert));
    if (o.renderer != "runs" && o.renderer != "slices")
        throw Error("--renderer", "expected runs or slices, got '" + o.renderer + "'");
    TransferSpec transfer = parse_transfer(o.transfer);
    std::string filter_text = o.gradient_filter, filter_subject = "--gradient-filter";
    std::string supersample_text = o.supersample, supersample_subject = "--supersample";
    if (!filter_text.empty())
        parse_gradient_filter(filter_text, filter_subject);
    if (!supersample_text.empty())
        parse_supersample(supersample_text, supersample_subject);
    if (!o.orient.empty())
        axes_of_code(o.orient, "--orient");

    // SCENE: a scene file (scene_json.hpp) gives the volume, materials, lights and view.
    std::optional<SceneFile> file;
    VolumeArgs va{o.inputs, o.dims, o.type, o.endian, o.aspect, o.shared_dir, o.header_bytes};
    if (o.inputs.size() == 1 && is_scene_file_name(o.inputs[0])) {
        file = read_scene(o.inputs[0]);
        if (given("--dims") || given("--type") || given("--preset"))
            throw Error(given("--preset") ? "--preset" : given("--dims") ? "--dims" : "--type",
                        "a scene file gives its own volume and materials");
        va = scene_volume_args(*file, o.shared_dir);
        if (given("--aspect"))
            va.aspect = o.aspect;
        // The scene's "transfer" keys, each unless the command line gives it.
        TransferText merged = o.transfer;
        const TransferText &ft = file->transfer;
        if (merged.opacity.empty()) merged.opacity = ft.opacity, merged.opacity_subject = ft.opacity_subject;
        if (merged.gradient_opacity.empty()) merged.gradient_opacity = ft.gradient_opacity, merged.gradient_subject = ft.gradient_subject;
        if (merged.colour.empty()) merged.colour = ft.colour, merged.colour_subject = ft.colour_subject;
        if (merged.colormap.empty()) merged.colormap = ft.colormap, merged.colormap_subject = ft.colormap_subject;
        if (merged.window.empty()) merged.window = ft.window, merged.window_subject = ft.window_subject;
        transfer = parse_transfer(merged);
        if (filter_text.empty() && !file->gradient_filter.empty())
            filter_text = file->gradient_filter, filter_subject = file->file.string() + ": /gradient_filter";
        if (supersample_text.empty() && file->supersample > 0)
            supersample_text = std::to_string(file->supersample), supersample_subject = file->file.string() + ": /supersample";
        if (!given("--method")) // the scene's layout
            method = file->layout == VSH_LAYOUT_PAPER768 ? RenderMethod::paper768
                   : file->layout == VSH_LAYOUT_PAPER128 ? RenderMethod::paper128 : RenderMethod::quarter;
    }

    const vsh_gradient_filter filter = filter_text.empty() ? VSH_GRADIENT_CENTRAL : parse_gradient_filter(filter_text, filter_subject);
    const uint32_t supersample = supersample_text.empty() ? 1 : parse_supersample(supersample_text, supersample_subject);
    if (filter == VSH_GRADIENT_SOBEL && (is_trad_method(method) || !o.compare.empty()))
        throw Error(filter_subject, "sobel is for the table methods; the trad methods (and --compare) take central differences");
    if (supersample > 1 && o.slab > 0)
        throw Error(supersample_subject, "needs the whole volume's values, which --slab never holds");
    RenderScene &scene = p.scene;
    std::array<double, 3> &aspect = p.aspect;
    std::optional<RenderInput> &streamed = p.streamed, &held = p.held;
    Orientation orientation; // the volume's patient axes as the named views use them
    if (o.slab > 0) {
        if (file)
            throw Error("--slab", "streams a raw volume file given with --dims and --type, not a scene file");
        streamed.emplace(slab_input(o, transfer, scene, filter));
        orientation = resolve_orientation(std::nullopt, "raw", o.orient);
    } else {
        std::optional<LoadedVolume> loaded;
        try {
            loaded.emplace(load_volume(va));
        } catch (const std::bad_alloc &) {
            throw Error(o.inputs.empty() ? "volume" : o.inputs[0],
                        std::string("out of memory reading the whole volume")
                            + (address_space_limited() ? " (the address space is limited: ulimit -v)" : "")
                            + "; a raw volume can be rendered in bounded memory with --slab N");
        }
        if (file) {
            scene = render_scene_of(*file, loaded->aspect);
        } else if (loaded->volume) {
            // A ramp replaces the classification: the preset gives only the shading, so "auto"
            // and "mri" need not look at the samples.
            scene = make_render_scene(*loaded->volume, transfer.classifies() && (o.preset == "auto" || o.preset == "mri") ? "value" : o.preset);
        } else {
            if (transfer.classifies())
                throw Error(!o.transfer.opacity.empty() || o.transfer.window.empty() ? "--opacity" : "--window",
                            "a .vshn file holds material indices, not values: a ramp needs the volume itself");
            const std::string p = preset_for_words(*loaded->words, o.preset);
            scene = make_render_scene(p == "cthead" || p == "ct-hu" || p == "ct" ? VSH_SCALAR_S16 : VSH_SCALAR_U8, loaded->aspect, p, loaded->words->name);
        }
        apply_transfer(scene, loaded->volume ? loaded->volume->type : VSH_SCALAR_U8, transfer);
        scene.gradient_filter = filter;
        if (!loaded->volume && (supersample > 1 || filter != VSH_GRADIENT_CENTRAL))
            throw Error(supersample > 1 ? supersample_subject : filter_subject,
                        "a .vshn file holds normalized voxels, not values: nothing to resample or filter");
        aspect = loaded->aspect;
        orientation = resolve_orientation(loaded->volume ? loaded->volume->patient_axes : std::nullopt, loaded->kind,
                                          o.orient);
        std::cout << command << ": " << loaded->description() << "\n";
        if (loaded->volume)
            held.emplace(std::move(*loaded->volume), scene);
        else
            held.emplace(std::move(*loaded->words), scene);
    }
    std::cout << "   materials: " << (file ? "" : "preset ") << scene.preset << ": " << scene.classification
              << "; gradient weights " << q8_triple(scene.weights) << ", mag_shift " << int(scene.mag_shift) << "\n";
    std::cout << "   orientation: " << orientation.line() << "\n";

    RenderSettings &s = p.settings;
    s.method = method;
    if (!file || given("--view"))
        s.view = oriented_view(o.view, o.up, scene.preset, orientation);
    s.sides = o.two_sided ? VSH_TWO_SIDED : VSH_ONE_SIDED;
    if (file)
        apply_scene_lighting(*file, {given("--light"), given("--view"), given("--two-sided"), given("--up") ? o.up : ""}, s);
    s.light = resolve_light(o.light, s.view);
    s.width = size[0];
    s.height = size[1];
    s.ert_threshold = static_cast<uint32_t>(std::clamp(std::lround(o.ert * 65536.0), 1L, long(VSH_RENDER_ERT_MAX)));
    s.progress = !o.no_progress;
    s.runs = o.renderer == "runs";
    std::cout << "   sampling: gradient " << gradient_filter_name(filter) << ", "
              << (supersample > 1 ? supersample_held(p, supersample, supersample_subject) : "one sample per slice") << "\n";

    if (s.lights.empty())
        std::cout << "   light: towards " << vector_string({s.light.requested.x, s.light.requested.y, s.light.requested.z})
                  << " -> codes phi " << int(s.light.light.phi) << ", theta " << int(s.light.light.theta) << " ("
                  << fixed(s.light.error_degrees, 3) << " degrees off); ";
    else
        std::cout << "   lights: the scene's " << s.lights.size() << ", ambient " << fixed(s.ambient / double(VSH_UQ15_ONE), 3)
                  << ", effects " << effects_string(s.effects) << "; ";
    std::cout << (s.sides == VSH_TWO_SIDED ? "two-sided" : "one-sided") << "\n";
}

void run_render(const RenderOptions &o)
{
    // Every option is checked before the volume is read; no output may overwrite an input or
    // another output of the same command.
    std::vector<std::pair<std::string, std::string>> files;
    for (const std::string &in : o.inputs)
        if (std::error_code ec; std::filesystem::exists(in, ec))
            files.emplace_back("volume", in);
    files.emplace_back("-o", o.output);
    files.emplace_back("--write-vshn", o.write_vshn);
    require_distinct_files(files);
    std::optional<std::pair<RenderMethod, RenderMethod>> pair;
    if (!o.compare.empty())
        pair = parse_pair(o.compare);
    if (o.gain < 1 || o.gain > 255)
        throw Error("--gain", "must be 1 .. 255");
    const OrbitSpec orbit_spec = parse_orbit_spec(o.orbit, "--orbit");
    const Orbit orbit = orbit_spec.what;
    if (orbit_spec.frames > 0 && o.frames > 0 && orbit_spec.frames != o.frames)
        throw Error("--orbit", "asks for " + std::to_string(orbit_spec.frames) + " frames, --frames for "
                                   + std::to_string(o.frames));
    const uint32_t frames = orbit_spec.frames > 0 ? orbit_spec.frames : o.frames;
    if (frames > 0 && pair)
        throw Error(o.frames > 0 ? "--frames" : "--orbit", "renders one method; --compare renders two");
    if (o.orbit_given && frames == 0)
        throw Error("--orbit", "needs --frames N, or light:N / view:N");
    const bool animation = is_animation_name(o.output);
    if (animation && frames == 0)
        throw Error("-o", "an animation needs frames: give --orbit light:N or view:N");
    if (animation)
        check_animation_writer(o.output);

    PreparedRender prepared;
    prepare_render(o, prepared, "vsh render");
    RenderInput &input = prepared.input();
    const RenderSettings &s = prepared.settings;
    const std::array<double, 3> &aspect = prepared.aspect;

    auto report = [&](const RenderResult &r) {
        if (r.runs) {
            std::cout << "   " << r.shading << ": " << r.rle_kept << " voxels kept in " << fixed(r.rle_bytes / 1048576.0, 2)
                      << " MiB of runs";
            if (r.rle_build_seconds > 0)
                std::cout << " (classified in " << fixed(r.rle_build_seconds * 1e3, 1) << " ms)";
            std::cout << "; " << r.rle_stats.slices << " slices, " << r.rle_stats.visited << " voxels visited, "
                      << r.rle_stats.shaded << " shaded, " << r.rle_stats.samples << " samples, "
                      << fixed(r.seconds * 1e3, 2) << " ms\n";
            return;
        }
        std::cout << "   " << r.shading << ": " << r.stats.slices << " slices, " << r.stats.samples << " samples ("
                  << r.stats.transparent << " skipped transparent, " << r.stats.terminated << " terminated), "
                  << fixed(r.seconds, 3) << " s\n";
    };
    bool nothing_visible = false;
    auto check_visible = [&](const RgbImage &image) {
        if (image_shows_anything(image))
            return;
        nothing_visible = true;
        std::cout << "vsh: " << o.output << ": " << nothing_visible_advice(input) << "\n";
    };
    auto report_view = [&](const RenderResult &r) {
        const vsh_render_view &v = r.view;
        std::cout << "   view: " << s.view.name << ", from the eye " << vector_string(s.view.dir) << ", up "
                  << vector_string(s.view.up) << "; principal axis " << axis_name(v.axis) << ", " << v.nk
                  << " slices, shear " << fixed(v.shear_i / 65536.0, 4) << ", " << fixed(v.shear_j / 65536.0, 4)
                  << ", intermediate " << v.inter_w << "x" << v.inter_h << ", image " << v.width << "x" << v.height << "\n";
    };

    if (pair) {
        RenderSettings a = s, b = s;
        a.method = pair->first;
        b.method = pair->second;
        const RenderResult ra = render_volume(input, a);
        const RenderResult rb = render_volume(input, b);
        report_view(ra);
        report(ra);
        report(rb);
        check_visible(ra.image);
        const ImageDiff d = compare_images(ra.image, rb.image, o.output);
        const RgbImage heat = heat_map(ra.image, rb.image, o.gain);
        const RgbImage out = side_by_side({&ra.image, &rb.image, &heat},
                                          {method_name(a.method), method_name(b.method),
                                           "|difference| x " + std::to_string(o.gain)});
        write_png(out, o.output);
        std::cout << "   compare " << method_name(a.method) << " vs " << method_name(b.method) << ": PSNR "
                  << d.psnr_string() << ", max difference " << d.max_diff << " levels, within 2 levels: "
                  << fixed(d.within2_percent(), 3) << "% of " << d.pixels << " pixels ("
                  << fixed(d.foreground_within2_percent(), 3) << "% of the " << d.foreground << " not black)\n";
    } else if (frames > 0) {
        const FrameSeries f = render_frames(input, s, frames, orbit, animation);
        report_view(f.first);
        report(f.first);
        check_visible(f.first.image);
        auto stats = [](std::vector<double> v) {
            std::sort(v.begin(), v.end());
            const double median = v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
            return "median " + fixed(median, 2) + ", min " + fixed(v.front(), 2) + ", max " + fixed(v.back(), 2);
        };
        std::cout << "   frames: " << frames << ", " << (orbit == Orbit::light ? "light" : "view")
                  << " orbit; ms/frame " << stats(f.frame_ms) << " (render call alone: " << stats(f.render_ms) << ")\n";
        if (f.first.runs)
            std::cout << "   per frame: " << f.visited / frames << " voxels visited, " << f.shaded / frames
                      << " shaded, " << f.samples / frames << " samples composited (means); runs built once in "
                      << fixed(f.build_ms, 1) << " ms\n";
        else
            std::cout << "   per frame: " << f.samples / frames << " samples composited (mean)\n";
        if (animation)
            write_animation(f.images, o.output, 25);
        else
            write_png(f.first.image, o.output);
    } else {
        const RenderResult r = render_volume(input, s);
        report_view(r);
        report(r);
        if (input.normalize_seconds() > 0)
            std::cout << "   voxels normalized in " << fixed(input.normalize_seconds() * 1e3, 1) << " ms (gradient "
                      << gradient_filter_name(input.scene().gradient_filter) << ")\n";
        check_visible(r.image);
        write_png(r.image, o.output);
    }
    if (!o.write_vshn.empty()) {
        write_nvol(vshn_of_render(input, aspect), o.write_vshn);
        std::cout << "   wrote " << o.write_vshn << " (normalized voxels)\n";
    }
    std::cout << "   wrote " << o.output << "\n";
    std::cout << "   peak memory: " << fixed(peak_rss_kib() / 1024.0, 1) << " MiB resident (VmHWM)\n";
    if (nothing_visible && o.strict)
        throw ExitStatus{2};
}

} // namespace vsh
