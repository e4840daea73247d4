// test_scene_json.cpp - scene files: every shipped scene parses, each kind of mistake is named at its JSON pointer, NRRD volumes read, plans meet their reference bound.
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

// cmocka.h declares its functions without C linkage for C++.
extern "C" {
#include <cmocka.h>
}

#include "base/error.hpp"
#include "io/nrrd_io.hpp"
#include "plan/plan_reference.hpp"
#include "plan/plan_scene.hpp"
#include "scene/scene_json.hpp"
#include "scene/scene_volume.hpp"
#include "shading/layout_tables.hpp"

using namespace vsh;

namespace {

std::filesystem::path temp_dir()
{
    static const std::filesystem::path dir = [] {
        const auto d = std::filesystem::temp_directory_path() / ("vsh_test_scene_json_" + std::to_string(getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

void write_file(const std::filesystem::path &p, const std::string &bytes)
{
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    assert_true(bool(out));
}

// A scene around the given fragments (each "key": value, already JSON), on the built-in sphere.
std::string scene_text(const std::string &materials, const std::string &rest = "",
                       const std::string &volume = R"({"builtin": "sphere"})",
                       const std::string &classification = R"({"ranges": [{"from": 1, "to": 255, "material": 1}]})")
{
    return "{\"volume\": " + volume + ", \"classification\": " + classification + ", \"materials\": " + materials
         + (rest.empty() ? "" : ", " + rest) + "}";
}

const std::string two_materials = R"([{"ka": 0, "kd": 0, "colour": [0, 0, 0], "alpha": 0},
                                      {"ka": 0.1, "kd": 0.9, "colour": [255, 255, 255]}])";

// "FILE: what" of the Error parse_scene throws, or "" when it parses.
std::string error_of(const std::string &text)
{
    try {
        parse_scene(text, temp_dir() / "t.json");
    } catch (const Error &e) {
        return e.subject() + ": " + e.what();
    }
    return "";
}

void expect_error(const std::string &text, const std::string &want)
{
    const std::string got = error_of(text);
    const std::string prefix = (temp_dir() / "t.json").string() + ": ";
    if (got.rfind(prefix, 0) != 0 || got.find(want) == std::string::npos) {
        std::printf("  expected \"%s%s...\"\n  got      \"%s\"\n", prefix.c_str(), want.c_str(), got.c_str());
        fail();
    }
}

void test_shipped_scenes_parse(void **)
{
    size_t n = 0;
    for (const auto &entry : std::filesystem::directory_iterator("tools/scenes")) {
        if (entry.path().extension() != ".json")
            continue;
        try {
            const SceneFile s = read_scene(entry.path());
            assert_false(s.description.empty());
            assert_true(s.description.rfind(entry.path().filename().string() + " - ", 0) == 0);
            ++n;
        } catch (const Error &e) {
            std::printf("  %s: %s\n", e.subject().c_str(), e.what());
            fail();
        }
    }
    std::printf("  %zu scene files in tools/scenes parse and check\n", n);
    assert_true(n >= 9); // sphere, phantom, cthead, cthead_raw and the five cost-table scenes
}

void test_defaults_and_conversions(void **)
{
    const SceneFile s = parse_scene(scene_text(two_materials, R"("lights": [{"direction": [0, 0, 2]}])"),
                                    temp_dir() / "plain.json");
    assert_string_equal(s.name.c_str(), "plain");
    assert_int_equal(s.volume.type, VSH_SCALAR_U8);
    assert_int_equal(s.classify_shift, 0);
    assert_int_equal(s.mag_shift, 0);
    assert_int_equal(s.materials.size(), 2);
    assert_int_equal(s.materials[1].ka, 3277);  // round(0.1 * 32768)
    assert_int_equal(s.materials[1].kd, 29491); // round(0.9 * 32768)
    assert_int_equal(s.materials[1].ks, 0);
    assert_int_equal(s.materials[1].shininess, 1);
    assert_int_equal(s.materials[1].a, 255);
    assert_int_equal(s.materials[1].mag_lo, 0);
    assert_int_equal(s.materials[1].mag_hi, 0);
    assert_int_equal(s.lights.size(), 1);
    assert_int_equal(s.lights[0].dir[0], 0);
    assert_int_equal(s.lights[0].dir[2], 1000000); // the unit direction in millionths
    assert_int_equal(s.lights[0].colour[1], VSH_UQ15_ONE);
    assert_int_equal(s.lights[0].intensity, VSH_UQ15_ONE);
    assert_int_equal(s.view[2], -1000000);
    assert_int_equal(s.ambient, VSH_UQ15_ONE);
    assert_int_equal(s.sides, VSH_ONE_SIDED);
    assert_int_equal(s.effects, VSH_EFFECTS_ALL);
    assert_int_equal(s.layout, VSH_LAYOUT_QUARTER);
    assert_int_equal(s.depth_front, VSH_UQ15_ONE);
    assert_int_equal(s.default_material, 0);

    const SceneFile p = parse_scene(scene_text(R"([{"ka": 0, "kd": 0, "colour": [0, 0, 0]}, {"ka": 0.5, "kd": 0.5, "colour": [1, 2, 3]}])",
                                               R"("effects": {"specular": false, "depth_cue": false}, "sides": "two", "layout": "paper128")",
                                               R"({"builtin": "phantom"})",
                                               R"({"ranges": [{"from": 512, "to": 32767, "material": 1}]})"),
                                    temp_dir() / "p.json");
    assert_int_equal(p.volume.type, VSH_SCALAR_S16);
    assert_int_equal(p.classify_shift, 4); // 16-bit default
    assert_int_equal(p.mag_shift, 4);
    assert_int_equal(p.weights[0], 512);   // 1:1:2, UQ8.8
    assert_int_equal(p.weights[2], 256);
    assert_int_equal(p.effects, VSH_EFFECT_DIFFUSE | VSH_EFFECT_OPACITY);
    assert_int_equal(p.sides, VSH_TWO_SIDED);
    assert_int_equal(p.layout, VSH_LAYOUT_PAPER128);
    assert_int_equal(p.material_of(511), 0);
    assert_int_equal(p.material_of(512), 1);
    const std::vector<uint8_t> map = p.classify_map();
    assert_int_equal(map.size(), 4096);
    assert_int_equal(map[(511 + 32768) >> 4], 0);
    assert_int_equal(map[(512 + 32768) >> 4], 1);
    assert_int_equal(map.back(), 1);
}

// Each kind of mistake, named at its JSON pointer with what is wrong.
// "gradient_filter" and "supersample": the sampling keys of `vsh render` (docs/rings.md).
void test_sampling_keys(void **)
{
    const SceneFile plain = parse_scene(scene_text(two_materials), temp_dir() / "plain.json");
    assert_true(plain.gradient_filter.empty());
    assert_int_equal(plain.supersample, 0);
    const SceneFile s = parse_scene(scene_text(two_materials, R"("gradient_filter": "sobel", "supersample": 2)"),
                                    temp_dir() / "sampled.json");
    assert_string_equal(s.gradient_filter.c_str(), "sobel");
    assert_int_equal(s.supersample, 2);
    expect_error(scene_text(two_materials, R"("gradient_filter": "zucker")"), "/gradient_filter:");
    expect_error(scene_text(two_materials, R"("supersample": 5)"), "/supersample:");
    expect_error(scene_text(two_materials, R"("supersample": 1.5)"), "/supersample:");
}

void test_errors_name_the_pointer(void **)
{
    const std::string m3 = R"([{"ka": 0, "kd": 0, "colour": [0, 0, 0]}, {"ka": 0, "kd": 1, "colour": [1, 1, 1]},
                               {"ka": 0.1, "kd": 0.5, "ks": 1.5, "colour": [9, 9, 9]}])";
    expect_error(scene_text(m3), "/materials/2/ks: must be in [0, 1], got 1.5");
    expect_error(scene_text(R"([{"ka": 0, "kd": 0, "kss": 1, "colour": [0, 0, 0]}])"),
                 "/materials/0/kss: unknown key (did you mean \"ks\"?)");
    expect_error(scene_text(two_materials, R"("lights": [{"direction": [1, 0, 0], "intensity": "bright"}])"),
                 "/lights/0/intensity: must be a number, got a string (\"bright\")");
    expect_error(scene_text(two_materials, R"("ambient": 1e999)"),
                 "/ambient: must be a finite number; number overflow parsing '1e999' overflows a double");
    expect_error(scene_text(two_materials, R"("lights": [{"direction": [1, -1e400, 0]}])"),
                 "/lights/0/direction/1: must be a finite number");
    expect_error(scene_text(two_materials, R"("lights": [{"direction": [0, 0, 0]}])"),
                 "/lights/0/direction: must not be the zero vector");
    expect_error(scene_text(two_materials, R"("view": [0, 0])"), "/view: must have exactly 3 elements, got 2");
    expect_error(scene_text(two_materials, R"("lights": [{"direction": [1, "x", 0]}])"),
                 "/lights/0/direction/1: must be a number, got a string");
    expect_error(R"({"classification": {}, "materials": [{"ka": 0, "kd": 0, "colour": [0, 0, 0]}]})",
                 "/volume: is missing (required)");
    expect_error(scene_text(R"([{"ka": 0, "ka": 0.5, "kd": 0, "colour": [0, 0, 0]}])"),
                 "/materials/0/ka: key given twice in one object");
    expect_error(scene_text(R"([{"ka": 0, "kd": 0, "colour": [0, 0, 0], "mag_lo": 9, "mag_hi": 3}])"),
                 "/materials/0/mag_lo: must not exceed mag_hi (3), got 9");
    expect_error(scene_text(R"([{"ka": 0, "kd": 0, "colour": [0, 256, 0]}])"),
                 "/materials/0/colour/1: must be a whole number in [0, 255], got 256");
    expect_error(scene_text(R"([{"ka": 0, "kd": 0, "shininess": 8.5, "colour": [0, 0, 0]}])"),
                 "/materials/0/shininess: must be a whole number, got 8.5");
    expect_error(scene_text(R"([{"ka": 0, "kd": 0, "shininess": 0, "colour": [0, 0, 0]}])"),
                 "/materials/0/shininess: must be a whole number in [1, 255], got 0");
    expect_error(scene_text(two_materials, "", R"({"builtin": "phantom"})",
                            R"({"ranges": [{"from": 500, "to": 32767, "material": 1}]})"),
                 "/classification/ranges/0/from: must start a bin of 16 values (classify_shift 4): the map classifies "
                 "them together; use 496 or 512");
    expect_error(scene_text(two_materials, "", R"({"builtin": "phantom"})",
                            R"({"ranges": [{"from": 512, "to": 1000, "material": 1}]})"),
                 "/classification/ranges/0/to: must end a bin of 16 values (classify_shift 4): the map classifies them "
                 "together; use 991 or 1007");
    expect_error(scene_text(two_materials, "", R"({"builtin": "sphere"})",
                            R"({"ranges": [{"from": 1, "to": 100, "material": 1}, {"from": 50, "to": 255, "material": 1}]})"),
                 "/classification/ranges/1/from: range 50 .. 255 overlaps /classification/ranges/0 (1 .. 100)");
    expect_error(scene_text(two_materials, "", R"({"builtin": "sphere"})",
                            R"({"ranges": [{"from": 1, "to": 255, "material": 2}]})"),
                 "/classification/ranges/0/material: must name one of the 2 materials (0 .. 1), got 2");
    expect_error(scene_text(two_materials, "", R"({"builtin": "sphere"})", R"({"ranges": [{"from": 1, "to": 300, "material": 1}]})"),
                 "/classification/ranges/0/to: must be a whole number in [0, 255], got 300");
    expect_error(scene_text(two_materials, "", R"({"builtin": "sphere", "dims": [1, 1, 1]})"),
                 "/volume/dims: not allowed with \"builtin\"");
    expect_error(scene_text(two_materials, "", R"({"builtin": "teapot"})"),
                 "/volume/builtin: must be one of \"sphere\", \"phantom\", \"cthead\", got a string (\"teapot\")");
    expect_error(scene_text(two_materials, "", R"({"path": "v.raw", "type": "u8"})"), "/volume/dims: is missing (required)");
    expect_error(scene_text(two_materials, "", R"({"path": "v.raw", "dims": [4, 4, 4], "type": "u8", "aspect": [1, 1, 17]})"),
                 "/volume/aspect: spacing 1:1:17: the largest voxel spacing may be at most 16 times the smallest");
    expect_error(scene_text(two_materials, R"("sides": "both")"), "/sides: must be one of \"one\", \"two\"");
    expect_error(scene_text(two_materials, R"("effects": {"difuse": false})"),
                 "/effects/difuse: unknown key (did you mean \"diffuse\"?)");
    expect_error(scene_text(two_materials, R"("lights": [{"direction": [1, 0, 0]}, {"direction": [1, 0, 0]},
        {"direction": [1, 0, 0]}, {"direction": [1, 0, 0]}, {"direction": [1, 0, 0]}, {"direction": [1, 0, 0]},
        {"direction": [1, 0, 0]}, {"direction": [1, 0, 0]}, {"direction": [1, 0, 0]}])"),
                 "/lights: must have 0 to 8 elements, got 9");
    expect_error(scene_text(R"([{"ka": 0, "kd": 0, "colour": [0, 0, 0]}, {"ka": 0, "kd": 0.5, "ks": 0.5, "colour": [9, 9, 9]}])",
                            R"("lights": [{"direction": [0.3, 0.5, 0.81]}], "view": [0.6, 1, 1.62])"),
                 "/lights/0/direction: shines along the view");
    expect_error(R"({"volume": {"builtin": "sphere"},})", "not valid JSON: parse error at line 1, column 34");
    expect_error(R"({"materials": [{"ka": 0}, {"ka": ]})", "not valid JSON (in /materials/1/ka): parse error at line 1");
    expect_error("[1, 2]", "(the document): must be an object, got an array ([1,2])");
    expect_error(scene_text(two_materials, R"("depth_cue": {"front": 1, "back": -0.5})"),
                 "/depth_cue/back: must be in [0, 1], got -0.5");
    // The same light along the view without a specular material is fine: no half vector needed.
    assert_string_equal(
        error_of(scene_text(two_materials, R"("lights": [{"direction": [0.3, 0.5, 0.81]}], "view": [0.6, 1, 1.62])")).c_str(),
        "");
}

