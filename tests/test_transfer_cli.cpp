// test_transfer_cli.cpp - the transfer-function flags, presets mri and auto, the nothing-visible warning and `vsh info`.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

// Before cmocka.h, whose fail() macro would break CLI11's headers.
#include "cli/cmd_info.hpp"
#include "cli/cmd_render.hpp"

#include "support/tool_test.hpp"

#include "base/error.hpp"
#include "support/tool_errors.hpp"
#include "base/exit_status.hpp"
#include "base/volume_stats.hpp"
#include "scene/preset_data.hpp"
#include "scene/scene_json.hpp"
#include "scene/transfer_cli.hpp"

using namespace vsh;
using vsh_test::TempDir;

using vsh_test::error_of;
using vsh_test::expect_error;

namespace {

// Runs a subcommand through its real option parser; returns what it printed.
template <typename Options, typename Add, typename Run>
std::string run_command(const char *name, const std::vector<std::string> &args, Add add, Run run)
{
    CLI::App app("vsh");
    Options o;
    add(app, o);
    std::vector<std::string> argv{name};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<std::string> reversed(argv.rbegin(), argv.rend());
    app.parse(reversed);
    return vsh_test::captured_stdout([&] { run(o); });
}

std::string render(const std::vector<std::string> &args)
{
    return run_command<RenderOptions>("render", args, add_render_command, run_render);
}

std::string info(const std::vector<std::string> &args)
{
    return run_command<InfoOptions>("info", args, add_info_command, run_info);
}

void write_raw(const Volume &v, const std::string &path)
{
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char *>(v.bytes.data()),
                                                static_cast<std::streamsize>(v.bytes.size()));
}

// An MRI-like 8-bit volume: background noise around 20, a ball of tissue around 120 (radius 15).
Volume mri_like()
{
    Volume v("mri_like", 40, 40, 40, VSH_SCALAR_U8, {1, 1, 1});
    std::mt19937 rng(16);
    std::normal_distribution<double> background(20.0, 5.0), tissue(120.0, 10.0);
    for (uint32_t z = 0; z < 40; ++z)
        for (uint32_t y = 0; y < 40; ++y)
            for (uint32_t x = 0; x < 40; ++x) {
                const double r = std::sqrt((x - 19.5) * (x - 19.5) + (y - 19.5) * (y - 19.5) + (z - 19.5) * (z - 19.5));
                v.set(v.index(x, y, z), static_cast<int32_t>(std::lround(r < 15 ? tissue(rng) : background(rng))));
            }
    return v;
}

// A ball in Hounsfield units: air -1000 outside radius 14, soft tissue 40, a bone core of 800.
Volume hu_ball()
{
    Volume v("hu_ball", 32, 32, 32, VSH_SCALAR_S16, {1, 1, 1});
    for (uint32_t z = 0; z < 32; ++z)
        for (uint32_t y = 0; y < 32; ++y)
            for (uint32_t x = 0; x < 32; ++x) {
                const double r = std::sqrt((x - 15.5) * (x - 15.5) + (y - 15.5) * (y - 15.5) + (z - 15.5) * (z - 15.5));
                v.set(v.index(x, y, z), r > 14 ? -1000 : r > 8 ? 40 : 800);
            }
    return v;
}

TransferSpec spec_of(const std::string &opacity, const std::string &window = "", const std::string &colormap = "",
                     const std::string &gradient = "")
{
    TransferText t;
    t.opacity = opacity;
    t.window = window;
    t.colormap = colormap;
    t.gradient_opacity = gradient;
    return parse_transfer(t);
}

// The alpha a voxel of value v gets (the map, then the material, magnitude code 255).
int alpha_of(const RenderScene &s, int32_t v, vsh_scalar type)
{
    const size_t entry = static_cast<size_t>((v - scalar_min(type)) >> s.classify_shift);
    return s.alpha(s.classify.at(entry), 255);
}

// ---- ramps ------------------------------------------------------------------------------------

