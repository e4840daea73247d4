// test_render_cli.cpp - the render tool: image differences, trad against table renders, views, scene files, atomic PNGs, hard-case volumes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

// Before cmocka.h, whose fail() macro would break CLI11's headers.
#include "cli/cmd_render.hpp"

// cmocka.h declares its functions without C linkage for C++.
extern "C" {
#include <cmocka.h>
}

#include "support/tool_test.hpp"

#include <OpenImageIO/imageio.h>

#include "base/error.hpp"
#include "support/tool_errors.hpp"
#include "base/vsh_api.hpp"
#include "image/heatmap.hpp"
#include "image/render_png.hpp"
#include "io/generate.hpp"
#include "render/figures.hpp"
#include "render/render_run.hpp"
#include "render/render_scenefile.hpp"
#include "scene/render_scene.hpp"
#include "scene/scene_json.hpp"

using namespace vsh;
using vsh_test::TempDir;
namespace fs = std::filesystem;

using vsh_test::error_of;
using vsh_test::expect_error;

namespace {

RgbImage image_of(std::initializer_list<std::array<uint8_t, 3>> pixels)
{
    RgbImage img(static_cast<uint32_t>(pixels.size()), 1);
    size_t i = 0;
    for (const auto &p : pixels) {
        std::copy(p.begin(), p.end(), img.at(static_cast<uint32_t>(i), 0));
        ++i;
    }
    return img;
}

size_t lit_pixels(const RgbImage &img)
{
    size_t n = 0;
    for (size_t i = 0; i < img.rgb.size(); i += 3)
        n += img.rgb[i] || img.rgb[i + 1] || img.rgb[i + 2];
    return n;
}

// ---- image differences ------------------------------------------------------------------------

void test_image_diff_exact(void **)
{
    const RgbImage a = image_of({{0, 0, 0}, {10, 20, 30}, {100, 100, 100}, {0, 0, 0}});
    const RgbImage b = image_of({{0, 0, 0}, {11, 18, 30}, {100, 103, 100}, {255, 0, 0}});
    const ImageDiff d = compare_images(a, b, "test");
    assert_int_equal(d.pixels, 4);
    assert_int_equal(d.max_diff, 255);
    assert_int_equal(d.within2, 2); // the equal pixel and the one off by 1 and 2
    assert_int_equal(d.foreground, 3);
    assert_int_equal(d.foreground_within2, 1);
    assert_int_equal(d.histogram[0], 1);
    assert_int_equal(d.histogram[2], 1);
    assert_int_equal(d.histogram[3], 1);
    assert_int_equal(d.histogram[255], 1);
    const double mse = (1.0 + 4.0 + 9.0 + 255.0 * 255.0) / 12.0;
    assert_true(std::fabs(d.mse - mse) < 1e-9);
    assert_true(std::fabs(d.psnr - 10.0 * std::log10(255.0 * 255.0 / mse)) < 1e-9);

    const ImageDiff same = compare_images(a, a, "test");
    assert_true(std::isinf(same.psnr));
    assert_string_equal(same.psnr_string().c_str(), "inf dB");
    assert_int_equal(same.max_diff, 0);
    assert_true(same.within2_percent() == 100.0);

    expect_error([&] { compare_images(a, RgbImage(3, 1), "pair.png"); }, "pair.png");

    const RgbImage h = heat_map(a, b, 32);
    assert_int_equal(h.at(0, 0)[0] + h.at(0, 0)[1] + h.at(0, 0)[2], 0); // equal: black
    assert_int_equal(h.at(3, 0)[0], 255); // 255 x 32: white
    assert_int_equal(h.at(3, 0)[1], 255);
    assert_int_equal(h.at(3, 0)[2], 255);
    assert_true(h.at(1, 0)[2] > h.at(1, 0)[1]); // 2 x 32 = 64: the violet stop
}

// ---- trad against table renders ---------------------------------------------------------------

RenderSettings settings(RenderMethod m, const std::string &view, const std::string &light, uint32_t size,
                        const std::string &preset)
{
    RenderSettings s;
    s.method = m;
    s.view = parse_view(view, "", preset);
    s.light = resolve_light(light, s.view);
    s.width = s.height = size;
    s.progress = false;
    return s;
}

void test_sphere_trad_against_table(void **)
{
    Volume sphere = make_sphere();
    const RenderScene scene = make_render_scene(sphere, "auto");
    assert_string_equal(scene.preset.c_str(), "value");
    RenderInput in(std::move(sphere), scene);
    for (const char *light : {"-0.5,0.5,0.7", "0.3,0.5,0.81", "auto"}) {
        RenderSettings s = settings(RenderMethod::trad, "down", light, 192, "value");
        const RenderResult trad = render_volume(in, s);
        s.method = RenderMethod::quarter;
        const RenderResult table = render_volume(in, s);
        const ImageDiff d = compare_images(trad.image, table.image, "sphere");
        std::printf("  light %s: PSNR %s, max %d, within 2 levels %.3f%% (%.3f%% of %zu lit)\n", light,
                    d.psnr_string().c_str(), d.max_diff, d.within2_percent(), d.foreground_within2_percent(),
                    d.foreground);
        assert_true(sphere_figure_passes(d));
        assert_true(d.foreground_within2_percent() >= 99.0);
        assert_true(lit_pixels(table.image) > table.image.rgb.size() / 3 / 5); // the ball covers the image
        assert_int_equal(trad.stats.samples, table.stats.samples);        // same opacity, same samples
    }
    // Every table kernel renders the same image: they give the same N.L bits (shade.h).
    RenderSettings s = settings(RenderMethod::quarter, "oblique", "auto", 96, "value");
    const RenderResult ref = render_volume(in, s);
    for (RenderMethod m : {RenderMethod::paper768, RenderMethod::paper128, RenderMethod::lut}) {
        s.method = m;
        assert_true(render_volume(in, s).image.rgb == ref.image.rgb);
    }
}

// A small CT-like volume: air, a "skin" ball of 1000 and a "bone" core of 1800, smooth edges.
Volume small_head()
{
    const uint32_t n = 40;
    Volume v("small_head", n, n, n / 2, VSH_SCALAR_S16, {1, 1, 2});
    for (uint32_t z = 0; z < n / 2; ++z)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x) {
                const double r = std::sqrt((x - 19.5) * (x - 19.5) + (y - 19.5) * (y - 19.5) + 4.0 * (z - 9.5) * (z - 9.5));
                const double skin = std::clamp((17.0 - r) / 2.0, 0.0, 1.0), bone = std::clamp((11.0 - r) / 2.0, 0.0, 1.0);
                v.set(v.index(x, y, z), static_cast<int32_t>(std::lround(20 + 980 * skin + 800 * bone)));
            }
    return v;
}

