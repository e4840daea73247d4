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

typedef struct corner_weights {
    uint32_t w00, w01, w10, w11; /* (column, row): 0 = u - o - 1, 1 = u - o */
} corner_weights;

typedef struct slice_counts {
    uint32_t composited, terminated;
} slice_counts;

static VSH_ALWAYS_INLINE uint32_t alpha9(uint32_t word)
{
    uint32_t a = word >> 24;
    return a + (a >> 7);
}

/* One sample of the sheared slice into the intermediate pixel px. */
static VSH_ALWAYS_INLINE void sample(uint16_t *px, uint32_t threshold, const corner_weights *w, uint32_t p00,
                                     uint32_t p01, uint32_t p10, uint32_t p11, slice_counts *n)
{
    uint32_t acc = VSH_LD(&px[3]);
    uint32_t q00, q01, q10, q11, qs, as, t, cr, cg, cb, c;
    if (acc >= threshold) {
        n->terminated++;
        return;
    }
    if (((p00 | p01 | p10 | p11) >> 24) == 0u)
        return;
    q00 = VSH_MUL(w->w00, alpha9(p00));
    q01 = VSH_MUL(w->w01, alpha9(p01));
    q10 = VSH_MUL(w->w10, alpha9(p10));
    q11 = VSH_MUL(w->w11, alpha9(p11));
    qs = q00 + q01 + q10 + q11;
    if (qs == 0u)
        return;
    n->composited++;
    as = (qs + 128u) >> 8;
    cr = (VSH_MUL(q00, vsh_rgba_r(p00)) + VSH_MUL(q01, vsh_rgba_r(p01)) + VSH_MUL(q10, vsh_rgba_r(p10))
          + VSH_MUL(q11, vsh_rgba_r(p11)) + 32768u) >> 16;
    cg = (VSH_MUL(q00, vsh_rgba_g(p00)) + VSH_MUL(q01, vsh_rgba_g(p01)) + VSH_MUL(q10, vsh_rgba_g(p10))
          + VSH_MUL(q11, vsh_rgba_g(p11)) + 32768u) >> 16;
    cb = (VSH_MUL(q00, vsh_rgba_b(p00)) + VSH_MUL(q01, vsh_rgba_b(p01)) + VSH_MUL(q10, vsh_rgba_b(p10))
          + VSH_MUL(q11, vsh_rgba_b(p11)) + 32768u) >> 16;
    t = 65536u - acc;
    c = VSH_LD(&px[0]) + ((VSH_MUL(t, cr) + 32768u) >> 16);
    VSH_ST(&px[0], (uint16_t)(c > 65535u ? 65535u : c));
    c = VSH_LD(&px[1]) + ((VSH_MUL(t, cg) + 32768u) >> 16);
    VSH_ST(&px[1], (uint16_t)(c > 65535u ? 65535u : c));
    c = VSH_LD(&px[2]) + ((VSH_MUL(t, cb) + 32768u) >> 16);
    VSH_ST(&px[2], (uint16_t)(c > 65535u ? 65535u : c));
    c = acc + as - ((VSH_MUL(acc, as) + 32768u) >> 16);
    VSH_ST(&px[3], (uint16_t)(c > 65535u ? 65535u : c));
}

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

/* Offset of slice k along one slice axis, Q16 -> Q8 (>= 0 for a valid view). */
static int32_t offset_q8(int32_t trans, int32_t shear, uint32_t k)
{
    return (trans + shear * (int32_t)k + 128) >> 8;
}

vsh_status vsh_render_composite(const vsh_render_view *view, vsh_render_slice_fn shade_slice, void *ctx,
                                void *workspace, size_t workspace_bytes, vsh_render_stats *stats)
{
    size_t need, inter_bytes = 0, i, words;
    uint16_t *inter;
    uint32_t *slice_base, *slice, k, left, last;
    uint64_t visited = 0;
    vsh_render_stats st = {0, 0, 0, 0};
    if (view == NULL || shade_slice == NULL || workspace == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(view))
        return VSH_ERR_RANGE;
    last = view->nk - 1u;
    /* Offsets are affine in k: checking both ends keeps every slice inside. */
    if (offset_q8(view->trans_i, view->shear_i, 0) < 0 || offset_q8(view->trans_i, view->shear_i, last) < 0
        || offset_q8(view->trans_j, view->shear_j, 0) < 0 || offset_q8(view->trans_j, view->shear_j, last) < 0
        || (uint32_t)(offset_q8(view->trans_i, view->shear_i, 0) >> 8) + view->ni >= view->inter_w
        || (uint32_t)(offset_q8(view->trans_i, view->shear_i, last) >> 8) + view->ni >= view->inter_w
        || (uint32_t)(offset_q8(view->trans_j, view->shear_j, 0) >> 8) + view->nj >= view->inter_h
        || (uint32_t)(offset_q8(view->trans_j, view->shear_j, last) >> 8) + view->nj >= view->inter_h)
        return VSH_ERR_RANGE;
    need = vshi_render_bytes(view->inter_w, view->inter_h, view->ni, view->nj, &inter_bytes);
    if (need == 0u)
        return VSH_ERR_OVERFLOW;
    if (workspace_bytes < need)
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(workspace, 4))
        return VSH_ERR_ALIGN;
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
        int32_t oi = offset_q8(view->trans_i, view->shear_i, k);
        int32_t oj = offset_q8(view->trans_j, view->shear_j, k);
        uint32_t fi = (uint32_t)oi & 255u, fj = (uint32_t)oj & 255u;
        corner_weights w;
        slice_counts n = {0, 0};
        vsh_status s = shade_slice(ctx, view->axis, k, slice);
        if (s != VSH_OK)
            return s;
        w.w00 = VSH_MUL(fi, fj);
        w.w01 = VSH_MUL(fi, 256u - fj);
        w.w10 = VSH_MUL(256u - fi, fj);
        w.w11 = VSH_MUL(256u - fi, 256u - fj);
        composite_slice(view, inter, slice, (uint32_t)oi >> 8, (uint32_t)oj >> 8, &w, &n);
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