void test_opacity_ramp_u8(void **)
{
    RenderScene s = make_render_scene(VSH_SCALAR_U8, {1, 1, 1}, "value", "t");
    apply_transfer(s, VSH_SCALAR_U8, spec_of("20:0,80:1"));
    std::printf("  %s\n", s.classification.c_str());
    for (int32_t v = 0; v <= 255; ++v) {
        const double want = v <= 20 ? 0.0 : v >= 80 ? 255.0 : 255.0 * (v - 20) / 60.0;
        const int got = alpha_of(s, v, VSH_SCALAR_U8);
        if (std::fabs(got - want) > 0.51)
            fail_msg("value %d: alpha %d, want %.2f", v, got, want);
    }
}

void test_opacity_ramp_hu(void **)
{
    // s16 in HU: 256 materials over -500 .. 300 (bins of about 3.15 values): within the slope
    // times one bin plus half a level.
    RenderScene s = make_render_scene(VSH_SCALAR_S16, {1, 1, 1}, "ct-hu", "t");
    apply_transfer(s, VSH_SCALAR_S16, spec_of("-500:0,300:1"));
    const double slope = 255.0 / 800.0, bin = 801.0 / 254.0;
    double worst = 0;
    for (int32_t v = -1200; v <= 1200; ++v) {
        const double want = v <= -500 ? 0.0 : v >= 300 ? 255.0 : 255.0 * (v + 500) / 800.0;
        worst = std::max(worst, std::fabs(alpha_of(s, v, VSH_SCALAR_S16) - want));
    }
    std::printf("  HU ramp: worst |alpha - exact| %.3f levels (bound %.3f)\n", worst, slope * bin + 0.51);
    assert_true(worst <= slope * bin + 0.51);
    assert_int_equal(alpha_of(s, -1000, VSH_SCALAR_S16), 0);
    assert_int_equal(alpha_of(s, 2000, VSH_SCALAR_S16), 255);
}

void test_window_and_colormap(void **)
{
    // --window 40,400: alpha 0 at -160, 1 at 240, half at the centre; gray spans the same range.
    RenderScene s = make_render_scene(VSH_SCALAR_S16, {1, 1, 1}, "ct-hu", "t");
    apply_transfer(s, VSH_SCALAR_S16, spec_of("", "40,400", "gray"));
    std::printf("  %s\n", s.classification.c_str());
    assert_int_equal(alpha_of(s, -160, VSH_SCALAR_S16), 0);
    assert_int_equal(alpha_of(s, -1000, VSH_SCALAR_S16), 0);
    assert_int_equal(alpha_of(s, 240, VSH_SCALAR_S16), 255);
    assert_true(std::abs(alpha_of(s, 40, VSH_SCALAR_S16) - 128) <= 1);
    const RenderMaterial &mid = s.materials[s.classify[static_cast<size_t>(40 + 32768)]];
    assert_true(std::abs(int(mid.r) - 128) <= 2 && mid.r == mid.g && mid.g == mid.b);
    const RenderMaterial &top = s.materials[s.classify[static_cast<size_t>(1000 + 32768)]];
    assert_int_equal(top.r, 255);
    // bone's colour at the top of the window is white, at the bottom black
    apply_transfer(s, VSH_SCALAR_S16, spec_of("", "40,400", "bone"));
    assert_int_equal(s.materials[s.classify[static_cast<size_t>(-500 + 32768)]].b, 0);
    assert_int_equal(s.materials[s.classify[static_cast<size_t>(500 + 32768)]].g, 255);
}

