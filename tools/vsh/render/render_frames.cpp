// render_frames.cpp - a series of frames with the light or the eye orbiting, each timed (render_frames.hpp).
#include "render/render_frames.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/glm.hpp>

#include "base/error.hpp"

namespace vsh {
namespace {

glm::dvec3 vec(const std::array<double, 3> &a) { return {a[0], a[1], a[2]}; }
std::array<double, 3> arr(const glm::dvec3 &v) { return {v.x, v.y, v.z}; }

// v turned by `angle` radians about the unit axis a (Rodrigues).
glm::dvec3 turn(const glm::dvec3 &v, const glm::dvec3 &a, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(a, v) * s + a * glm::dot(a, v) * (1.0 - c);
}

// The settings of frame i of n.
RenderSettings frame_settings(const RenderSettings &base, uint32_t i, uint32_t n, Orbit orbit)
{
    RenderSettings s = base;
    if (i == 0)
        return s;
    const double angle = 2.0 * M_PI * double(i) / double(n);
    const glm::dvec3 axis = glm::normalize(vec(base.view.up));
    if (orbit == Orbit::view) {
        s.view.dir = arr(turn(vec(base.view.dir), axis, angle));
        return s;
    }
    if (base.lights.empty()) {
        s.light = make_light(arr(turn(base.light.requested, axis, angle)), "--orbit light");
        return s;
    }
    for (vsh_scene_light &l : s.lights) {
        const glm::dvec3 d = turn(glm::dvec3(l.dir[0], l.dir[1], l.dir[2]), axis, angle);
        const double m = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
        for (int a = 0; a < 3; ++a)
            l.dir[a] = static_cast<int32_t>(std::lround(d[a] / m * double(1 << 24)));
    }
    return s;
}

} // namespace

Orbit parse_orbit(const std::string &text, const std::string &option)
{
    if (text == "light")
        return Orbit::light;
    if (text == "view")
        return Orbit::view;
    throw Error(option, "expected light or view, got '" + text + "'");
}

OrbitSpec parse_orbit_spec(const std::string &text, const std::string &option)
{
    const size_t colon = text.find(':');
    OrbitSpec spec;
    spec.what = parse_orbit(text.substr(0, colon), option);
    if (colon == std::string::npos)
        return spec;
    const std::string count = text.substr(colon + 1);
    const bool digits = !count.empty() && count.size() <= 4
                        && std::all_of(count.begin(), count.end(), [](unsigned char c) { return c >= '0' && c <= '9'; });
    const unsigned long n = digits ? std::stoul(count) : 0;
    if (n < 1 || n > 3600)
        throw Error(option, "expected light:N or view:N with N frames 1 .. 3600, got '" + text + "'");
    spec.frames = static_cast<uint32_t>(n);
    return spec;
}

FrameSeries render_frames(RenderInput &input, const RenderSettings &settings, uint32_t n, Orbit orbit,
                          bool keep_images)
{
    FrameSeries f;
    if (!is_trad_method(settings.method) && !input.streamed())
        input.packed(); // normalizing is the volume's cost, once, not frame 0's
    for (uint32_t i = 0; i < n; ++i) {
        RenderSettings s = frame_settings(settings, i, n, orbit);
        s.progress = settings.progress && i == 0;
        const auto start = std::chrono::steady_clock::now();
        RenderResult r = render_volume(input, s);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        // the one-time build of the runs is the classification's cost, not a frame's
        f.build_ms += r.rle_build_seconds * 1e3;
        f.frame_ms.push_back(ms - r.rle_build_seconds * 1e3);
        f.render_ms.push_back(r.seconds * 1e3);
        f.visited += r.rle_stats.visited;
        f.shaded += r.rle_stats.shaded;
        f.samples += r.runs ? r.rle_stats.samples : r.stats.samples;
        if (keep_images)
            f.images.push_back(r.image);
        if (i == 0)
            f.first = std::move(r);
    }
    return f;
}

} // namespace vsh