void test_ct_ramp_trad_against_plan(void **)
{
    Volume head = small_head();
    const RenderScene scene = make_render_scene(head, "auto");
    assert_string_equal(scene.preset.c_str(), "cthead");
    assert_true(scene.has_ramp());

    // The tool's opacity rule (for the traditional renders) is the plan's, entry for entry.
    std::vector<vsh_q14> tables(VSH_QUARTER_ENTRIES);
    assert_int_equal(vsh_tables_build(VSH_LAYOUT_QUARTER, tables.data(), VSH_QUARTER_BYTES), VSH_OK);
    std::vector<vsh_scene_material> sm;
    for (const RenderMaterial &m : scene.materials) {
        vsh_scene_material x{};
        x.ka = static_cast<vsh_uq15>(std::lround(m.ka * VSH_UQ15_ONE));
        x.kd = static_cast<vsh_uq15>(std::lround(m.kd * VSH_UQ15_ONE));
        x.shininess = 1;
        x.r = m.r, x.g = m.g, x.b = m.b, x.a = m.a, x.mag_lo = m.mag_lo, x.mag_hi = m.mag_hi;
        sm.push_back(x);
    }
    vsh_scene_light light{{1, 2, 3}, {VSH_UQ15_ONE, VSH_UQ15_ONE, VSH_UQ15_ONE}, VSH_UQ15_ONE};
    vsh_scene sc{};
    sc.layout = VSH_LAYOUT_QUARTER;
    sc.tables = tables.data();
    sc.table_bytes = VSH_QUARTER_BYTES;
    sc.lights = &light;
    sc.n_lights = 1;
    sc.materials = sm.data();
    sc.n_materials = static_cast<uint32_t>(sm.size());
    sc.ambient = VSH_UQ15_ONE;
    sc.effects = VSH_EFFECT_DIFFUSE | VSH_EFFECT_OPACITY;
    sc.depth_front = sc.depth_back = VSH_UQ15_ONE;
    size_t ws_bytes = 0;
    assert_int_equal(vsh_plan_workspace_size(&sc, &ws_bytes), VSH_OK);
    std::vector<uint32_t> ws(ws_bytes / 4 + 1);
    vsh_plan plan;
    assert_int_equal(vsh_plan_build(&plan, &sc, ws.data(), ws.size() * 4), VSH_OK);
    assert_non_null(plan.opacity);
    for (uint32_t m = 0; m < 4; ++m)
        for (uint32_t mag = 0; mag < 256; ++mag)
            assert_int_equal(scene.alpha(m, mag), plan.opacity[(m << 8) | mag]);

    RenderInput in(std::move(head), scene);
    for (const char *view : {"front", "oblique", "top"}) {
        RenderSettings s = settings(RenderMethod::trad, view, "auto", 96, "cthead");
        const RenderResult trad = render_volume(in, s);
        s.method = RenderMethod::quarter;
        const RenderResult table = render_volume(in, s);
        const ImageDiff d = compare_images(trad.image, table.image, view);
        std::printf("  %s: PSNR %s, max %d, within 2 levels %.3f%%\n", view, d.psnr_string().c_str(), d.max_diff,
                    d.within2_percent());
        assert_true(d.psnr >= 40.0);
        assert_true(d.within2_percent() >= 99.0);
        assert_true(lit_pixels(table.image) > 96 * 96 / 10);
    }
    RenderSettings s = settings(RenderMethod::lut, "front", "auto", 32, "cthead");
    expect_error([&] { render_volume(in, s); }, "--method");
}