void test_gradient_ramp(void **)
{
    // 8-bit, mag_shift 0: LO 4, HI 20 value units per voxel are codes 4 and 20; A = 0.5 halves alpha.
    RenderScene s = make_render_scene(VSH_SCALAR_U8, {1, 1, 1}, "value", "t");
    apply_transfer(s, VSH_SCALAR_U8, spec_of("20:0,80:1", "", "", "4:0,20:0.5"));
    const uint8_t m = s.classify[200];
    assert_int_equal(s.alpha(m, 4), 0);
    assert_int_equal(s.alpha(m, 255), 128);
    assert_int_equal(s.alpha(m, 12), 64);
    // 16-bit, mag_shift 4: codes are 16 value units
    RenderScene w = make_render_scene(VSH_SCALAR_S16, {1, 1, 1}, "ct-hu", "t");
    apply_transfer(w, VSH_SCALAR_S16, spec_of("", "", "", "160:0,640:1"));
    assert_int_equal(w.materials[2].mag_lo, 10);
    assert_int_equal(w.materials[2].mag_hi, 40);
    expect_error([] { RenderScene x = make_render_scene(VSH_SCALAR_U8, {1, 1, 1}, "value", "t");
                      apply_transfer(x, VSH_SCALAR_U8, spec_of("", "", "", "0:0,300:1,400:0")); }, "magnitudes must be 0 .. 255");
    expect_error([] { RenderScene x = make_render_scene(VSH_SCALAR_S16, {1, 1, 1}, "value", "t");
                      apply_transfer(x, VSH_SCALAR_S16, spec_of("", "", "", "0:0,5:1")); }, "one magnitude code");
}

// --gradient-opacity M:A,... with more than one rising segment: the opacity table of transfer.h,
// each material's alpha times the ramp, against the ramp evaluated in double.
void test_gradient_piecewise(void **)
{
    // 16-bit, mag_shift 4: magnitudes 160, 640, 1600, 3200 are codes 10, 40, 100, 200
    RenderScene s = make_render_scene(VSH_SCALAR_S16, {1, 1, 1}, "ct-hu", "t");
    apply_transfer(s, VSH_SCALAR_S16, spec_of("", "", "", "160:0,640:1,1600:1,3200:0.25"));
    size_t table_bytes = 0;
    assert_int_equal(vsh_tf_opacity_table_size(uint32_t(s.materials.size()), &table_bytes), VSH_OK);
    assert_int_equal(s.gradient_table.size(), table_bytes);
    assert_true(s.has_ramp());
    for (size_t m = 0; m < s.materials.size(); ++m) {
        assert_int_equal(s.materials[m].mag_lo, 0);
        assert_int_equal(s.materials[m].mag_hi, 0);
        for (uint32_t g = 0; g < 256; ++g) {
            const double f = g <= 10 ? 0.0 : g < 40 ? (g - 10) / 30.0 : g <= 100 ? 1.0
                           : g < 200 ? 1.0 - 0.75 * (g - 100) / 100.0 : 0.25;
            const double want = s.materials[m].a * f;
            assert_true(std::fabs(s.alpha(uint32_t(m), g) - want) <= 1.0);
        }
    }
    // a constant ramp (once refused: not LO:0,HI:A) keeps every alpha
    RenderScene c = make_render_scene(VSH_SCALAR_U8, {1, 1, 1}, "value", "t");
    apply_transfer(c, VSH_SCALAR_U8, spec_of("", "", "", "0:1,10:1"));
    for (uint32_t g = 0; g < 256; ++g)
        assert_int_equal(c.alpha(200, g), c.materials[200].a);
    // LO:0,HI:A stays plan.h's per-material ramp
    RenderScene o = make_render_scene(VSH_SCALAR_S16, {1, 1, 1}, "ct-hu", "t");
    apply_transfer(o, VSH_SCALAR_S16, spec_of("", "", "", "160:0,640:1"));
    assert_true(o.gradient_table.empty());
}

