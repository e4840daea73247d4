// test_render_slab.cpp - vsh render --slab: the streamed raw volume renders bit-identical to the whole one, every axis and slab size.
#include <algorithm>
#include <cmath>
#include <array>
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

// Before cmocka.h, whose fail() macro would break CLI11's headers.
#include "cli/cmd_render.hpp"

extern "C" {
#include <cmocka.h>
}

#include "support/tool_test.hpp"

#include "base/error.hpp"
#include "base/vsh_api.hpp"
#include "io/raw_io.hpp"
#include "io/raw_slab_reader.hpp"
#include "render/render_run.hpp"
#include "scene/render_scene.hpp"

using namespace vsh;
using vsh_test::TempDir;
namespace fs = std::filesystem;

namespace {

// A lumpy ball (two densities, noise on the rim) written as a raw file in `order`.
Volume ball(uint32_t nx, uint32_t ny, uint32_t nz, vsh_scalar type, std::array<double, 3> aspect = {1, 1, 1})
{
    Volume v("ball", nx, ny, nz, type, aspect);
    uint32_t seed = 12345;
    for (uint32_t z = 0; z < nz; ++z)
        for (uint32_t y = 0; y < ny; ++y)
            for (uint32_t x = 0; x < nx; ++x) {
                const double dx = (x + 0.5) / nx - 0.5, dy = (y + 0.5) / ny - 0.45, dz = (z + 0.5) / nz - 0.55;
                const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
                seed = seed * 1103515245u + 12345u;
                const int noise = static_cast<int>((seed >> 16) % 17) - 8;
                const bool wide = type == VSH_SCALAR_U16 || type == VSH_SCALAR_S16;
                const int inner = wide ? 2200 : 230, outer = wide ? 900 : 120, air = wide ? 50 : 10;
                const int value = r < 0.22 ? inner : r < 0.4 ? outer : air;
                v.set(v.index(x, y, z), value + noise * (wide ? 8 : 1));
            }
    return v;
}

RenderSettings settings(const std::array<double, 3> &dir, RenderMethod method)
{
    RenderSettings s;
    s.method = method;
    s.view.dir = dir;
    s.view.up = std::fabs(dir[2]) > 0.9 ? std::array<double, 3>{0, 1, 0} : std::array<double, 3>{0, 0, -1};
    s.view.name = "test";
    s.light = resolve_light("auto", s.view);
    s.width = 64;
    s.height = 56;
    s.progress = false;
    return s;
}

struct Case {
    uint32_t nx, ny, nz;
    vsh_scalar type;
    ByteOrder order;
    const char *preset;
    std::array<double, 3> aspect;
};

void test_slab_render_identical(void **)
{
    const Case cases[] = {
        {23, 17, 13, VSH_SCALAR_U16, ByteOrder::big, "ct", {1, 1, 1}}, // ct: the opacity ramp goes through a shading plan
        {19, 21, 11, VSH_SCALAR_U8, ByteOrder::little, "value", {1, 1, 1}}, // value: the plain table kernel
        // a CT's anisotropic spacing, no longer rounded: fixed-point spacing and gradient weights
        {23, 17, 13, VSH_SCALAR_S16, ByteOrder::little, "ct", {0.957, 0.957, 1.5}},
    };
    const std::array<double, 3> views[] = {{0.2, -0.3, 1}, {-0.1, 0.3, -1}, {1, 0.3, -0.2},
                                           {-1, 0.2, 0.4}, {0.3, 1, 0.2}, {-0.2, -1, -0.3}};
    TempDir dir("render_slab");
    int compared = 0;
    for (const Case &c : cases) {
        const Volume v = ball(c.nx, c.ny, c.nz, c.type, c.aspect);
        const std::string raw = dir.file(std::string("ball_") + c.preset + std::to_string(compared) + ".raw");
        write_raw(v, raw, c.order);
        const RenderScene scene = make_render_scene(v.type, v.aspect, c.preset, raw);
        RenderInput whole(Volume(v), scene);
        for (RenderMethod method : {RenderMethod::quarter, RenderMethod::paper128}) {
            for (const auto &d : views) {
                const RenderSettings s = settings(d, method);
                const RenderResult ref = render_volume(whole, s);
                size_t lit = 0;
                for (uint8_t b : ref.image.rgb)
                    lit += b != 0;
                assert_true(lit > ref.image.rgb.size() / 10); // the ball is in the picture
                for (uint32_t slab : {1u, 2u, 3u, 7u, c.nz}) {
                    SlabInput in;
                    in.path = raw;
                    in.name = "ball";
                    in.dims = {c.nx, c.ny, c.nz};
                    in.type = c.type;
                    in.order = c.order;
                    in.slab = slab;
                    in.temp_folder = dir.path.string();
                    RenderInput streamed(in, scene);
                    const RenderResult got = render_volume(streamed, s);
                    if (got.image.rgb != ref.image.rgb) {
                        size_t diff = 0;
                        for (size_t i = 0; i < got.image.rgb.size(); ++i)
                            diff += got.image.rgb[i] != ref.image.rgb[i];
                        print_error("%s %s view (%g, %g, %g) axis %c slab %u: %zu bytes differ\n", c.preset,
                                    method_name(method), d[0], d[1], d[2], "xyz"[got.view.axis], slab, diff);
                        fail();
                    }
                    assert_int_equal(got.view.axis, ref.view.axis);
                    ++compared;
                }
            }
        }
    }
    // The scratch file of an x or y render is unlinked at once: only the raw files remain.
    assert_int_equal(dir.entries(), 3);
    std::printf("  %d streamed renders bit-identical to the whole-volume render (axes x, y, z both ways, slabs 1, 2, 3, 7, nz)\n",
                compared);
}

// The tool's normalizer is vsh_normalize_slab on a window read by RawSlabReader: its words equal
// vsh_normalize of the whole volume, slab borders included.
void test_slab_words_identical(void **)
{
    TempDir dir("render_slab");
    const Volume v = ball(9, 7, 12, VSH_SCALAR_S16);
    const std::string raw = dir.file("words.raw");
    write_raw(v, raw, ByteOrder::big);
    const RenderScene scene = make_render_scene(v.type, v.aspect, "ct", raw);
    const vsh_normalize_params p = scene.params();
    std::vector<uint32_t> whole(v.voxels());
    const vsh_volume vv = v.view();
    assert_int_equal(vsh_normalize(&vv, &p, whole.data(), whole.size()), VSH_OK);
    RawSlabReader reader(raw, {9, 7, 12}, VSH_SCALAR_S16, ByteOrder::big);
    const size_t plane = 9 * 7;
    std::vector<uint8_t> window;
    for (uint32_t slab : {1u, 2u, 3u, 7u, 12u})
        for (uint32_t z0 = 0; z0 < 12; z0 += slab) {
            const uint32_t z1 = std::min(12u, z0 + slab), w0 = z0 ? z0 - 1 : 0, w1 = std::min(12u, z1 + 1);
            reader.read(w0, w1, window);
            vsh_volume w = vv;
            w.data = window.data();
            w.nz = w1 - w0;
            std::vector<uint32_t> words(plane * (z1 - z0));
            assert_int_equal(vsh_normalize_slab(&w, &p, z0 - w0, z1 - w0, words.data(), words.size()), VSH_OK);
            assert_true(std::equal(words.begin(), words.end(), whole.begin() + static_cast<std::ptrdiff_t>(z0 * plane)));
        }
}

void test_slab_errors(void **)
{
    TempDir dir("render_slab");
    const Volume v = ball(8, 8, 5, VSH_SCALAR_U8);
    const std::string raw = dir.file("e.raw");
    write_raw(v, raw, ByteOrder::little);
    const RenderScene scene = make_render_scene(v.type, v.aspect, "value", raw);
    SlabInput in;
    in.path = raw;
    in.name = "e";
    in.dims = {8, 8, 5};
    in.type = VSH_SCALAR_U8;
    in.slab = 2;
    in.temp_folder = dir.path.string();
    auto message = [&](const SlabInput &x, RenderMethod m) -> std::string {
        try {
            RenderInput r(x, scene);
            render_volume(r, settings({0, 0.2, 1}, m));
        } catch (const Error &e) {
            return e.subject() + ": " + e.what();
        }
        return "";
    };
    SlabInput x = in;
    x.slab = 6; // more than nz
    assert_true(message(x, RenderMethod::quarter).find("--slab") == 0);
    x = in;
    x.dims = {8, 8, 6}; // the file is one slice short
    std::string m = message(x, RenderMethod::quarter);
    if (m.find(raw) != 0 || m.find("bytes") == std::string::npos) {
        print_error("a raw file of the wrong size: got '%s'\n", m.c_str());
        fail();
    }
    x = in;
    x.path = dir.file("missing.raw");
    assert_true(message(x, RenderMethod::quarter).find("missing.raw") != std::string::npos);
    x = in;
    m = message(x, RenderMethod::trad); // trad needs the float normals of the whole volume
    assert_true(m.find("--slab") != std::string::npos);
    std::printf("  errors: %s\n", m.c_str());
}

} // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_slab_render_identical),
        cmocka_unit_test(test_slab_words_identical),
        cmocka_unit_test(test_slab_errors),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
