// test_view_state.cpp - the viewer's state without a window: drags, method cycle, zoom, exact light texts; --orbit light:N; the animated GIF writer.
#include <csetjmp>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

// Before cmocka.h, whose fail() macro would break CLI11's headers.
#include "cli/cmd_render.hpp"

extern "C" {
#include <cmocka.h>
}

#include "support/tool_test.hpp"

#include "base/error.hpp"
#include "image/anim_out.hpp"
#include "render/render_frames.hpp"
#include "view/view_state.hpp"

using namespace vsh;
using vsh_test::TempDir;

namespace {

RenderSettings base_settings()
{
    RenderSettings s;
    s.progress = false;
    s.width = s.height = 64;
    s.view = parse_view("oblique", "", "value");
    s.light = resolve_light("auto", s.view);
    return s;
}

template <typename F> bool throws(F f)
{
    try {
        f();
    } catch (const Error &) {
        return true;
    }
    return false;
}

// The texts read back as vsh render reads them: the same doubles as `--view TEXT --up TEXT`, the
// same direction as the settings they came from (a --view vector is taken as a unit vector).
void test_texts_round_trip(void **)
{
    const RenderSettings base = base_settings();
    ViewState state = initial_view_state(base, "auto");
    assert_string_equal(state.light.c_str(), "auto");
    const RenderSettings again = frame_settings_of(state, base, "value");
    const ViewSpec as_render = parse_view(state.view, state.up, "value");
    const glm::dvec3 d0 = glm::normalize(glm::dvec3(base.view.dir[0], base.view.dir[1], base.view.dir[2]));
    const glm::dvec3 d1(again.view.dir[0], again.view.dir[1], again.view.dir[2]);
    assert_true(glm::length(glm::cross(d0, d1)) < 1e-15 && glm::dot(d0, d1) > 0.0);
    for (int a = 0; a < 3; ++a) {
        assert_true(again.view.dir[a] == as_render.dir[a]);
        assert_true(again.view.up[a] == base.view.up[a]);
    }
    assert_true(again.light.requested == base.light.requested);
    drag_light(state, again, 40, -25);
    const RenderSettings moved = frame_settings_of(state, base, "value");
    const LightSetup from_text = resolve_light(state.light, moved.view);
    assert_true(from_text.requested == moved.light.requested);
    assert_true(moved.light.requested != base.light.requested);
    assert_true(std::fabs(glm::length(moved.light.requested) - 1.0) < 1e-12);
}

// A light drag moves the light only; a view drag moves the eye and keeps the light in the volume.
void test_drags(void **)
{
    const RenderSettings base = base_settings();
    ViewState state = initial_view_state(base, "auto");
    const RenderSettings first = frame_settings_of(state, base, "value");
    rotate_view(state, first, 30, 10);
    const RenderSettings turned = frame_settings_of(state, base, "value");
    assert_string_not_equal(state.light.c_str(), "auto"); // pinned before the eye moved
    assert_true(glm::length(turned.light.requested - first.light.requested) < 1e-12);
    assert_true(glm::length(glm::dvec3(turned.view.dir[0], turned.view.dir[1], turned.view.dir[2])
                            - glm::normalize(glm::dvec3(first.view.dir[0], first.view.dir[1], first.view.dir[2])))
                > 0.1);
    // half a turn per window width: a drag of the full width turns the light round to its opposite side
    ViewState s2 = initial_view_state(base, "0,0,1");
    RenderSettings front = frame_settings_of(s2, base, "value");
    front.view = parse_view("0,0,-1", "0,1,0", "value");
    drag_light(s2, front, static_cast<int>(s2.width), 0);
    const LightSetup l = resolve_light(s2.light, front.view);
    assert_true(l.requested.z < -0.999);
}

void test_method_cycle_and_zoom(void **)
{
    assert_true(next_method(RenderMethod::quarter) == RenderMethod::lut);
    assert_true(next_method(RenderMethod::lut) == RenderMethod::trad);
    assert_true(next_method(RenderMethod::trad) == RenderMethod::quarter);
    assert_true(next_method(RenderMethod::paper768) == RenderMethod::quarter);
    assert_int_equal(zoomed(512, 0), 512);
    assert_int_equal(zoomed(512, 1), 563);
    assert_int_equal(zoomed(16, -5), 16);
    assert_int_equal(zoomed(4000, 20), VSH_RENDER_DIM_MAX);
}

void test_orbit_spec(void **)
{
    OrbitSpec s = parse_orbit_spec("light:36", "--orbit");
    assert_true(s.what == Orbit::light);
    assert_int_equal(s.frames, 36);
    s = parse_orbit_spec("view", "--orbit");
    assert_true(s.what == Orbit::view);
    assert_int_equal(s.frames, 0);
    for (const char *bad : {"light:", "light:0", "light:3601", "light:x", "eye:4", "light:-2", "light:99999"})
        assert_true(throws([&] { parse_orbit_spec(bad, "--orbit"); }));
}

// Four frames become one GIF with four images; a .webp animation is refused before anything is written.
void test_animation(void **)
{
    TempDir dir("view_state");
    std::vector<RgbImage> frames;
    for (uint8_t v : {0, 80, 160, 240})
        frames.emplace_back(8, 6, std::array<uint8_t, 3>{v, uint8_t(255 - v), 7});
    const std::string gif = (dir.path / "four.gif").string();
    write_animation(frames, gif, 25);
    std::ifstream in(gif, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    assert_true(bytes.rfind("GIF89a", 0) == 0);
    size_t images = 0;
    for (size_t at = bytes.find("\x21\xf9\x04"); at != std::string::npos; at = bytes.find("\x21\xf9\x04", at + 1))
        ++images;
    assert_int_equal(images, 4);
    assert_true(throws([&] { write_animation(frames, (dir.path / "four.webp").string(), 25); }));
    assert_false(std::ifstream((dir.path / "four.webp").string()).good());
    assert_true(is_animation_name("A.GIF") && is_animation_name("b.webp") && !is_animation_name("c.png"));
}

} // namespace

int main()
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_texts_round_trip),
        cmocka_unit_test(test_drags),
        cmocka_unit_test(test_method_cycle_and_zoom),
        cmocka_unit_test(test_orbit_spec),
        cmocka_unit_test(test_animation),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