void test_parse_errors(void **)
{
    expect_error([] { parse_opacity_ramp("a:1", "--opacity"); }, "--opacity: 'a' is not a number");
    expect_error([] { parse_opacity_ramp("10:0,5:1", "--opacity"); }, "increasing order");
    expect_error([] { parse_opacity_ramp("10:1.5", "--opacity"); }, "alpha must be 0 .. 1");
    expect_error([] { parse_opacity_ramp("10:-0.1", "--opacity"); }, "alpha must be 0 .. 1");
    expect_error([] { parse_opacity_ramp("10", "--opacity"); }, "expected points like");
    expect_error([] { parse_opacity_ramp("", "--opacity"); }, "expected points like");
    expect_error([] { parse_opacity_ramp("1e9:0", "--opacity"); }, "outside");
    expect_error([] { parse_opacity_ramp("nan:0", "--opacity"); }, "not a number");
    expect_error([] { parse_colour_ramp("0:#12345G", "--color"); }, "hex digits");
    expect_error([] { parse_colour_ramp("0:123456", "--color"); }, "#RRGGBB");
    expect_error([] { parse_colour_ramp("5:#000000,4:#FFFFFF", "--color"); }, "increasing order");
    expect_error([] { parse_window("40", "--window"); }, "CENTRE,WIDTH");
    expect_error([] { parse_window("40,0", "--window"); }, "above 0");
    expect_error([] { parse_window("40,x", "--window"); }, "not a number");
    TransferText t;
    t.colormap = "rainbow";
    expect_error([&] { parse_transfer(t); }, "unknown colour map");
    t.colormap = "hot";
    expect_error([&] { parse_transfer(t); }, "needs --opacity or --window");
    t.colour = "0:#000000";
    t.opacity = "0:0,1:1";
    expect_error([&] { parse_transfer(t); }, "not both");
    // equal values are a step, not an error
    assert_int_equal(parse_opacity_ramp("10:0,10:1", "--opacity").size(), 2);
}

// ---- presets ----------------------------------------------------------------------------------

void test_mri_threshold(void **)
{
    const Volume v = mri_like();
    const OtsuSplit split = otsu(value_stats(v));
    std::printf("  Otsu: threshold %d, class means %.1f / %.1f, separability %.3f\n", split.threshold, split.mean_below,
                split.mean_above, split.separability);
    // between the classes: more than 3 sigma above the background (20, sigma 5), more than 3 sigma
    // below the tissue (120, sigma 10)
    assert_true(split.threshold > 35 && split.threshold < 90);
    const RenderScene s = make_render_scene(v, "mri");
    std::printf("  %s\n", s.classification.c_str());
    assert_string_equal(s.preset.c_str(), "mri");
    assert_int_equal(alpha_of(s, 20, VSH_SCALAR_U8), 0);
    assert_int_equal(alpha_of(s, 120, VSH_SCALAR_U8), 255);
    assert_true(s.has_ramp());
}

void test_auto_picks(void **)
{
    const RenderScene a = make_render_scene(mri_like(), "auto");
    std::printf("  %s\n", a.classification.c_str());
    assert_string_equal(a.preset.c_str(), "mri");
    const RenderScene b = make_render_scene(hu_ball(), "auto");
    assert_string_equal(b.preset.c_str(), "ct-hu");
    Volume raw("ctlike", 8, 8, 8, VSH_SCALAR_S16, {1, 1, 2});
    for (size_t i = 0; i < raw.voxels(); ++i)
        raw.set(i, static_cast<int32_t>(i * 5));
    assert_string_equal(make_render_scene(raw, "auto").preset.c_str(), "cthead");
    // 16-bit but small values (an MRI stored as u16): mri
    Volume small("mri16", 8, 8, 8, VSH_SCALAR_U16, {1, 1, 1});
    for (size_t i = 0; i < small.voxels(); ++i)
        small.set(i, static_cast<int32_t>(i % 300));
    std::string why;
    assert_string_equal(auto_preset(small, why).c_str(), "mri");
    assert_true(why.find("99th percentile") != std::string::npos);
}

// ---- the nothing-visible warning, --strict ----------------------------------------------------

void test_nothing_visible(void **)
{
    TempDir dir("nothing");
    Volume v("dim", 24, 24, 24, VSH_SCALAR_U8, {1, 1, 1});
    for (size_t i = 0; i < v.voxels(); ++i)
        v.set(i, 10 + static_cast<int32_t>(i % 7));
    write_raw(v, dir.file("dim.raw"));
    auto args = [&](const std::string &png, const std::string &ramp, bool strict) {
        std::vector<std::string> a{dir.file("dim.raw"), "--dims", "24x24x24", "--type", "u8", "--opacity", ramp,
                                   "-o", dir.file(png), "--size", "32", "--no-progress"};
        if (strict)
            a.push_back("--strict");
        return a;
    };
    const std::string out = render(args("a.png", "200:0,255:1", false));
    assert_true(out.find("nothing is visible") != std::string::npos);
    assert_true(out.find("the values range 10 .. 16") != std::string::npos);
    assert_true(out.find("try --opacity") != std::string::npos);
    assert_true(std::filesystem::exists(dir.file("a.png")));
    int code = 0;
    try {
        render(args("b.png", "200:0,255:1", true));
    } catch (const ExitStatus &e) {
        code = e.code;
    }
    assert_int_equal(code, 2);
    assert_true(std::filesystem::exists(dir.file("b.png")));
    // A visible ramp under --strict: no warning, no exception.
    const std::string ok = render(args("c.png", "5:0,12:1", true));
    assert_true(ok.find("nothing is visible") == std::string::npos);
}

