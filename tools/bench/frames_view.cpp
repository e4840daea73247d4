// frames_view.cpp - orbit cameras and lights from a volume's up and front directions; render.h's fit in double.
#include "frames_view.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace vsh::bench {
namespace {

constexpr double degree = 3.14159265358979323846 / 180.0;
constexpr double camera_elevation = 20.0, light_elevation = 30.0, fixed_view_azimuth = 25.0, fixed_light_azimuth = 40.0;
constexpr double integer_scale = 16000.0; // |component| <= VSH_RENDER_VEC_MAX

glm::dvec3 vec(const std::array<double, 3> &a) { return {a[0], a[1], a[2]}; }

// Unit direction at azimuth a from `front` towards the side that is screen-right when looking
// from the front, elevation e towards `up`.
glm::dvec3 orbit_direction(const FrameVolume &v, double azimuth, double elevation)
{
    const glm::dvec3 up = glm::normalize(vec(v.up)), front = glm::normalize(vec(v.front));
    const glm::dvec3 side = glm::cross(up, front);
    const double a = azimuth * degree, e = elevation * degree;
    return std::cos(e) * (std::cos(a) * front + std::sin(a) * side) + std::sin(e) * up;
}

std::array<int32_t, 3> to_int(const glm::dvec3 &d)
{
    return {int32_t(std::lround(d.x * integer_scale)), int32_t(std::lround(d.y * integer_scale)),
            int32_t(std::lround(d.z * integer_scale))};
}

} // namespace

FrameCamera orbit_camera(const FrameVolume &v, double azimuth_degrees)
{
    FrameCamera c;
    c.dir = to_int(-orbit_direction(v, azimuth_degrees, camera_elevation));
    c.up = to_int(glm::normalize(vec(v.up)));
    return c;
}

FrameCamera fixed_camera(const FrameVolume &v) { return orbit_camera(v, fixed_view_azimuth); }

std::vector<FrameCamera> view_orbit(const FrameVolume &v)
{
    std::vector<FrameCamera> out;
    for (int k = 0; k < frames_per_orbit; ++k)
        out.push_back(orbit_camera(v, 10.0 * k));
    return out;
}

LightSetup orbit_light(const FrameVolume &v, double azimuth_degrees)
{
    const glm::dvec3 d = orbit_direction(v, azimuth_degrees, light_elevation);
    return make_light({d.x, d.y, d.z}, v.label + " light at azimuth " + std::to_string(azimuth_degrees));
}

LightSetup fixed_light(const FrameVolume &v) { return orbit_light(v, fixed_light_azimuth); }

std::vector<LightSetup> light_orbit(const FrameVolume &v)
{
    std::vector<LightSetup> out;
    for (int k = 0; k < frames_per_orbit; ++k)
        out.push_back(orbit_light(v, 10.0 * k));
    return out;
}

ScreenMap screen_map(const FrameVolume &v, const FrameCamera &c)
{
    const glm::dvec3 dir(c.dir[0], c.dir[1], c.dir[2]), up(c.up[0], c.up[1], c.up[2]);
    const glm::dvec3 f = glm::normalize(dir), r = glm::normalize(glm::cross(dir, up)), u = glm::cross(r, f);
    const std::array<double, 3> s = v.volume.aspect;
    const std::array<uint32_t, 3> n{v.volume.nx, v.volume.ny, v.volume.nz};
    // Screen extent of the box [-1/2, n - 1/2] s per axis.
    double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
    for (int a = 0; a < 3; ++a) {
        const double lo = -0.5 * s[size_t(a)], hi = (n[size_t(a)] - 0.5) * s[size_t(a)];
        xlo += std::min(lo * r[a], hi * r[a]);
        xhi += std::max(lo * r[a], hi * r[a]);
        ylo += std::min(lo * u[a], hi * u[a]);
        yhi += std::max(lo * u[a], hi * u[a]);
    }
    const double lambda = std::max((xhi - xlo) / v.width, (yhi - ylo) / v.height); // world units per pixel
    const double cx = 0.5 * (xlo + xhi), cy = 0.5 * (ylo + yhi);
    const double depth_scale = 1.0 / (lambda * std::max(v.width, v.height));
    ScreenMap m;
    for (int a = 0; a < 3; ++a) {
        m.rows[0][size_t(a)] = r[a] * s[size_t(a)] / lambda;
        m.rows[1][size_t(a)] = u[a] * s[size_t(a)] / lambda;
        m.rows[2][size_t(a)] = f[a] * s[size_t(a)] * depth_scale;
    }
    m.rows[0][3] = 0.5 * v.width - cx / lambda;
    m.rows[1][3] = 0.5 * v.height - cy / lambda;
    m.rows[2][3] = 0.0;
    return m;
}

std::string orbit_description()
{
    return "light orbit: fixed view at azimuth 25, elevation 20 degrees (from the volume's front, about its up axis); "
           "36 lights at azimuth 0..350 step 10, elevation 30.  View orbit: 36 eyes at azimuth 0..350 step 10, "
           "elevation 20; the light fixed at azimuth 40, elevation 30.  Lights snapped to the code grid; VolPack gets "
           "the exact grid direction";
}

} // namespace vsh::bench
