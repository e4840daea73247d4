/* render_slice.c - the renderer's slice callback for packed voxels: gather one slice, shade it (render.h).
 *
 * Slice k along axis a is written i fastest, then j (render.h's order).  In
 * the x-fastest volume a z slice is one contiguous run, a y slice nz rows of
 * nx contiguous words, and an x slice has stride nx along y: its words are
 * gathered 64 at a time into a buffer on the stack (256 bytes) and shaded
 * from there, so nothing but the caller's rgba slice is written.
 */
#include "volshade/render.h"
#include "internal.h"

#define GATHER_WORDS 64u

static vsh_status shade_span(const vsh_render_source *src, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    if (src->span != NULL)
        return src->span(src->span_ctx, voxels, rgba, n);
    return vsh_shade(src->shader, voxels, rgba, n);
}

vsh_status vsh_render_shade_voxels(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba)
{
    const vsh_render_source *src = (const vsh_render_source *)ctx;
    size_t plane, y, z;
    vsh_status s = VSH_OK;
    if (src == NULL || rgba == NULL || src->voxels == NULL || (src->shader == NULL && src->span == NULL))
        return VSH_ERR_NULL;
    if (src->nx == 0u || src->ny == 0u || src->nz == 0u)
        return VSH_ERR_RANGE;
    plane = (size_t)src->nx * src->ny;
    switch (axis) {
    case VSH_AXIS_Z:
        if (k >= src->nz)
            return VSH_ERR_RANGE;
        return shade_span(src, src->voxels + (size_t)k * plane, rgba, plane);
    case VSH_AXIS_Y:
        if (k >= src->ny)
            return VSH_ERR_RANGE;
        for (z = 0; z < src->nz && s == VSH_OK; ++z)
            s = shade_span(src, src->voxels + z * plane + (size_t)k * src->nx, rgba + z * src->nx, src->nx);
        return s;
    case VSH_AXIS_X:
        if (k >= src->nx)
            return VSH_ERR_RANGE;
        for (z = 0; z < src->nz && s == VSH_OK; ++z) {
            const uint32_t *column = src->voxels + z * plane + k;
            for (y = 0; y < src->ny && s == VSH_OK;) {
                uint32_t buf[GATHER_WORDS];
                size_t n = src->ny - y, m;
                if (n > GATHER_WORDS)
                    n = GATHER_WORDS;
                for (m = 0; m < n; ++m)
                    buf[m] = VSH_LD(&column[(y + m) * src->nx]);
                s = shade_span(src, buf, rgba + z * src->ny + y, n);
                y += n;
            }
        }
        return s;
    }
    return VSH_ERR_RANGE;
}
