// test_tool_messages.cpp - what the tool says and keeps: a scene's view under --up, views printed as unit vectors, --write-vshn's spacing, crosscheck's summary and --build hint, the demo's labels.
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

// Before cmocka.h, whose fail() macro would break CLI11's headers.
#include "cli/cmd_render.hpp"

#include "support/tool_test.hpp"

#include "base/error.hpp"
#include "crosscheck/crosscheck_report.hpp"
#include "crosscheck/crosscheck_target.hpp"
#include "io/generate.hpp"
#include "render/render_scenefile.hpp"
#include "shading/light_setup.hpp"
#include "shading/scene.hpp"

using namespace vsh;
using vsh_test::TempDir;
namespace fs = std::filesystem;

namespace {

// Runs `vsh render ARGS` through the real option parser and returns what it printed.
std::string render_output(const std::vector<std::string> &args)
{
    CLI::App app("vsh");
    RenderOptions o;
    add_render_command(app, o);
    std::vector<std::string> argv{"render"};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<std::string> reversed(argv.rbegin(), argv.rend());
    app.parse(reversed);
    return vsh_test::captured_stdout([&] { run_render(o); });
}

std::string line_with(const std::string &text, const std::string &start)
{
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line))
        if (line.find(start) != std::string::npos)
            return line;
    return {};
}

// ---- a scene's view ------------------------------------------------------------------------------

void test_scene_view_kept_under_up(void **)
{
    TempDir dir("messages");
    const std::string scene = dir.file("scene.json");
    std::ofstream(scene) << R"({"volume": {"builtin": "sphere"},
        "materials": [{"name": "air", "ka": 0, "kd": 0, "colour": [0, 0, 0], "alpha": 0},
                      {"name": "white", "ka": 0.1, "kd": 0.9, "colour": [255, 255, 255]}],
        "classification": {"ranges": [{"from": 1, "to": 255, "material": 1}], "default": 0},
        "view": [0.2, -0.1, -1]})";

    // Printed as the unit vector, not times 10^6.
    const std::string plain = render_output({scene, "-o", dir.file("a.png"), "--size", "48", "--no-progress"});
    const std::string view = line_with(plain, "view: ");
    assert_true(view.find("the scene's") != std::string::npos);
    const double n = std::sqrt(0.2 * 0.2 + 0.1 * 0.1 + 1.0);
    char want[64];
    std::snprintf(want, sizeof want, "(%.3f, %.3f, %.3f)", 0.2 / n, -0.1 / n, -1.0 / n);
    assert_true(view.find(want) != std::string::npos);

    // --up turns the scene's view; it does not replace it with the default one.
    const std::string turned = render_output({scene, "-o", dir.file("b.png"), "--size", "48", "--no-progress", "--up", "1,0,0"});
    const std::string view2 = line_with(turned, "view: ");
    assert_true(view2.find("the scene's") != std::string::npos);
    assert_true(view2.find(want) != std::string::npos);
    assert_true(view2.find("up (1.000, 0.000, 0.000)") != std::string::npos);
    assert_true(view2.find("view: down") == std::string::npos);

    // --view still replaces it.
    const std::string replaced = render_output({scene, "-o", dir.file("c.png"), "--size", "48", "--no-progress", "--view", "front"});
    assert_true(line_with(replaced, "view: ").find("view: front") != std::string::npos);
}

// ---- --write-vshn keeps the spacing ----------------------------------------------------------------

