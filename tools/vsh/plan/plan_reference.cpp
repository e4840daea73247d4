// plan_reference.cpp - plan.h's shading in double from exact gradients and from the codes, and the bound checks.
#include "plan/plan_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/error.hpp"
#include "shading/reference.hpp"

namespace vsh {
namespace {

constexpr double one = VSH_UQ15_ONE;

struct Mat {
    double ka, kd, ks;
    int shininess;
    glm::dvec3 colour;
    uint32_t a, mag_lo, mag_hi;
};

struct Light {
    glm::dvec3 e;            // intensity x colour per channel
    glm::dvec3 l;            // grid direction of its codes
    glm::dvec3 h_exact;      // normalize(l + v)
    glm::dvec3 h_code;       // grid direction of the plan's half-vector codes
};

// Twice the gradient along one axis (normalize.h): central, one-sided times 2 at the borders.
int32_t doubled_difference(const int32_t *f, uint32_t i, uint32_t n, size_t stride)
{
    if (n == 1)
        return 0;
    const std::ptrdiff_t s = std::ptrdiff_t(stride);
    if (i == 0)
        return 2 * (f[s] - f[0]);
    if (i == n - 1)
        return 2 * (f[0] - f[-s]);
    return f[s] - f[-s];
}

uint32_t ramp_alpha(const Mat &m, uint32_t mag)
{
    if (m.mag_hi == 0 || mag >= m.mag_hi)
        return m.a;
    if (mag <= m.mag_lo)
        return 0;
    return uint32_t(std::floor(double(m.a) * double(mag - m.mag_lo) / double(m.mag_hi - m.mag_lo) + 0.5));
}

// The channels of one voxel: normal n (unit, or has_normal false for a zero gradient).
glm::dvec3 shade(const Mat &m, double ambient, const std::vector<Light> &lights, bool diffuse, bool specular,
                 vsh_sides sides, bool has_normal, const glm::dvec3 &n, bool exact)
{
    glm::dvec3 ch = m.ka * ambient * m.colour;
    for (const Light &l : lights) {
        const double nl = has_normal ? apply_sides(glm::dot(n, l.l), sides) : 0.0;
        if (diffuse)
            ch += l.e * (m.kd * nl) * m.colour;
        if (specular && m.ks > 0.0) {
            const double nh = has_normal ? apply_sides(glm::dot(n, exact ? l.h_exact : l.h_code), sides) : 0.0;
            ch += l.e * (m.ks * 255.0 * std::pow(nh, m.shininess));
        }
    }
    return ch;
}

uint32_t rounded(double c) { return uint32_t(std::min(255.0, std::floor(c + 0.5))); }

} // namespace

PlanErrors compare_with_reference(const SceneFile &s, const PlanVolume &pv, const vsh_plan &plan,
                                  const std::vector<uint32_t> &rgba)
{
    const Volume &vol = pv.volume;
    const size_t n = vol.voxels();
    if (rgba.size() != n || pv.packed.size() != n)
        throw Error(s.name, "internal: the plan's output does not cover the volume");
    PlanErrors e;
    e.voxels = n;
    const bool diffuse = plan.effects & VSH_EFFECT_DIFFUSE, specular = plan.effects & VSH_EFFECT_SPECULAR;
    const bool opacity = plan.effects & VSH_EFFECT_OPACITY, lanes = plan.family == VSH_PLAN_LANES;
    const double ambient = s.ambient / one;

    std::vector<Mat> mats;
    std::vector<uint32_t> bound;
    for (const vsh_scene_material &m : s.materials)
        mats.push_back({m.ka / one, m.kd / one, m.ks / one, m.shininess, glm::dvec3(m.r, m.g, m.b), m.a, m.mag_lo, m.mag_hi});

    // The lights the plan shades (non-zero intensity and colour), in its order.
    vsh_light eye_codes;
    check(vsh_light_from_vector(-s.view[0], -s.view[1], -s.view[2], &eye_codes), "vsh_light_from_vector", "the view");
    const glm::dvec3 v = code_direction(eye_codes.phi, eye_codes.theta);
    std::vector<Light> lights;
    for (const vsh_scene_light &l : s.lights) {
        if (l.intensity == 0 || (l.colour[0] | l.colour[1] | l.colour[2]) == 0)
            continue;
        const size_t k = lights.size();
        vsh_light codes;
        check(vsh_light_from_vector(l.dir[0], l.dir[1], l.dir[2], &codes), "vsh_light_from_vector", s.name);
        if (k >= plan.n_lights || codes.phi != plan.light_phi[k] || codes.theta != plan.light_theta[k])
            e.failures.push_back("light " + std::to_string(k) + ": the plan's codes are not the light's snapped codes");
        Light x;
        x.e = glm::dvec3(l.colour[0], l.colour[1], l.colour[2]) * (l.intensity / one) / one;
        x.l = code_direction(codes.phi, codes.theta);
        x.h_exact = glm::normalize(x.l + v);
        x.h_code = k < VSH_PLAN_MAX_LIGHTS ? code_direction(plan.half_phi[k], plan.half_theta[k]) : x.l;
        lights.push_back(x);
    }
    if (lights.size() != plan.n_lights)
        e.failures.push_back("the plan shades " + std::to_string(plan.n_lights) + " lights, the scene lights "
                             + std::to_string(lights.size()));
    // B per material (plan_reference.hpp).
    for (const Mat &m : mats) {
        double b = 1.0;
        for (size_t l = 0; l < lights.size(); ++l) {
            if (diffuse)
                b += 255.0 * (std::ldexp(1.0, -(VSH_OPT_NL_BITS + 1)) + 1.0002 * std::ldexp(1.0, -14)) + (lanes ? 0.125 : 0.0);
            if (specular && m.ks > 0.0)
                b += 255.0 * m.shininess * (std::ldexp(1.0, -(VSH_OPT_SPEC_BITS + 1)) + 1.0002 * std::ldexp(1.0, -14))
                   + 0.125;
        }
        if (lanes)
            b += 0.125;
        bound.push_back(uint32_t(std::floor(b)));
    }

    const std::vector<int32_t> f = vol.values();
    const glm::dvec3 weight = glm::dvec3(s.weights[0], s.weights[1], s.weights[2]) / double(VSH_WEIGHT_ONE);
    const size_t sy = vol.nx, sz = size_t(vol.nx) * vol.ny;
    double sum_plan = 0.0, sum_floor = 0.0, sum_bound = 0.0;
    std::string first_over, first_alpha, first_material;
    for (uint32_t z = 0; z < vol.nz; ++z)
        for (uint32_t y = 0; y < vol.ny; ++y)
            for (uint32_t x = 0; x < vol.nx; ++x) {
                const size_t i = vol.index(x, y, z);
                const uint32_t w = pv.packed[i], out = rgba[i];
                const uint32_t mi = s.material_of(f[i]);
                const Mat &m = mats[mi];
                if (vsh_voxel_material(w) != mi) {
                    if (e.material_mismatches++ == 0)
                        first_material = "voxel " + std::to_string(i) + ": material field "
                                       + std::to_string(vsh_voxel_material(w)) + ", the ranges give " + std::to_string(mi);
                }
                const uint32_t mag = vsh_voxel_magnitude(w);
                const uint32_t alpha = opacity ? ramp_alpha(m, mag) : m.a;
                if ((out >> 24) != alpha && e.alpha_mismatches++ == 0)
                    first_alpha = "voxel " + std::to_string(i) + ": alpha " + std::to_string(out >> 24) + ", expected "
                                + std::to_string(alpha);
                const int32_t *p = &f[i];
                const glm::dvec3 g = weight * glm::dvec3(doubled_difference(p, x, vol.nx, 1),
                                                         doubled_difference(p, y, vol.ny, sy),
                                                         doubled_difference(p, z, vol.nz, sz));
                const bool nonzero = g != glm::dvec3(0.0);
                glm::dvec3 exact(0.0), code(0.0);
                const uint32_t b = opacity && alpha == 0 ? 0u : bound[mi];
                if (!(opacity && alpha == 0)) {
                    exact = shade(m, ambient, lights, diffuse, specular, s.sides, nonzero,
                                  nonzero ? -glm::normalize(g) : glm::dvec3(0.0), true);
                    code = shade(m, ambient, lights, diffuse, specular, s.sides, mag != 0,
                                 code_direction(vsh_voxel_phi(w), vsh_voxel_theta(w)), false);
                }
                const bool visible = nonzero && alpha > 0;
                e.max_bound = std::max(e.max_bound, b);
                for (int c = 0; c < 3; ++c) {
                    const uint32_t got = (out >> (8 * c)) & 0xFFu;
                    const uint32_t want_code = rounded(code[c]), want_exact = rounded(exact[c]);
                    const uint32_t d = got > want_code ? got - want_code : want_code - got;
                    e.max_code_error = std::max(e.max_code_error, d);
                    if (d > b && e.over_bound++ == 0) {
                        char buf[160];
                        std::snprintf(buf, sizeof buf, "voxel %zu (word %08x) channel %d: plan %u, code oracle %.3f, bound %u",
                                      i, w, c, got, code[c], b);
                        first_over = buf;
                    }
                    if (visible) {
                        const double dp = double(got) - double(want_exact), df = double(want_code) - double(want_exact);
                        sum_plan += dp * dp;
                        sum_floor += df * df;
                    }
                }
                if (visible) {
                    ++e.visible;
                    sum_bound += double(b) * double(b);
                }
            }
    const double samples = 3.0 * double(std::max<size_t>(e.visible, 1));
    e.rmse = std::sqrt(sum_plan / samples);
    e.floor_rmse = std::sqrt(sum_floor / samples);
    e.bound_rms = std::sqrt(sum_bound / double(std::max<size_t>(e.visible, 1)));
    e.rmse_bound = e.floor_rmse + e.bound_rms;
    if (e.material_mismatches)
        e.failures.push_back(std::to_string(e.material_mismatches) + " voxels' material differs from the scene's ranges; "
                             "the first: " + first_material);
    if (e.alpha_mismatches)
        e.failures.push_back(std::to_string(e.alpha_mismatches) + " voxels' alpha differs from the reference's; the first: "
                             + first_alpha);
    if (e.over_bound)
        e.failures.push_back(std::to_string(e.over_bound) + " channels beyond the derived bound of the code oracle; the "
                             "first: " + first_over);
    if (!(e.rmse <= e.rmse_bound))
        e.failures.push_back("RMSE " + std::to_string(e.rmse) + " above its bound " + std::to_string(e.rmse_bound)
                             + " (floor " + std::to_string(e.floor_rmse) + " + RMS bound " + std::to_string(e.bound_rms) + ")");
    if (e.visible == 0)
        e.failures.push_back("no visible voxel to compare (every voxel flat or transparent)");
    return e;
}

} // namespace vsh
