// view_state.cpp - the viewer's state and its changes: light and eye turned by drags, zoom, method cycle (view_state.hpp).
#include "view/view_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/glm.hpp>

namespace vsh {
namespace {

glm::dvec3 vec(const std::array<double, 3> &a) { return {a[0], a[1], a[2]}; }

// v turned by `angle` radians about the unit axis a (Rodrigues).
glm::dvec3 turned(const glm::dvec3 &v, const glm::dvec3 &a, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(a, v) * s + a * glm::dot(a, v) * (1.0 - c);
}

// The screen's axes of a view: up (orthogonal to the direction) and right, both unit.
struct ScreenAxes {
    glm::dvec3 dir, up, right;
};
ScreenAxes screen_axes(const ViewSpec &view)
{
    ScreenAxes a;
    a.dir = glm::normalize(vec(view.dir));
    a.right = glm::normalize(glm::cross(a.dir, vec(view.up)));
    a.up = glm::cross(a.right, a.dir);
    return a;
}

// Half a turn per window width (the smaller side).
double drag_angle(const ViewState &state, int pixels)
{
    return M_PI * double(pixels) / double(std::max<uint32_t>(1, std::min(state.width, state.height)));
}

// v turned by a drag: dx about the screen's up axis, then dy about its right axis.
glm::dvec3 dragged(const glm::dvec3 &v, const ScreenAxes &axes, double ax, double ay)
{
    return turned(turned(v, axes.up, ax), axes.right, ay);
}

} // namespace

std::string vector_text(double x, double y, double z)
{
    char text[96];
    std::snprintf(text, sizeof text, "%.17g,%.17g,%.17g", x, y, z);
    return text;
}

ViewState initial_view_state(const RenderSettings &s, const std::string &light_text)
{
    ViewState state;
    state.method = s.method;
    state.light = light_text;
    state.view = vector_text(s.view.dir[0], s.view.dir[1], s.view.dir[2]);
    state.up = vector_text(s.view.up[0], s.view.up[1], s.view.up[2]);
    state.width = s.width;
    state.height = s.height;
    return state;
}

uint32_t zoomed(uint32_t side, int zoom_steps)
{
    const double z = double(side) * std::pow(1.1, zoom_steps);
    return static_cast<uint32_t>(std::clamp(std::lround(z), 16L, long(VSH_RENDER_DIM_MAX)));
}

RenderSettings frame_settings_of(const ViewState &state, const RenderSettings &base, const std::string &preset)
{
    RenderSettings s = base;
    s.method = state.method;
    s.view = parse_view(state.view, state.up, preset);
    s.light = resolve_light(state.light, s.view);
    s.width = zoomed(state.width, state.zoom_steps);
    s.height = zoomed(state.height, state.zoom_steps);
    return s;
}

void drag_light(ViewState &state, const RenderSettings &current, int dx, int dy)
{
    const ScreenAxes axes = screen_axes(current.view);
    const glm::dvec3 l = dragged(current.light.requested, axes, drag_angle(state, dx), drag_angle(state, dy));
    state.light = vector_text(l.x, l.y, l.z);
}

void rotate_view(ViewState &state, const RenderSettings &current, int dx, int dy)
{
    if (state.light == "auto") // resolved against the eye: keep it where it is in the volume
        state.light = vector_text(current.light.requested.x, current.light.requested.y, current.light.requested.z);
    const ScreenAxes axes = screen_axes(current.view);
    // dragging right turns the volume right: the eye goes the other way round
    const double ax = -drag_angle(state, dx), ay = -drag_angle(state, dy);
    const glm::dvec3 d = dragged(axes.dir, axes, ax, ay), u = dragged(axes.up, axes, ax, ay);
    state.view = vector_text(d.x, d.y, d.z);
    state.up = vector_text(u.x, u.y, u.z);
}

RenderMethod next_method(RenderMethod method)
{
    switch (method) {
    case RenderMethod::quarter: return RenderMethod::lut;
    case RenderMethod::lut: return RenderMethod::trad;
    default: return RenderMethod::quarter;
    }
}

} // namespace vsh