void test_write_vshn_passes_spacing(void **)
{
    Volume v = make_phantom(); // spacing 1:1:2
    const RenderScene scene = make_render_scene(v, "ct");
    RenderInput in(std::move(v), scene);
    const NormalizedVolume n = vshn_of_render(in, {1.0, 1.0, 2.0});
    assert_true(n.aspect.has_value());
    assert_true((*n.aspect)[0] == 1.0 && (*n.aspect)[1] == 1.0 && (*n.aspect)[2] == 2.0);
    assert_int_equal(n.words.size(), size_t(256) * 256 * 113);

    // A written file renders like the volume it came from, unsquashed: .vshn version 2 keeps the
    // spacing's ratios (UQ8.8).
    TempDir dir("messages");
    render_output({"phantom", "-o", dir.file("direct.png"), "--size", "96", "--no-progress", "--view", "front",
                   "--write-vshn", dir.file("p.vshn")});
    const NormalizedVolume back = read_nvol(dir.file("p.vshn"));
    assert_true(back.aspect.has_value());
    const std::array<double, 3> a3 = *back.aspect;
    std::printf("  read back spacing %g:%g:%g\n", a3[0], a3[1], a3[2]);
    assert_true(std::fabs(a3[2] / a3[0] - 2.0) < 1e-3 && std::fabs(a3[1] / a3[0] - 1.0) < 1e-3);
    render_output({dir.file("p.vshn"), "--preset", "ct", "-o", dir.file("again.png"), "--size", "96", "--no-progress",
                   "--view", "front"});
    std::ifstream a(dir.file("direct.png"), std::ios::binary), b(dir.file("again.png"), std::ios::binary);
    const std::string pa((std::istreambuf_iterator<char>(a)), {}), pb((std::istreambuf_iterator<char>(b)), {});
    assert_true(!pa.empty() && pa == pb);
}

// ---- crosscheck ---------------------------------------------------------------------------------

void test_crosscheck_no_target_summary(void **)
{
    const LightSetup light = make_light({0.3, 0.5, 0.8}, "--light");
    RunInfo info;
    info.light = &light;
    info.target = false;
    std::ostringstream out;
    print_report(out, info, {}, SharedFigures{}, {});
    std::printf("%s", out.str().c_str());
    assert_true(out.str().find("MIPS output = host output") == std::string::npos);
    assert_true(out.str().find("nothing ran on MIPS") != std::string::npos);
}

void test_crosscheck_build_hint(void **)
{
    TempDir dir("messages");
    TargetConfig tc;
    tc.build = dir.file("no_build_here");
    std::string e;
    try {
        Target t(tc);
    } catch (const Error &err) {
        e = err.subject() + ": " + err.what();
    }
    std::printf("  error line: vsh: %s\n", e.c_str());
    assert_true(e.find("--build") != std::string::npos);
    assert_true(e.find("no_build_here") != std::string::npos);
    assert_true(e.find("run `make crosscheck`") == std::string::npos);
}

// ---- the demo's labels ----------------------------------------------------------------------------

void test_demo_labels_by_data(void **)
{
    Volume other("raw_mri", 8, 8, 8, VSH_SCALAR_S16, {1, 1, 1});
    const Scene s = make_scene(std::move(other));
    for (const std::string &name : s.material_names)
        assert_true(name.find("tissue") == std::string::npos && name.find("bone") == std::string::npos);
    assert_true(s.classification.find("tissue") == std::string::npos
                || s.classification.find("name no tissue") != std::string::npos);
    assert_true(s.material_names[1] == "band 512 .. 1359");

    Volume head("cthead", 8, 8, 8, VSH_SCALAR_S16, {1, 1, 2});
    const Scene h = make_scene(std::move(head));
    assert_true(h.material_names[1] == "soft tissue" && h.material_names[2] == "bone");
}

// ---- presets by units -------------------------------------------------------------------------------

// A head-like ball in Hounsfield units: air -1000, soft tissue 40 inside radius 20, a bone shell
// of 700 between radius 14 and 17.
Volume hu_ball()
{
    Volume v("hu_ball", 48, 48, 48, VSH_SCALAR_S16, {1, 1, 1});
    for (uint32_t z = 0; z < 48; ++z)
        for (uint32_t y = 0; y < 48; ++y)
            for (uint32_t x = 0; x < 48; ++x) {
                const double r = std::sqrt((x - 23.5) * (x - 23.5) + (y - 23.5) * (y - 23.5) + (z - 23.5) * (z - 23.5));
                v.set(v.index(x, y, z), r > 20 ? -1000 : r > 17 ? 40 : r > 14 ? 700 : 40);
            }
    return v;
}

