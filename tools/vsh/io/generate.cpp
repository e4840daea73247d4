// generate.cpp - the built-in test volumes (sphere, phantom, hard cases), computed in double and rounded to their type.
#include "io/generate.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "base/error.hpp"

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

const double degree = std::acos(-1.0) / 180.0;
constexpr uint32_t hard_n = 64;

// A plate: the points within half_thickness of the plane through `centre` with unit `normal`,
// 255 inside and 0 outside with smoothstep faces; the largest plate value wins where two meet.
struct Plate {
    glm::dvec3 centre, normal;
    double half_thickness;
};

Volume plates(const std::string &name, const std::vector<Plate> &list)
{
    Volume v(name, hard_n, hard_n, hard_n, VSH_SCALAR_U8, {1.0, 1.0, 1.0});
    for (uint32_t z = 0; z < hard_n; ++z)
        for (uint32_t y = 0; y < hard_n; ++y)
            for (uint32_t x = 0; x < hard_n; ++x) {
                double value = 0.0;
                for (const Plate &p : list) {
                    const double d = std::fabs(glm::dot(glm::dvec3(x, y, z) - p.centre, p.normal)) - p.half_thickness;
                    value = std::max(value, 255.0 * inside(d, 1.5));
                }
                v.set(v.index(x, y, z), static_cast<int32_t>(std::lround(value)));
            }
    return v;
}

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

Volume make_flat()
{
    Volume v("flat", hard_n, hard_n, hard_n, VSH_SCALAR_U8, {1.0, 1.0, 1.0});
    for (size_t i = 0; i < v.voxels(); ++i)
        v.set(i, 200);
    return v;
}

Volume make_planes_pole()
{
    const double tilt = 0.5 * degree;
    return plates("planes_pole", {{{31.5, 31.5, 18.0}, {0.0, 0.0, 1.0}, 5.0},
                                  {{31.5, 31.5, 44.0}, {std::sin(tilt) * std::cos(1.0), std::sin(tilt) * std::sin(1.0), std::cos(tilt)}, 5.0}});
}

Volume make_planes_seam()
{
    std::vector<Plate> list;
    const double turn[3] = {-1.4 * degree, 0.0, 1.4 * degree};
    const double at[3] = {13.0, 31.5, 50.0};
    for (int i = 0; i < 3; ++i)
        list.push_back({{at[i], 31.5, 31.5}, {std::cos(turn[i]), std::sin(turn[i]), 0.0}, 3.5});
    return plates("planes_seam", list);
}

Volume make_noise()
{
    Volume v("noise", hard_n, hard_n, hard_n, VSH_SCALAR_U8, {1.0, 1.0, 1.0});
    uint32_t state = 0x2545F491u;
    for (size_t i = 0; i < v.voxels(); ++i) {
        state ^= state << 13;
        state ^= state >> 17;
        state ^= state << 5;
        v.set(i, static_cast<int32_t>(state >> 24));
    }
    return v;
}

Volume make_checkerboard()
{
    Volume v("checkerboard", hard_n, hard_n, hard_n, VSH_SCALAR_U8, {1.0, 1.0, 1.0});
    for (uint32_t z = 0; z < hard_n; ++z)
        for (uint32_t y = 0; y < hard_n; ++y)
            for (uint32_t x = 0; x < hard_n; ++x)
                v.set(v.index(x, y, z), ((x / 8 + y / 8 + z / 8) & 1u) ? 255 : 0);
    return v;
}

const std::vector<std::string> &builtin_names()
{
    static const std::vector<std::string> names = {"sphere", "phantom", "flat", "planes_pole", "planes_seam", "noise",
                                                   "checkerboard"};
    return names;
}

Volume make_builtin(const std::string &name, const std::string &subject)
{
    if (name == "sphere") return make_sphere();
    if (name == "phantom") return make_phantom();
    if (name == "flat") return make_flat();
    if (name == "planes_pole") return make_planes_pole();
    if (name == "planes_seam") return make_planes_seam();
    if (name == "noise") return make_noise();
    if (name == "checkerboard") return make_checkerboard();
    std::string known;
    for (const std::string &n : builtin_names())
        known += (known.empty() ? "" : ", ") + n;
    throw Error(subject, "unknown volume '" + name + "' (known: " + known + ")");
}

} // namespace vsh
