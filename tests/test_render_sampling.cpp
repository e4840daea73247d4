// test_render_sampling.cpp - supersampling along the principal axis, the scene that follows it, the gradient-filter flag, and the header's value units for auto.
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include "base/error.hpp"
#include "base/parse.hpp"
#include "base/value_units.hpp"
#include "io/nrrd_io.hpp"
#include "render/render_sampling.hpp"
#include "scene/preset_data.hpp"
#include "scene/render_scene.hpp"

extern "C" {
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
}

namespace {

using vsh::Volume;

// A 3x4x2 u16 volume with value 100 x + 1000 y + 7 z (y steps of 1000, so halves are exact
// along y and rounding shows along x with factor 3).
Volume ramp_volume()
{
    Volume v("ramp", 3, 4, 2, VSH_SCALAR_U16, {1.0, 1.0, 2.0});
    for (uint32_t z = 0; z < v.nz; ++z)
        for (uint32_t y = 0; y < v.ny; ++y)
            for (uint32_t x = 0; x < v.nx; ++x)
                v.set(v.index(x, y, z), int32_t(100 * x + 1000 * y + 7 * z));
    return v;
}

void test_supersample_values(void **)
{
    const Volume v = ramp_volume();
    for (int axis = 0; axis < 3; ++axis)
        for (uint32_t f = 1; f <= vsh::max_supersample; ++f) {
            const Volume s = vsh::supersample_volume(v, axis, f, 1000);
            const uint32_t n[3] = {v.nx, v.ny, v.nz}, m[3] = {s.nx, s.ny, s.nz};
            for (int a = 0; a < 3; ++a) {
                assert_int_equal(m[a], a == axis ? f * (n[a] - 1) + 1 : n[a]);
                assert_true(std::fabs(s.aspect[size_t(a)] - v.aspect[size_t(a)] / (a == axis ? f : 1)) < 1e-12);
            }
            // every sample is the linear interpolation of the two neighbours, rounded half up
            for (uint32_t z = 0; z < s.nz; ++z)
                for (uint32_t y = 0; y < s.ny; ++y)
                    for (uint32_t x = 0; x < s.nx; ++x) {
                        double p[3] = {double(x), double(y), double(z)};
                        p[axis] /= f;
                        const double want = std::floor(100 * p[0] + 1000 * p[1] + 7 * p[2] + 0.5);
                        assert_int_equal(s.get(s.index(x, y, z)), int32_t(want));
                    }
        }
    bool refused = false;
    try {
        vsh::supersample_volume(v, 1, 4, 12); // 13 samples along y > 12
    } catch (const vsh::Error &) {
        refused = true;
    }
    assert_true(refused);
}

void test_supersample_scene(void **)
{
    const Volume v = ramp_volume();
    vsh::RenderScene s = vsh::make_render_scene(v, "cthead");
    const vsh::RenderScene before = s;
    const Volume finer = vsh::supersample_volume(v, 1, 2, 1000);
    vsh::supersample_scene(s, 1, 2, finer.aspect, "test");
    // weights: 1:1:2 -> 512, 512, 256; y doubled
    assert_int_equal(s.weights[0], before.weights[0]);
    assert_int_equal(s.weights[1], 2 * before.weights[1]);
    assert_int_equal(s.weights[2], before.weights[2]);
    assert_true(s.spacing == vsh::render_spacing(finer.aspect, "test"));
    // skin alpha 100: two half steps compose to the original opacity
    assert_int_equal(before.materials[1].a, 100);
    const double a = s.materials[1].a / 255.0, composed = 1.0 - (1.0 - a) * (1.0 - a);
    assert_true(std::fabs(composed - 100 / 255.0) < 1.0 / 255.0);
    assert_int_equal(s.materials[2].a, 255); // opaque stays opaque
    assert_int_equal(s.materials[0].a, 0);   // air stays air
    // a weight that would pass 16.0 is refused
    vsh::RenderScene heavy = before;
    heavy.weights[1] = 4096;
    bool refused = false;
    try {
        vsh::supersample_scene(heavy, 1, 2, finer.aspect, "test");
    } catch (const vsh::Error &) {
        refused = true;
    }
    assert_true(refused);
}

void test_principal_axis(void **)
{
    assert_int_equal(vsh::principal_axis({0, -1, 0}, {1, 1, 2}), 1);
    assert_int_equal(vsh::principal_axis({0.0, 0.6, 0.8}, {1, 1, 1}), 2);
    // spacing counts: 0.8 / 2 < 0.6 / 1
    assert_int_equal(vsh::principal_axis({0.0, 0.6, 0.8}, {1, 1, 2}), 1);
    // ties go to the later axis, as the renderer slices (render.h): resampling x here would
    // cost 4x the memory and cure nothing
    assert_int_equal(vsh::principal_axis({1, 0, 1}, {1, 1, 1}), 2);
    assert_int_equal(vsh::principal_axis({-1, 1, 0}, {1, 1, 1}), 1);
    assert_int_equal(vsh::principal_axis({2, 0, 1}, {1, 1, 0.5}), 2);
}

// The supersampled volume is held whole, so the readers' voxel limit holds for it too.
void test_supersample_voxel_limit(void **)
{
    const vsh::Volume v("cube", 8, 8, 8, VSH_SCALAR_U8, {1.0, 1.0, 1.0});
    const uint64_t before = vsh::max_voxels();
    vsh::set_max_voxels(8 * 8 * 29 - 1); // 4x along z: 8 x 8 x 29 voxels, one over the limit
    bool refused = false;
    try {
        (void)vsh::supersample_volume(v, 2, 4, VSH_RENDER_DIM_MAX);
    } catch (const vsh::Error &e) {
        refused = std::string(e.what()).find("over the limit") != std::string::npos;
    }
    vsh::set_max_voxels(8 * 8 * 29);
    const vsh::Volume ok = vsh::supersample_volume(v, 2, 4, VSH_RENDER_DIM_MAX);
    vsh::set_max_voxels(before);
    assert_true(refused);
    assert_int_equal(ok.nz, 29);
}

void test_filter_and_factor_text(void **)
{
    assert_int_equal(vsh::parse_gradient_filter("central", "--gradient-filter"), VSH_GRADIENT_CENTRAL);
    assert_int_equal(vsh::parse_gradient_filter("sobel", "--gradient-filter"), VSH_GRADIENT_SOBEL);
    assert_int_equal(vsh::parse_supersample("2", "--supersample"), 2);
    for (const char *bad : {"Sobel", "", "zucker"}) {
        bool refused = false;
        try {
            vsh::parse_gradient_filter(bad, "--gradient-filter");
        } catch (const vsh::Error &) {
            refused = true;
        }
        assert_true(refused);
    }
    for (const char *bad : {"0", "5", "2.0", "", "22"}) {
        bool refused = false;
        try {
            vsh::parse_supersample(bad, "--supersample");
        } catch (const vsh::Error &) {
            refused = true;
        }
        assert_true(refused);
    }
}

void test_units_pick_auto(void **)
{
    assert_true(vsh::names_hounsfield("HU"));
    assert_true(vsh::names_hounsfield(" hounsfield units "));
    assert_false(vsh::names_hounsfield("mm"));
    assert_string_equal(vsh::hounsfield_in_text("CT head, HU").c_str(), "HU");
    assert_string_equal(vsh::hounsfield_in_text("HUGE brain").c_str(), "");
    // 16-bit values 0 .. 2700 would be cthead by the values; the header's HU decides
    Volume v = ramp_volume();
    std::string why;
    assert_string_equal(vsh::auto_preset(v, why).c_str(), "cthead");
    v.units = "HU";
    assert_string_equal(vsh::auto_preset(v, why).c_str(), "ct-hu");
    assert_true(why.find("HU") != std::string::npos);
    v.units = "a.u.";
    assert_string_equal(vsh::auto_preset(v, why).c_str(), "cthead");
    assert_true(why.find("'a.u.' are not HU") != std::string::npos);
    // the units come in through an NRRD file's "sample units" (the field is added to a written
    // file's header by hand: write_nrrd leaves it out, see nrrd_io.cpp)
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / ("vsh_test_units_" + std::to_string(getpid()) + ".nrrd");
    v.units.clear();
    vsh::write_nrrd(v, file.string(), vsh::native_byte_order());
    {
        std::ifstream in(file, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const size_t first_line = bytes.find('\n');
        assert_true(first_line != std::string::npos);
        bytes.insert(first_line + 1, "sample units: HU\n");
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out << bytes;
    }
    const Volume back = vsh::read_nrrd(file.string());
    if (back.units != "HU")
        std::printf("  %s kept for a look: units '%s'\n", file.c_str(), back.units.c_str());
    else
        std::filesystem::remove(file);
    assert_string_equal(back.units.c_str(), "HU");
    assert_string_equal(vsh::auto_preset(back, why).c_str(), "ct-hu");
}

} // namespace

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_supersample_values),
        cmocka_unit_test(test_supersample_scene),
        cmocka_unit_test(test_principal_axis),
        cmocka_unit_test(test_supersample_voxel_limit),
        cmocka_unit_test(test_filter_and_factor_text),
        cmocka_unit_test(test_units_pick_auto),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