size_t lit(const RgbImage &img)
{
    size_t n = 0;
    for (size_t i = 0; i + 2 < img.rgb.size(); i += 3)
        n += (img.rgb[i] | img.rgb[i + 1] | img.rgb[i + 2]) != 0;
    return n;
}

void test_presets_by_units(void **)
{
    const Volume ball = hu_ball();
    const RenderScene picked = make_render_scene(ball, "auto");
    std::printf("  %s\n", picked.classification.c_str());
    assert_string_equal(picked.preset.c_str(), "ct-hu");
    assert_true(picked.classification.find("auto picked ct-hu") != std::string::npos);
    assert_true(picked.classification.find("-1000") != std::string::npos);

    // The CT head's own numbers start at 0: cthead.
    Volume raw("ctlike", 8, 8, 8, VSH_SCALAR_S16, {1, 1, 2});
    for (size_t i = 0; i < raw.voxels(); ++i)
        raw.set(i, static_cast<int32_t>(i * 5));
    assert_string_equal(make_render_scene(raw, "auto").preset.c_str(), "cthead");
    // "ct" is cthead's old name: the same map.
    const RenderScene old = make_render_scene(raw, "ct"), now = make_render_scene(raw, "cthead");
    assert_string_equal(old.preset.c_str(), "cthead");
    assert_true(old.classify == now.classify);

    // On HU data ct-hu shows skin and an opaque bone shell; cthead's raw thresholds (512 / 1360)
    // see only air and translucent skin there.
    RenderSettings s;
    s.progress = false;
    s.width = s.height = 64;
    s.method = RenderMethod::quarter;
    s.view = parse_view("front", "", "ct-hu");
    s.light = resolve_light("auto", s.view);
    RenderInput with_hu(hu_ball(), picked);
    RenderInput with_cthead(hu_ball(), make_render_scene(ball, "cthead"));
    const RgbImage a = render_volume(with_hu, s).image, b = render_volume(with_cthead, s).image;
    std::printf("  lit pixels: ct-hu %zu, cthead %zu of %d\n", lit(a), lit(b), 64 * 64);
    assert_true(lit(a) > 1000 && lit(a) > lit(b));
    // Soft tissue (40 HU) is skin and the shell (700 HU) bone under ct-hu; under cthead the
    // tissue is air and the bone translucent skin.
    const RenderScene wrong = make_render_scene(ball, "cthead");
    const auto material = [](const RenderScene &sc, int32_t v) {
        return sc.classify[static_cast<size_t>(v - scalar_min(VSH_SCALAR_S16)) >> sc.classify_shift];
    };
    assert_int_equal(material(picked, 40), 1);
    assert_int_equal(material(picked, 700), 2);
    assert_int_equal(material(picked, -1000), 0);
    assert_int_equal(material(wrong, 40), 0);
    assert_int_equal(material(wrong, 700), 1);
}

// --view with huge components is a direction like any other; only a given --up is blamed for
// being parallel (issue 21: "--up: is parallel" was printed with no --up given).
void test_huge_view_blames_no_absent_up(void **)
{
    const ViewSpec v = parse_view("1e308,1e308,1e308", "", "");
    const double third = 1.0 / std::sqrt(3.0);
    for (double c : v.dir)
        assert_true(std::fabs(c - third) < 1e-12);
    std::string subject;
    try {
        parse_view("1e308,1e308,1e308", "3e307,3e307,3e307", "");
    } catch (const Error &e) {
        subject = e.subject();
        std::printf("  error line: vsh: %s: %s\n", e.subject().c_str(), e.what());
    }
    assert_string_equal(subject.c_str(), "--up");
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scene_view_kept_under_up),
        cmocka_unit_test(test_write_vshn_passes_spacing),
        cmocka_unit_test(test_crosscheck_no_target_summary),
        cmocka_unit_test(test_crosscheck_build_hint),
        cmocka_unit_test(test_demo_labels_by_data),
        cmocka_unit_test(test_presets_by_units),
        cmocka_unit_test(test_huge_view_blames_no_absent_up),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