// ---- vsh info ---------------------------------------------------------------------------------

void test_info(void **)
{
    TempDir dir("info");
    const Volume v = hu_ball();
    write_raw(v, dir.file("ball.raw"));
    const std::vector<std::string> base{dir.file("ball.raw"), "--dims", "32x32x32", "--type", "s16", "--aspect", "1:1:2"};
    const std::string text = info(base);
    assert_true(text.find("dimensions: 32x32x32") != std::string::npos);
    assert_true(text.find("sample type: s16") != std::string::npos);
    assert_true(text.find("orientation: unknown") != std::string::npos);
    assert_true(text.find("value range: -1000 .. 800") != std::string::npos);
    assert_true(text.find("auto would pick: ct-hu") != std::string::npos);
    std::vector<std::string> j = base;
    j.push_back("--json");
    const nlohmann::json doc = nlohmann::json::parse(info(j));
    assert_int_equal(doc["dimensions"][2].get<int>(), 32);
    assert_true(doc["spacing"][2].get<double>() == 2.0);
    assert_int_equal(doc["value_range"][0].get<int>(), -1000);
    // percentiles of the ball: most voxels are air (-1000), the median too; the 99th is bone
    const ValueStats st = value_stats(v);
    assert_int_equal(doc["percentiles"]["50"].get<int>(), st.percentile(50));
    assert_int_equal(doc["percentiles"]["99"].get<int>(), 800);
    assert_string_equal(doc["auto"]["preset"].get<std::string>().c_str(), "ct-hu");
    assert_string_equal(doc["orientation"].get<std::string>().c_str(), "unknown");
    // a built-in
    const nlohmann::json s = nlohmann::json::parse(info({"sphere", "--json"}));
    assert_string_equal(s["auto"]["preset"].get<std::string>().c_str(), "value");
}

// ---- scene files ----------------------------------------------------------------------------------

void test_scene_transfer(void **)
{
    const std::string head = R"({"volume": {"builtin": "sphere"}, "materials": [{"ka": 0, "kd": 0, "colour": [0, 0, 0], "alpha": 0},
        {"ka": 0.1, "kd": 0.9, "colour": [200, 200, 200]}],
        "classification": {"ranges": [{"from": 128, "to": 255, "material": 1}]}, )";
    const SceneFile ok = parse_scene(head + R"("transfer": {"opacity": "50:0,200:1", "colormap": "hot"}})", "s.json");
    assert_string_equal(ok.transfer.opacity.c_str(), "50:0,200:1");
    expect_error([&] { parse_scene(head + R"("transfer": {"opacity": "50:0,20:1"}})", "s.json"); },
                 "s.json: /transfer/opacity: values must be in increasing order");
    expect_error([&] { parse_scene(head + R"("transfer": {"opacty": "50:0"}})", "s.json"); }, "did you mean");
    expect_error([&] { parse_scene(head + R"("transfer": {"window": 40}})", "s.json"); }, "/transfer/window");
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_opacity_ramp_u8),
        cmocka_unit_test(test_opacity_ramp_hu),
        cmocka_unit_test(test_window_and_colormap),
        cmocka_unit_test(test_gradient_ramp),
        cmocka_unit_test(test_gradient_piecewise),
        cmocka_unit_test(test_parse_errors),
        cmocka_unit_test(test_mri_threshold),
        cmocka_unit_test(test_auto_picks),
        cmocka_unit_test(test_nothing_visible),
        cmocka_unit_test(test_info),
        cmocka_unit_test(test_scene_transfer),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