void test_normalized_input_renders_the_same(void **)
{
    Volume v = make_planes_seam();
    const RenderScene scene = make_render_scene(v, "auto");
    RenderInput scalar(v, scene);
    NormalizedVolume words;
    words.name = "planes_seam";
    words.nx = words.ny = words.nz = 64;
    words.words = scalar.packed();
    RenderInput only_words(std::move(words), scene);
    const RenderSettings s = settings(RenderMethod::quarter, "oblique", "auto", 80, "value");
    assert_true(render_volume(scalar, s).image.rgb == render_volume(only_words, s).image.rgb);
    RenderSettings t = s;
    t.method = RenderMethod::trad;
    expect_error([&] { render_volume(only_words, t); }, "scalar volume");
}

// ---- views, sizes, methods ----------------------------------------------------------------------

void test_views_and_options(void **)
{
    struct {
        const char *view;
        vsh_axis axis;
    } cases[] = {{"front", VSH_AXIS_Y}, {"back", VSH_AXIS_Y}, {"left", VSH_AXIS_X}, {"right", VSH_AXIS_X},
                 {"top", VSH_AXIS_Z}, {"bottom", VSH_AXIS_Z}, {"down", VSH_AXIS_Z}, {"1,0.2,0.3", VSH_AXIS_X}};
    Volume v = make_checkerboard();
    const RenderScene scene = make_render_scene(v, "auto");
    RenderInput in(std::move(v), scene);
    for (const auto &c : cases) {
        const RenderResult r = render_volume(in, settings(RenderMethod::quarter, c.view, "auto", 40, "value"));
        assert_int_equal(r.view.axis, c.axis);
        assert_true(lit_pixels(r.image) > 0);
    }
    expect_error([] { parse_view("0,0,1", "0,0,-2", "value"); }, "--up");
    expect_error([] { parse_view("sideways", "", "value"); }, "unknown view");
    const auto wh = parse_size("640x480", "--size");
    assert_int_equal(wh[0], 640);
    assert_int_equal(wh[1], 480);
    assert_int_equal(parse_size("77", "--size")[1], 77);
    expect_error([] { parse_size("0", "--size"); }, "--size");
    expect_error([] { parse_size("12x", "--size"); }, "--size");
    expect_error([] { parse_size("5000", "--size"); }, "--size");
    expect_error([] { parse_method("phong", "--method"); }, "--method");
    assert_true(parse_method("table", "--method") == RenderMethod::quarter);
    assert_true(parse_method("trad", "--method") == RenderMethod::trad);
    expect_error([] { make_render_scene(VSH_SCALAR_U8, {1, 1, 1}, "glass", "x"); }, "--preset");

    // Any positive spacing, in UQ8.8: the renderer's scaled so the largest is 32768, the
    // gradient weights 256 * largest / spacing; a ratio above 16 is refused.
    const RenderScene odd = make_render_scene(VSH_SCALAR_S16, {0.49, 0.49, 2.5}, "cthead", "odd");
    assert_int_equal(odd.spacing[2], 32768);
    assert_int_equal(odd.spacing[0], 6423); // 32768 * 0.49 / 2.5 = 6422.5 -> 6423
    assert_int_equal(odd.weights[0], 1306); // 256 * 2.5 / 0.49 = 1306.1
    assert_int_equal(odd.weights[2], 256);
    const RenderScene ct = make_render_scene(VSH_SCALAR_S16, {0.957, 0.957, 1.5}, "cthead", "ct");
    assert_int_equal(ct.weights[0], 401);
    assert_int_equal(ct.spacing[0], 20906);
    expect_error([] { make_render_scene(VSH_SCALAR_U8, {1, 1, 17}, "value", "x"); }, "at most 16 times");
    expect_error([] { make_render_scene(VSH_SCALAR_U8, {1, 0, 1}, "value", "x"); }, "positive");
}

