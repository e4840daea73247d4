// tradeoff_render.cpp - shaded words through vsh_render with a copying span function: every configuration composited the same way.
#include "tradeoff/tradeoff_render.hpp"

#include <cmath>
#include <cstring>

#include "base/vsh_api.hpp"

namespace vsh {
namespace {

// The words are shaded already: the span "shader" copies them.
vsh_status copy_span(const void *, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    std::memcpy(rgba, voxels, n * sizeof(uint32_t));
    return VSH_OK;
}

} // namespace

std::vector<uint8_t> render_shaded(const Volume &volume, const std::vector<uint32_t> &rgba, uint32_t size)
{
    vsh_render_params p{};
    p.nx = volume.nx;
    p.ny = volume.ny;
    p.nz = volume.nz;
    for (int a = 0; a < 3; ++a)
        p.spacing[a] = static_cast<uint8_t>(std::lround(volume.aspect[size_t(a)]));
    // the oblique view of render_run.cpp: (0.55, 1, 0.4), up -z
    p.dir[0] = 5500;
    p.dir[1] = 10000;
    p.dir[2] = 4000;
    p.up[2] = -1;
    p.width = p.height = size;
    p.ert_threshold = VSH_RENDER_ERT_DEFAULT;
    vsh_render_view view{};
    check(vsh_render_view_init(&view, &p), "vsh_render_view_init", volume.name);
    size_t ws = 0, ib = 0;
    check(vsh_render_workspace_size(&view, &ws), "vsh_render_workspace_size", volume.name);
    check(vsh_render_image_size(&view, &ib), "vsh_render_image_size", volume.name);
    std::vector<uint32_t> workspace((ws + 3) / 4);
    std::vector<uint8_t> image(ib);
    vsh_render_source src{};
    src.voxels = rgba.data();
    src.nx = volume.nx;
    src.ny = volume.ny;
    src.nz = volume.nz;
    src.span = copy_span;
    check(vsh_render(&view, vsh_render_shade_voxels, &src, workspace.data(), workspace.size() * 4, image.data(),
                     image.size(), nullptr),
          "vsh_render", volume.name);
    return image;
}

} // namespace vsh