// An attached NRRD (s16, big-endian, spacings) and a detached .nhdr: the samples as written.
void test_nrrd_volumes(void **)
{
    const std::filesystem::path dir = temp_dir();
    std::string data;
    std::vector<int16_t> values;
    for (int i = 0; i < 4 * 3 * 2; ++i) {
        const int16_t v = int16_t(i * 300 - 2000);
        values.push_back(v);
        data += char(uint16_t(v) >> 8);
        data += char(uint16_t(v) & 0xFF);
    }
    write_file(dir / "a.nrrd", "NRRD0004\n# a comment\ntype: short\ndimension: 3\nsizes: 4 3 2\nendian: big\n"
                               "encoding: raw\nspacings: 1 1 2\ncontent:=anything\n\n" + data);
    write_file(dir / "d.raw", data);
    write_file(dir / "d.nhdr", "NRRD0005\ntype: int16\ndimension: 3\nsizes: 4 3 2\nendian: big\nencoding: raw\n"
                               "space dimension: 3\nspace directions: (1,0,0) (0,1,0) (0,0,2)\ndata file: d.raw\n");
    for (const char *name : {"a.nrrd", "d.nhdr"}) {
        const std::filesystem::path p = dir / name;
        const SceneFile s = parse_scene(scene_text(two_materials, "", "{\"path\": \"" + std::string(name) + "\"}",
                                                   R"({"ranges": [{"from": 0, "to": 32767, "material": 1}]})"),
                                        dir / "n.json");
        assert_true(s.volume.nrrd);
        assert_int_equal(s.volume.type, VSH_SCALAR_S16);
        assert_int_equal(s.volume.dims[0], 4);
        assert_int_equal(s.volume.dims[2], 2);
        assert_int_equal(s.weights[0], 512);
        assert_int_equal(s.weights[2], 256);
        const Volume v = load_scene_volume(s.volume, "");
        assert_int_equal(v.voxels(), values.size());
        for (size_t i = 0; i < values.size(); ++i)
            assert_int_equal(v.get(i), values[i]);
    }
    // Scene files read NRRD through the tool's one reader (Teem): the header when the scene is
    // parsed, the samples when its volume is loaded.  Each error names the file.
    auto nrrd_error = [&](bool header_only, const std::string &header, const std::string &want) {
        const std::filesystem::path bad = dir / "bad.nrrd";
        write_file(bad, header + "\n" + data);
        try {
            if (header_only)
                read_nrrd_info(bad.string());
            else
                read_nrrd(bad.string());
        } catch (const Error &e) {
            const std::string what = e.what();
            if (what.find(want) != std::string::npos && e.subject() == bad.string())
                return;
            std::printf("  expected \"%s\" naming %s, got \"%s\"\n", want.c_str(), bad.c_str(), e.what());
        }
        fail();
    };
    nrrd_error(true, "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 3 2\nendian: big\nencoding: raw\n",
               "sample type 'float' is not a volume type here");
    nrrd_error(true, "P5 not nrrd\n", "not a readable NRRD");
    nrrd_error(true, "NRRD0004\ntype: short\ndimension: 4\nsizes: 2 4 3 2\nendian: big\nencoding: raw\n",
               "a 4-D NRRD; a volume needs 3 axes");
    nrrd_error(false, "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 3\nendian: big\nencoding: raw\n",
               "not a readable NRRD: fread got only 24");
    // The header alone is enough for the scene: its size and spacing come from it.
    write_file(dir / "h.nrrd", "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 5 6 7\nendian: little\nencoding: raw\n"
                               "spacings: 0.5 0.5 1.5\n\n");
    const NrrdInfo h = read_nrrd_info((dir / "h.nrrd").string());
    assert_int_equal(h.type, VSH_SCALAR_U16);
    assert_int_equal(h.dims[0], 5);
    assert_int_equal(h.dims[1], 6);
    assert_int_equal(h.dims[2], 7);
    assert_true(h.aspect[0] == 0.5 && h.aspect[2] == 1.5);
    // The header gives the size: a scene may not repeat it.
    expect_error(scene_text(two_materials, "", R"({"path": "a.nrrd", "type": "u8"})"),
                 "/volume/type: not allowed for an NRRD file");
}