// ---- the command: scene files, comparison output, atomic PNGs ------------------------------------

RenderOptions options(const std::vector<std::string> &inputs, const std::string &output)
{
    RenderOptions o;
    o.inputs = inputs;
    o.output = output;
    o.size = "64";
    o.no_progress = true;
    return o;
}

void test_render_command(void **)
{
    TempDir dir("render_cli");
    RenderOptions o = options({"planes_pole"}, dir.file("cmp.png"));
    o.compare = "trad,table";
    run_render(o);
    auto in = OIIO::ImageInput::open(dir.file("cmp.png"));
    assert_non_null(in.get());
    assert_int_equal(in->spec().width, 8 + 3 * (64 + 8)); // trad | table | heat map
    in->close();

    o = options({"flat"}, dir.file("flat.png"));
    o.write_vshn = dir.file("flat.vshn");
    run_render(o);
    assert_true(fs::exists(dir.file("flat.vshn")));
    o = options({dir.file("flat.vshn")}, dir.file("flat2.png"));
    run_render(o); // the normalized file renders with the table method

    o = options({dir.file("flat.vshn")}, dir.file("flat3.png"));
    o.method = "trad";
    expect_error([&] { run_render(o); }, "scalar volume");
    assert_false(fs::exists(dir.file("flat3.png"))); // nothing is written when the render fails

    // A scene file (scene_json.hpp): its volume, classification, materials, two coloured lights with a
    // highlight, and a depth cue; the trad and table renders of it still agree.
    const std::string scene = dir.file("scene.json");
    std::ofstream(scene) << R"({
        "volume": {"builtin": "sphere"},
        "classification": {"classify_shift": 0, "mag_shift": 0,
                           "ranges": [{"from": 1, "to": 255, "material": 1}], "default": 0},
        "materials": [{"name": "air", "ka": 0, "kd": 0, "colour": [0, 0, 0], "alpha": 0},
                      {"name": "ivory", "ka": 0.1, "kd": 0.7, "ks": 0.3, "shininess": 20,
                       "colour": [255, 240, 220], "alpha": 160}],
        "lights": [{"direction": [0.3, 0.5, 0.81], "colour": [1, 0.9, 0.8], "intensity": 0.8},
                   {"direction": [-0.7, -0.1, 0.5], "colour": [0.6, 0.7, 1], "intensity": 0.4}],
        "view": [0.2, -0.1, -1],
        "depth_cue": {"front": 1, "back": 0.4}
    })";
    o = options({scene}, dir.file("scene.png"));
    o.compare = "trad,table";
    run_render(o);
    assert_true(fs::exists(dir.file("scene.png")));
    {
        const SceneFile f = read_scene(scene);
        VolumeArgs va = scene_volume_args(f, "");
        LoadedVolume lv = load_volume(va);
        RenderInput in(std::move(*lv.volume), render_scene_of(f, lv.aspect));
        RenderSettings s;
        s.progress = false;
        s.width = s.height = 96;
        apply_scene_lighting(f, {}, s);
        assert_int_equal(s.lights.size(), 2);
        assert_false(plain_lighting(in.scene(), s));
        s.method = RenderMethod::trad;
        const RenderResult trad = render_volume(in, s);
        s.method = RenderMethod::quarter;
        const RenderResult table = render_volume(in, s);
        assert_true(table.shading.find("plan") != std::string::npos);
        const ImageDiff d = compare_images(trad.image, table.image, "scene");
        std::printf("  scene file, 2 lights, specular, depth cue: PSNR %s, max %d, within 2 levels %.3f%%\n",
                    d.psnr_string().c_str(), d.max_diff, d.within2_percent());
        assert_true(d.psnr >= 40.0 && d.within2_percent() >= 99.0);
        s.method = RenderMethod::lut;
        expect_error([&] { render_volume(in, s); }, "lut");
        s.method = RenderMethod::trad_fixed;
        expect_error([&] { render_volume(in, s); }, "trad_fixed");
    }
    o = options({scene}, dir.file("scene2.png"));
    o.preset = "ct";
    o.app = nullptr;
    run_render(o); // without a CLI app nothing counts as given: the scene's materials are used

    o = options({"sphere"}, dir.file("x.png"));
    o.compare = "trad";
    expect_error([&] { run_render(o); }, "--compare");
    o = options({"no_such_volume"}, dir.file("x.png"));
    expect_error([&] { run_render(o); }, "no_such_volume");
    assert_false(fs::exists(dir.file("x.png")));

    // Only the files asked for are left: no temporary names.
    for (const std::string &name : dir.names())
        assert_true(name[0] != '.');
}

