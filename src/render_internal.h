/* render_internal.h - the renderer's workspace layout and view check, shared by src/render*.c. */
#ifndef VSH_RENDER_INTERNAL_H
#define VSH_RENDER_INTERNAL_H

#include "volshade/render.h"
#include "internal.h"

/* An intermediate pixel: R, G, B (Q8) and A (Q16), uint16 each. */
#define VSHI_INTER_CHANNELS 4u
#define VSHI_INTER_PIXEL_BYTES 8u

/* Bytes of an intermediate image of w x h pixels, then of a slice buffer of
 * ni x (nj + 2) words (a zero row above and below the slice), and their sum;
 * 0 when the sum does not fit size_t.  The slice starts at the intermediate
 * image's byte count, a multiple of 8, so it stays 4-byte aligned. */
static inline size_t vshi_render_bytes(uint32_t w, uint32_t h, uint32_t ni, uint32_t nj, size_t *inter_bytes)
{
    size_t inter, slice;
    if ((size_t)h > SIZE_MAX / VSHI_INTER_PIXEL_BYTES / w)
        return 0;
    inter = (size_t)w * h * VSHI_INTER_PIXEL_BYTES;
    if ((size_t)nj + 2u > SIZE_MAX / sizeof(uint32_t) / ni)
        return 0;
    slice = (size_t)ni * ((size_t)nj + 2u) * sizeof(uint32_t);
    if (inter > SIZE_MAX - slice)
        return 0;
    if (inter_bytes != NULL)
        *inter_bytes = inter;
    return inter + slice;
}

/* The checks every entry point makes on a view: what vsh_render_view_init
 * guarantees, so a view that was not made by it cannot index outside the
 * workspace. */
static inline int vshi_render_view_ok(const vsh_render_view *v)
{
    uint32_t ni, nj;
    if (v->axis > VSH_AXIS_Z || v->nx == 0u || v->ny == 0u || v->nz == 0u || v->nx > VSH_RENDER_DIM_MAX
        || v->ny > VSH_RENDER_DIM_MAX || v->nz > VSH_RENDER_DIM_MAX)
        return 0;
    ni = v->axis == VSH_AXIS_X ? v->ny : v->nx;
    nj = v->axis == VSH_AXIS_Z ? v->ny : v->nz;
    if (v->ni != ni || v->nj != nj || v->nk != (v->axis == VSH_AXIS_X ? v->nx : v->axis == VSH_AXIS_Y ? v->ny : v->nz))
        return 0;
    if (v->k_step != 1 && v->k_step != -1)
        return 0;
    if (v->k_first != (v->k_step == 1 ? 0u : v->nk - 1u))
        return 0;
    if (v->shear_i < -65536 || v->shear_i > 65536 || v->shear_j < -65536 || v->shear_j > 65536)
        return 0;
    if (v->trans_i < 0 || v->trans_j < 0 || v->trans_i > 65536 * (int32_t)(v->nk - 1u)
        || v->trans_j > 65536 * (int32_t)(v->nk - 1u))
        return 0;
    if (v->inter_w < v->ni + 1u || v->inter_w > v->ni + v->nk || v->inter_h < v->nj + 1u
        || v->inter_h > v->nj + v->nk)
        return 0;
    if (v->width == 0u || v->height == 0u || v->width > VSH_RENDER_DIM_MAX || v->height > VSH_RENDER_DIM_MAX)
        return 0;
    if (v->ert_threshold == 0u || v->ert_threshold > VSH_RENDER_ERT_MAX)
        return 0;
    return 1;
}

#endif /* VSH_RENDER_INTERNAL_H */
