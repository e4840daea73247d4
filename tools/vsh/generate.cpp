// generate.cpp - the built-in test volumes, computed in double and rounded to their scalar type.
#include "generate.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace vsh {
namespace {

double smoothstep(double e0, double e1, double x)
{
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// Approximate signed distance to an axis-aligned ellipsoid (first order: (rho - 1) / |grad rho|).
double ellipsoid_distance(const glm::dvec3 &p, const glm::dvec3 &semi)
{
    const glm::dvec3 q = p / semi;
    const double rho = glm::length(q);
    if (rho < 1e-9)
        return -std::min({semi.x, semi.y, semi.z});
    const glm::dvec3 grad = q / semi / rho;
    return (rho - 1.0) / glm::length(grad);
}

// 1 well inside, 0 well outside, smooth across the surface.
double inside(double distance, double half_width) { return 1.0 - smoothstep(-half_width, half_width, distance); }

} // namespace

Volume make_sphere()
{
    const uint32_t n = 128;
    const double radius = 44.0, width = 24.0, centre = 63.5;
    Volume v("sphere", n, n, n, VSH_SCALAR_U8, {1.0, 1.0, 1.0});
    for (uint32_t z = 0; z < n; ++z)
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x) {
                const double r = glm::length(glm::dvec3(x, y, z) - glm::dvec3(centre));
                const double t = std::clamp((radius - r) / width + 0.5, 0.0, 1.0);
                v.set(v.index(x, y, z), static_cast<int32_t>(std::lround(255.0 * t)));
            }
    return v;
}

Volume make_phantom()
{
    const uint32_t nx = 256, ny = 256, nz = 113;
    Volume v("phantom", nx, ny, nz, VSH_SCALAR_S16, {1.0, 1.0, 2.0});
    const glm::dvec3 spacing(1.0, 1.0, 2.0);
    const glm::dvec3 centre(127.5, 127.5, 56.0);

    // In spacing units (x and y voxels); the face looks towards -y.
    const glm::dvec3 skin(90.0, 108.0, 100.0);
    const glm::dvec3 skull_out(84.0, 102.0, 94.0);
    const glm::dvec3 skull_in(77.0, 95.0, 87.0);
    const glm::dvec3 eye_centre[2] = {{-32.0, -86.0, 0.0}, {32.0, -86.0, 0.0}};
    const double eye_radius = 12.0;
    const double half_width = 1.5;

    const double soft = 900.0, bone = 1800.0, brain = 1040.0, eye = 1010.0;

    for (uint32_t z = 0; z < nz; ++z)
        for (uint32_t y = 0; y < ny; ++y)
            for (uint32_t x = 0; x < nx; ++x) {
                const glm::dvec3 p = (glm::dvec3(x, y, z) - centre) * spacing;
                double value = 0.0;
                value = glm::mix(value, soft, inside(ellipsoid_distance(p, skin), half_width));
                value = glm::mix(value, bone, inside(ellipsoid_distance(p, skull_out), half_width));
                value = glm::mix(value, brain, inside(ellipsoid_distance(p, skull_in), half_width));
                for (const auto &c : eye_centre)
                    value = glm::mix(value, eye, inside(glm::length(p - c) - eye_radius, half_width));
                v.set(v.index(x, y, z), static_cast<int32_t>(std::lround(value)));
            }
    return v;
}

} // namespace vsh
