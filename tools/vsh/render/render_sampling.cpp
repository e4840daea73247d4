// render_sampling.cpp - the gradient filter's and the supersampling's parsers, the resampling of the values, and the scene that follows it.
#include "render/render_sampling.hpp"

#include <algorithm>
#include <cmath>

#include "base/error.hpp"
#include "base/parse.hpp"
#include "base/vsh_api.hpp"

namespace vsh {

vsh_gradient_filter parse_gradient_filter(const std::string &text, const std::string &subject)
{
    if (text == "central")
        return VSH_GRADIENT_CENTRAL;
    if (text == "sobel")
        return VSH_GRADIENT_SOBEL;
    throw Error(subject, "expected central or sobel, got '" + text + "'");
}

const char *gradient_filter_name(vsh_gradient_filter filter)
{
    return filter == VSH_GRADIENT_SOBEL ? "sobel" : "central";
}

uint32_t parse_supersample(const std::string &text, const std::string &subject)
{
    if (text.size() == 1 && text[0] >= '1' && text[0] <= char('0' + max_supersample))
        return uint32_t(text[0] - '0');
    throw Error(subject, "expected a whole factor 1 .. " + std::to_string(max_supersample) + ", got '" + text + "'");
}

int principal_axis(const std::array<double, 3> &dir, const std::array<double, 3> &spacing)
{
    // Ask the renderer itself, with the integers vsh render passes it (render_run.cpp): its
    // rounding and its tie rule decide, so the axis resampled is the axis it slices along.
    const double m = std::max({std::fabs(dir[0]), std::fabs(dir[1]), std::fabs(dir[2])});
    if (!(m > 0.0))
        throw Error("--view", "the zero vector has no direction");
    vsh_render_params params{};
    params.nx = params.ny = params.nz = 2;
    const std::array<uint16_t, 3> sp = render_spacing(spacing, "spacing");
    size_t least = 0;
    for (size_t a = 0; a < 3; ++a) {
        params.spacing[a] = sp[a];
        params.dir[a] = static_cast<int32_t>(std::lround(dir[a] / m * VSH_RENDER_VEC_MAX));
        if (std::fabs(dir[a]) < std::fabs(dir[least]))
            least = a;
    }
    params.up[least] = 1; // any up that is not parallel to the direction
    params.width = params.height = 16;
    params.ert_threshold = VSH_RENDER_ERT_DEFAULT;
    vsh_render_view view;
    check(vsh_render_view_init(&view, &params), "vsh_render_view_init", "the supersampling axis");
    return static_cast<int>(view.axis);
}

Volume supersample_volume(const Volume &v, int axis, uint32_t factor, uint32_t max_axis)
{
    std::array<uint32_t, 3> n{v.nx, v.ny, v.nz};
    const uint32_t along = n[size_t(axis)];
    const uint64_t longer = uint64_t(factor) * (along - 1) + 1;
    if (longer > max_axis)
        throw Error(v.name, "supersampled " + std::to_string(factor) + "x along " + "xyz"[axis] + " it would have "
                                + std::to_string(longer) + " samples there, above the renderer's " + std::to_string(max_axis));
    std::array<uint32_t, 3> m = n;
    m[size_t(axis)] = uint32_t(longer);
    // The finer volume is held whole like any input: the same voxel limit (--max-voxels).
    check_voxel_count(v.name + " supersampled " + std::to_string(factor) + "x", m[0], m[1], m[2], scalar_bytes(v.type));
    std::array<double, 3> spacing = v.aspect;
    spacing[size_t(axis)] /= factor;
    Volume out(v.name, m[0], m[1], m[2], v.type, spacing);
    out.patient_axes = v.patient_axes;
    out.units = v.units;
    const size_t stride_in = axis == 0 ? 1 : axis == 1 ? size_t(v.nx) : size_t(v.nx) * v.ny;
    for (uint32_t z = 0; z < m[2]; ++z)
        for (uint32_t y = 0; y < m[1]; ++y)
            for (uint32_t x = 0; x < m[0]; ++x) {
                std::array<uint32_t, 3> p{x, y, z};
                const uint32_t k = p[size_t(axis)] / factor, r = p[size_t(axis)] % factor;
                p[size_t(axis)] = k;
                const size_t i = v.index(p[0], p[1], p[2]);
                const size_t o = (size_t(z) * m[1] + y) * m[0] + x;
                if (r == 0) {
                    out.set(o, v.get(i));
                    continue;
                }
                // a + (b - a) r / factor, rounded half up: floor((factor a + (b - a) r) * 2 + factor) / (2 factor)
                const int64_t a = v.get(i), b = v.get(i + stride_in);
                const int64_t num = 2 * (int64_t(factor) * a + (b - a) * int64_t(r)) + int64_t(factor);
                const int64_t den = 2 * int64_t(factor);
                const int64_t q = num >= 0 ? num / den : -((den - 1 - num) / den);
                out.set(o, int32_t(q));
            }
    return out;
}

void supersample_scene(RenderScene &scene, int axis, uint32_t factor, const std::array<double, 3> &new_spacing,
                       const std::string &subject)
{
    const uint32_t w = uint32_t(scene.weights[size_t(axis)]) * factor;
    if (w > VSH_WEIGHT_MAX)
        throw Error(subject, "the gradient weight along " + std::string(1, "xyz"[axis]) + " would be "
                                 + std::to_string(w) + "/256, above the library's 16: the spacing ratio is too large to "
                                   "supersample");
    scene.weights[size_t(axis)] = uint16_t(w);
    scene.spacing = render_spacing(new_spacing, subject);
    auto shorter = [factor](uint8_t &alpha) {
        if (alpha == 0 || alpha == 255)
            return;
        const double a = 1.0 - std::pow(1.0 - alpha / 255.0, 1.0 / factor);
        alpha = uint8_t(std::clamp(std::lround(a * 255.0), 1L, 255L));
    };
    for (RenderMaterial &m : scene.materials)
        shorter(m.a);
    for (uint8_t &a : scene.gradient_table) // a piecewise gradient ramp's table: each final alpha
        shorter(a);
}

} // namespace vsh
