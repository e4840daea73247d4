// test_render_frames.cpp - the tool's run-length path (vsh render --renderer runs, the default) and --frames orbits.
#include <csetjmp>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

// Before cmocka.h, whose fail() macro would break CLI11's headers.
#include "cli/cmd_render.hpp"

extern "C" {
#include <cmocka.h>
}

#include "support/tool_test.hpp"

#include "base/vsh_api.hpp"
#include "io/generate.hpp"
#include "render/render_frames.hpp"
#include "render/render_run.hpp"
#include "render/render_scenefile.hpp"
#include "scene/render_scene.hpp"
#include "scene/scene_json.hpp"

using namespace vsh;
using vsh_test::TempDir;

namespace {

RenderSettings settings_for(const char *view, uint32_t size)
{
    RenderSettings s;
    s.progress = false;
    s.width = s.height = size;
    s.view = parse_view(view, "", "value");
    s.light = resolve_light("auto", s.view);
    return s;
}

// The same render through the runs and through every slice: identical images and sample counts.
void expect_same(RenderInput &in, RenderSettings s, const char *what)
{
    s.runs = false;
    const RenderResult slices = render_volume(in, s);
    s.runs = true;
    const RenderResult runs = render_volume(in, s);
    std::printf("  %-34s %s: %llu samples; runs visited %llu, shaded %llu of %zu voxels\n", what,
                runs.image.rgb == slices.image.rgb ? "same image" : "IMAGES DIFFER",
                static_cast<unsigned long long>(runs.rle_stats.samples),
                static_cast<unsigned long long>(runs.rle_stats.visited),
                static_cast<unsigned long long>(runs.rle_stats.shaded), in.packed().size());
    assert_true(runs.runs);
    assert_false(slices.runs);
    assert_true(runs.image.rgb == slices.image.rgb);
    assert_int_equal(runs.rle_stats.samples, slices.stats.samples);
    assert_true(runs.rle_stats.shaded < in.packed().size());
}

void test_runs_equal_slices_builtins(void **)
{
    const char *views[] = {"down", "front", "left", "top", "oblique", "-0.3,0.8,0.2"};
    for (const char *name : {"sphere", "phantom", "checkerboard"}) {
        Volume v = make_builtin(name, name);
        RenderScene scene = make_render_scene(v, "auto");
        RenderInput in(std::move(v), scene);
        for (const char *view : views) {
            RenderSettings s = settings_for(view, 96);
            for (RenderMethod m : {RenderMethod::quarter, RenderMethod::paper768})
                if (m == RenderMethod::quarter || std::string(view) == "oblique") {
                    s.method = m;
                    expect_same(in, s, (std::string(name) + " " + view + " " + method_name(m)).c_str());
                }
        }
    }
}

// A scene file with two coloured lights, specular and a depth cue: a plan, and the cue per slice.
void test_runs_equal_slices_scene(void **)
{
    TempDir dir("render_frames");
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
    const SceneFile f = read_scene(scene);
    VolumeArgs va = scene_volume_args(f, "");
    LoadedVolume lv = load_volume(va);
    RenderInput in(std::move(*lv.volume), render_scene_of(f, lv.aspect));
    RenderSettings s;
    s.progress = false;
    s.width = s.height = 80;
    apply_scene_lighting(f, {}, s);
    const RenderResult r = render_volume(in, s);
    assert_true(r.shading.find("plan") != std::string::npos);
    expect_same(in, s, "scene: 2 lights, specular, depth cue");
}

// --frames: the runs are built once, each frame is timed, and the light or the eye moves.
void test_frames(void **)
{
    Volume v = make_builtin("sphere", "sphere");
    RenderScene scene = make_render_scene(v, "auto");
    RenderInput in(std::move(v), scene);
    RenderSettings s = settings_for("down", 64);
    for (Orbit orbit : {Orbit::light, Orbit::view}) {
        const FrameSeries f = render_frames(in, s, 6, orbit);
        assert_int_equal(f.frame_ms.size(), 6);
        assert_int_equal(f.render_ms.size(), 6);
        assert_true(f.first.runs);
        assert_true(f.samples > 0 && f.shaded > 0 && f.visited >= f.shaded);
        std::printf("  %s orbit: 6 frames, %llu samples, build %.1f ms\n", orbit == Orbit::light ? "light" : "view",
                    static_cast<unsigned long long>(f.samples), f.build_ms);
    }
    // the runs were built for the first series and kept for the second and for this render
    const RenderResult again = render_volume(in, s);
    assert_true(again.rle_build_seconds == 0.0);
    // frame 0 is the settings as given
    s.runs = true;
    assert_true(render_volume(in, s).image.rgb == render_frames(in, s, 2, Orbit::light).first.image.rgb);
    assert_true(parse_orbit("view", "--orbit") == Orbit::view);
    bool threw = false;
    try {
        parse_orbit("eye", "--orbit");
    } catch (const Error &) {
        threw = true;
    }
    assert_true(threw);
}

// A classification that keeps nothing: no voxel in the runs, a black image, no sample.
void test_nothing_visible(void **)
{
    Volume v("zeros", 16, 16, 16, VSH_SCALAR_U8, {1, 1, 1});
    RenderScene scene = make_render_scene(v, "value");
    RenderInput in(std::move(v), scene);
    RenderSettings s = settings_for("oblique", 32);
    const RenderResult r = render_volume(in, s);
    assert_true(r.runs);
    assert_int_equal(r.rle_kept, 0);
    assert_int_equal(r.rle_stats.samples, 0);
    for (uint8_t b : r.image.rgb)
        assert_int_equal(b, 0);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_runs_equal_slices_builtins),
        cmocka_unit_test(test_runs_equal_slices_scene),
        cmocka_unit_test(test_frames),
        cmocka_unit_test(test_nothing_visible),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