void test_write_png_atomic(void **)
{
    TempDir dir("render_cli");
    RgbImage img(3, 2, {10, 20, 30});
    img.at(2, 1)[0] = 250;
    const std::string path = dir.file("a.png");
    write_png(img, path);
    auto in = OIIO::ImageInput::open(path);
    assert_non_null(in.get());
    std::vector<uint8_t> back(18);
    assert_true(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data()));
    in->close();
    assert_true(back == img.rgb);
    expect_error([&] { write_png(img, dir.file("missing/a.png")); }, "does not exist");
    expect_error([&] { write_png(RgbImage(), dir.file("empty.png")); }, "empty.png");
    const std::vector<std::string> names = dir.names();
    assert_int_equal(names.size(), 1);
    assert_string_equal(names[0].c_str(), "a.png");
}

// ---- the hard-case volumes ----------------------------------------------------------------------

std::vector<uint32_t> normalized(const Volume &v)
{
    const RenderScene s = make_render_scene(v, "auto");
    const vsh_volume view = v.view();
    const vsh_normalize_params p = s.params();
    std::vector<uint32_t> w(v.voxels());
    assert_int_equal(vsh_normalize(&view, &p, w.data(), w.size()), VSH_OK);
    return w;
}

void test_hard_case_volumes(void **)
{
    for (uint32_t w : normalized(make_flat()))
        assert_int_equal(vsh_voxel_magnitude(w), 0);

    std::set<uint32_t> phi, theta_seam;
    for (uint32_t w : normalized(make_planes_pole()))
        if (vsh_voxel_magnitude(w) > 20)
            phi.insert(vsh_voxel_phi(w));
    assert_true(phi.count(0) && phi.count(255)); // both poles

    for (uint32_t w : normalized(make_planes_seam()))
        if (vsh_voxel_magnitude(w) > 20 && vsh_voxel_phi(w) >= 126 && vsh_voxel_phi(w) <= 129)
            theta_seam.insert(vsh_voxel_theta(w));
    assert_true(theta_seam.count(255) && theta_seam.count(0) && theta_seam.count(1)); // both sides of the seam
    assert_true(theta_seam.count(127) && theta_seam.count(128) && theta_seam.count(129)); // and around pi

    const Volume c = make_checkerboard();
    for (size_t i = 0; i < c.voxels(); ++i)
        assert_true(c.get(i) == 0 || c.get(i) == 255);
    assert_int_equal(c.get(c.index(0, 0, 0)), 0);
    assert_int_equal(c.get(c.index(8, 0, 0)), 255);

    const Volume n1 = make_noise(), n2 = make_noise();
    assert_true(n1.bytes == n2.bytes);
    double sum = 0;
    for (size_t i = 0; i < n1.voxels(); ++i)
        sum += n1.get(i);
    assert_true(std::fabs(sum / double(n1.voxels()) - 127.5) < 2.0);

    expect_error([] { make_builtin("cube", "volume"); }, "checkerboard");
    for (const std::string &name : builtin_names())
        if (name != "phantom") // 7.4 million voxels: the demo makes it
            assert_true(make_builtin(name, "volume").voxels() > 0);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_image_diff_exact),
        cmocka_unit_test(test_sphere_trad_against_table),
        cmocka_unit_test(test_ct_ramp_trad_against_plan),
        cmocka_unit_test(test_normalized_input_renders_the_same),
        cmocka_unit_test(test_views_and_options),
        cmocka_unit_test(test_render_command),
        cmocka_unit_test(test_write_png_atomic),
        cmocka_unit_test(test_hard_case_volumes),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
