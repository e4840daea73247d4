/* render_composite.c - shear-warp compositing: sheared slices, front to back, into the intermediate image (render.h).
 *
 * Per slice: one callback fills the slice's RGBA8 words; its Q16 offset is
 * rounded to Q8, whole pixels o and fraction f, and the four corner weights
 * (Q8 x Q8 = Q16, summing to 65536) are formed once.  Per sample, i.e. per
 * intermediate pixel (u, v) of the slice's footprint, with corners at slice
 * columns u - o - 1 and u - o and rows v - o' - 1 and v - o':
 *
 *   in      corner words, alpha a -> a9 = a + (a >> 7), 0..256 (Q8)
 *   q_c     w_c a9_c, Q24 (<= 2^24; the four sum to <= 2^24)
 *   A_s     (sum q_c + 2^7) >> 8, Q16, 0..65536
 *   C_s     (sum q_c col_c + 2^15) >> 16, Q8, 0..65280 (sum <= 255 * 2^24)
 *   over    T = 65536 - A; C += (T C_s + 2^15) >> 16 (<= 2^16 * 65280 + 2^15);
 *           A += A_s - ((A A_s + 2^15) >> 16) (A <= 65534 here: <= 2^32 - 2^17)
 *   store   uint16, saturating at 65535 (C cannot pass 65280 by more than
 *           the rounding; A reaches 65536 only when fully opaque)
 *
 * Every product fits uint32, proven above.  20 multiplications per sample
 * composited; a sample whose pixel has A >= the threshold, or whose four
 * corners have alpha 0, costs none.
 */
#include "volshade/render.h"
#include "volshade/voxel.h"
#include "internal.h"
#include "render_internal.h"
#include "render_sample.h"

/* Slice rows r1 = 0 .. nj (row r1 - 1 and r1 are the two rows sampled; the
 * zero rows at -1 and nj stand in for the missing ones), columns likewise. */
static void composite_slice(const vsh_render_view *v, uint16_t *inter, const uint32_t *slice, uint32_t ou,
                            uint32_t ov, const corner_weights *w, slice_counts *n)
{
    const uint32_t ni = v->ni, thr = v->ert_threshold;
    uint32_t r1, c1;
    for (r1 = 0; r1 <= v->nj; ++r1) {
        const uint32_t *row1 = slice + (size_t)r1 * ni;
        const uint32_t *row0 = row1 - ni;
        uint16_t *px = inter + ((size_t)(ov + r1) * v->inter_w + ou) * VSHI_INTER_CHANNELS;
        sample(px, thr, w, 0u, 0u, VSH_LD(&row0[0]), VSH_LD(&row1[0]), n);
        for (c1 = 1; c1 < ni; ++c1) {
            px += VSHI_INTER_CHANNELS;
            sample(px, thr, w, VSH_LD(&row0[c1 - 1u]), VSH_LD(&row1[c1 - 1u]), VSH_LD(&row0[c1]),
                   VSH_LD(&row1[c1]), n);
        }
        px += VSHI_INTER_CHANNELS;
        sample(px, thr, w, VSH_LD(&row0[ni - 1u]), VSH_LD(&row1[ni - 1u]), 0u, 0u, n);
    }
}

vsh_status vsh_render_composite(const vsh_render_view *view, vsh_render_slice_fn shade_slice, void *ctx,
                                void *workspace, size_t workspace_bytes, vsh_render_stats *stats)
{
    size_t need, inter_bytes = 0, i, words;
    uint16_t *inter;
    uint32_t *slice_base, *slice, k, left;
    uint64_t visited = 0;
    vsh_render_stats st = {0, 0, 0, 0};
    vsh_status st_ws;
    if (view == NULL || shade_slice == NULL || workspace == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(view))
        return VSH_ERR_RANGE;
    if (!vshi_slice_offsets_ok(view))
        return VSH_ERR_RANGE;
    need = vshi_render_bytes(view->inter_w, view->inter_h, view->ni, view->nj, &inter_bytes);
    st_ws = vshi_workspace_check(need, workspace, workspace_bytes);
    if (st_ws != VSH_OK)
        return st_ws;
    inter = (uint16_t *)workspace;
    words = inter_bytes / sizeof(uint16_t);
    for (i = 0; i < words; ++i)
        VSH_ST(&inter[i], (uint16_t)0);
    slice_base = (uint32_t *)(void *)((unsigned char *)workspace + inter_bytes);
    slice = slice_base + view->ni;
    for (i = 0; i < view->ni; ++i) {
        VSH_ST(&slice_base[i], 0u); /* the zero row above the slice, */
        VSH_ST(&slice[(size_t)view->nj * view->ni + i], 0u); /* and below */
    }

    for (k = view->k_first, left = view->nk; left > 0u; --left, k = (uint32_t)((int32_t)k + view->k_step)) {
        slice_place p;
        slice_counts n = {0, 0};
        vsh_status s = shade_slice(ctx, view->axis, k, slice);
        if (s != VSH_OK)
            return s;
        vshi_slice_place(view, k, &p);
        composite_slice(view, inter, slice, p.ou, p.ov, &p.w, &n);
        st.slices++;
        st.samples += n.composited;
        st.terminated += n.terminated;
        visited += (uint64_t)(view->ni + 1u) * (view->nj + 1u);
    }
    st.transparent = visited - st.samples - st.terminated;
    if (stats != NULL)
        *stats = st;
    return VSH_OK;
}