// A small volume through a plan with every effect, against the reference: within the derived
// bound; and the check itself fails when the output is off by more than the bound.
void test_plan_within_reference_bound(void **)
{
    const std::filesystem::path dir = temp_dir();
    std::string raw;
    const int n = 24;
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double r = std::sqrt((x - 11.3) * (x - 11.3) + (y - 12.1) * (y - 12.1) + (z - 11.7) * (z - 11.7));
                raw += char(uint8_t(std::lround(255.0 * std::clamp((8.0 - r) / 5.0 + 0.5, 0.0, 1.0))));
            }
    write_file(dir / "ball.raw", raw);
    const std::string text = scene_text(
        R"([{"ka": 0, "kd": 0, "colour": [0, 0, 0], "alpha": 0},
            {"ka": 0.1, "kd": 0.6, "ks": 0.5, "shininess": 20, "colour": [250, 200, 150], "mag_lo": 2, "mag_hi": 20}])",
        R"("lights": [{"direction": [0.3, 0.5, 0.81]}, {"direction": [-1, 0.2, 0.3], "colour": [0.5, 0.6, 1], "intensity": 0.5}],
           "view": [0.1, -0.2, -1], "depth_cue": {"back": 0.5})",
        R"({"path": "ball.raw", "dims": [24, 24, 24], "type": "u8"})");
    const SceneFile s = parse_scene(text, dir / "ball.json");
    const LayoutTables tables;
    PlanVolumes volumes("");
    const auto pv = volumes.get(s);
    assert_true(volumes.get(s) == pv); // normalized once
    const BuiltPlan plan(s, tables);
    assert_int_equal(plan.plan().effects, VSH_EFFECTS_ALL);
    assert_int_equal(plan.plan().family, VSH_PLAN_LANES);
    std::vector<uint32_t> rgba(pv->packed.size());
    plan.shade(pv->packed.data(), rgba.data(), rgba.size());
    const PlanErrors e = compare_with_reference(s, *pv, plan.plan(), rgba);
    for (const std::string &f : e.failures)
        std::printf("  %s\n", f.c_str());
    assert_true(e.ok());
    assert_true(e.visible > 1000);
    assert_true(e.max_code_error <= e.max_bound);
    std::printf("  24^3 ball, every effect, 2 lights: RMSE %.3f <= bound %.3f, max %u <= %u levels from the code oracle\n",
                e.rmse, e.rmse_bound, e.max_code_error, e.max_bound);

    std::vector<uint32_t> broken = rgba;
    for (size_t i = 0; i < broken.size(); ++i)
        if ((broken[i] >> 24) != 0 && (broken[i] & 0xFF) < 200) {
            broken[i] += e.max_bound + 1; // red off by more than any bound
            break;
        }
    const PlanErrors b = compare_with_reference(s, *pv, plan.plan(), broken);
    assert_int_equal(b.over_bound, 1);
    assert_false(b.ok());
}

