// reference.cpp - the float reference: exact gradients and normals in double with GLM, Lambert shading, rounding.
#include "shading/reference.hpp"

#include <algorithm>
#include <cmath>

namespace vsh {
namespace {

const double pi = std::acos(-1.0);

struct ShadeMaterial {
    double ka, kd;
    glm::dvec3 colour;
};

std::vector<ShadeMaterial> shade_materials(const std::vector<vsh_material> &materials)
{
    std::vector<ShadeMaterial> out;
    for (const auto &m : materials)
        out.push_back({m.ka / double(VSH_UQ15_ONE), m.kd / double(VSH_UQ15_ONE), glm::dvec3(m.r, m.g, m.b)});
    return out;
}

uint32_t shade_rgb(double nl, const ShadeMaterial &m)
{
    const double intensity = std::min(1.0, m.ka + m.kd * nl);
    const glm::dvec3 c = glm::round(intensity * m.colour);
    return vsh_rgba_pack(static_cast<uint32_t>(c.r), static_cast<uint32_t>(c.g), static_cast<uint32_t>(c.b), 255u);
}

// Gradient component along one axis at index i of n samples spaced `stride` apart.
int32_t difference(const int32_t *f, uint32_t i, uint32_t n, size_t stride)
{
    if (n == 1)
        return 0;
    if (i == 0)
        return 2 * (f[stride] - f[0]);
    if (i == n - 1)
        return 2 * (f[0] - f[-static_cast<std::ptrdiff_t>(stride)]);
    return f[stride] - f[-static_cast<std::ptrdiff_t>(stride)];
}

} // namespace

glm::dvec3 code_direction(uint32_t phi, uint32_t theta)
{
    const double p = (phi + 0.5) * pi / 256.0;
    const double t = theta * 2.0 * pi / 256.0;
    return {std::sin(p) * std::cos(t), std::sin(p) * std::sin(t), std::cos(p)};
}

double apply_sides(double nl, vsh_sides sides)
{
    nl = sides == VSH_TWO_SIDED ? std::fabs(nl) : std::max(0.0, nl);
    return std::min(1.0, nl);
}

Reference compute_reference(const Scene &scene, const glm::dvec3 &light, vsh_sides sides)
{
    const Volume &v = scene.volume;
    const std::vector<int32_t> f = v.values();
    const auto materials = shade_materials(scene.materials);
    const size_t n = v.voxels();
    const glm::dvec3 weight = glm::dvec3(scene.weights[0], scene.weights[1], scene.weights[2]) / double(VSH_WEIGHT_ONE);
    const size_t sy = v.nx, sz = static_cast<size_t>(v.nx) * v.ny;

    Reference r;
    r.exact.nl.assign(n, 0.0);
    r.exact.rgb.assign(n, 0);
    r.nonzero.assign(n, 0);
    r.material.assign(n, 0);
    for (uint32_t z = 0; z < v.nz; ++z)
        for (uint32_t y = 0; y < v.ny; ++y)
            for (uint32_t x = 0; x < v.nx; ++x) {
                const size_t i = v.index(x, y, z);
                const int32_t *p = &f[i];
                const glm::dvec3 g = weight * glm::dvec3(difference(p, x, v.nx, 1), difference(p, y, v.ny, sy),
                                                         difference(p, z, v.nz, sz));
                double nl = 0.0;
                if (g != glm::dvec3(0.0)) {
                    r.nonzero[i] = 1;
                    ++r.nonzero_count;
                    nl = apply_sides(glm::dot(-glm::normalize(g), light), sides); // the normal is -grad f
                }
                const uint8_t m = scene.material_of(f[i]);
                r.material[i] = m;
                r.exact.nl[i] = nl;
                r.exact.rgb[i] = shade_rgb(nl, materials[m]);
            }
    return r;
}

FloatShading compute_floor(const Scene &scene, const Reference &reference, const std::vector<uint32_t> &packed,
                           const glm::dvec3 &light, vsh_sides sides)
{
    const auto materials = shade_materials(scene.materials);
    const size_t n = packed.size();
    FloatShading s;
    s.nl.assign(n, 0.0);
    s.rgb.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
        const uint32_t w = packed[i];
        double nl = 0.0;
        if (vsh_voxel_magnitude(w) != 0)
            nl = apply_sides(glm::dot(code_direction(vsh_voxel_phi(w), vsh_voxel_theta(w)), light), sides);
        s.nl[i] = nl;
        s.rgb[i] = shade_rgb(nl, materials[reference.material[i]]);
    }
    return s;
}

} // namespace vsh