// Bad input (issue #11): directions too short to normalize, NRRD paths that are not files.
void test_bad_input_regressions(void **)
{
    // (1e-320, 0, 0) is not zero, but its length underflows: it once normalized to NaN
    expect_error(scene_text(two_materials, R"("lights": [{"direction": [1e-320, 0, 0]}])"),
                 "/lights/0/direction: is too short to have a direction");
    expect_error(scene_text(two_materials, R"("view": [0, -4e-324, 0])"), "/view: is too short to have a direction");
    // an NRRD "path" that is a folder (or a device) is refused before its header is read
    const std::string folder = R"({"volume": {"path": ".", "format": "nrrd"}, "classification": {}, "materials": )"
                             + two_materials + "}";
    expect_error(folder, "/volume/path: must name a regular file");
    // a key with a newline in it (found by fuzz_scene): the error stays one line
    const std::string line = error_of("{\"bad\\nkey\": 1}");
    assert_true(line.find('\n') == std::string::npos);
    assert_true(line.find("/bad\\nkey: unknown key") != std::string::npos);
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shipped_scenes_parse),     cmocka_unit_test(test_defaults_and_conversions),
        cmocka_unit_test(test_sampling_keys),
        cmocka_unit_test(test_errors_name_the_pointer),  cmocka_unit_test(test_nrrd_volumes),
        cmocka_unit_test(test_plan_within_reference_bound), cmocka_unit_test(test_bad_input_regressions),
    };
    const int failed = cmocka_run_group_tests(tests, nullptr, nullptr);
    std::error_code ec;
    std::filesystem::remove_all(temp_dir(), ec);
    return failed;
}
