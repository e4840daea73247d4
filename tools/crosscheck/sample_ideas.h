/* sample_ideas.h - an experiment for issue 15, not library code: render_sample.h's sample with fewer multiplications, same bits.
 *
 * `make framecost` compiles src/render_rle.c once more with `-include` of this
 * file (src/ itself is unchanged): the library's render_sample.h is included
 * here first with its `sample` and `vshi_slice_place` renamed, and the
 * versions below take their names, so render_rle.c's own #include of
 * render_sample.h is a no-op and its loops call these.
 *
 *   XC_SAMPLE_IDEAS 1  per-slice tables of corner weight x alpha: q_c =
 *                      table[c][a_c] instead of w_c alpha9(a_c).  The
 *                      tables (4 x 256 uint32, Q24 as q_c) are built when the
 *                      slice is placed, by additions only: entry a is entry
 *                      a - 1 plus w_c (twice w_c at a = 128, where alpha9
 *                      steps by 2).  Saves the 4 weight products.
 *   XC_SAMPLE_IDEAS 2  1, and two exact shortcuts: a corner whose q_c is 0
 *                      adds nothing to a colour sum, so its 3 colour
 *                      products are skipped; a pixel still at A = 0 has
 *                      t = 65536, so (t c + 2^15) >> 16 = c and A + a_s -
 *                      (A a_s + 2^15) >> 16 = a_s: its 4 compositing
 *                      products are skipped.
 *
 * Both give render_sample.h's bits exactly (integer identities, no rounding
 * moved); `vsh framecost` checks the images against the host library's.
 * The tables are file-scope statics: one render at a time, which is why this
 * stays an experiment (the library would keep them in the workspace).
 */
#ifndef XC_SAMPLE_IDEAS_H
#define XC_SAMPLE_IDEAS_H

#ifndef XC_SAMPLE_IDEAS
#error "define XC_SAMPLE_IDEAS as 1 or 2 (see the comment above)"
#endif

#define sample vshi_sample_products
#define vshi_slice_place vshi_slice_place_products
#include "../../src/render_sample.h"
#undef sample
#undef vshi_slice_place

static uint32_t xc_weight_alpha[4][256]; /* this slice's w_c alpha9(a), Q24 */

/* The library's placement, then this slice's four tables, by additions. */
static inline void vshi_slice_place(const vsh_render_view *v, uint32_t k, slice_place *p)
{
    uint32_t c, a;
    vshi_slice_place_products(v, k, p);
    for (c = 0; c < 4u; ++c) {
        const uint32_t w = c == 0u ? p->w.w00 : c == 1u ? p->w.w01 : c == 2u ? p->w.w10 : p->w.w11;
        uint32_t q = 0;
        xc_weight_alpha[c][0] = 0;
        for (a = 1; a < 256u; ++a) {
            q += a == 128u ? w + w : w; /* alpha9(128) = 129 = alpha9(127) + 2 */
            xc_weight_alpha[c][a] = q;
        }
    }
}

/* One corner's colour products into the three sums (skipped when q is 0, under idea 2). */
#if XC_SAMPLE_IDEAS >= 2
#define XC_ADD_CORNER(q, p) \
    if ((q) != 0u) {        \
        cr += VSH_MUL((q), vsh_rgba_r(p)); \
        cg += VSH_MUL((q), vsh_rgba_g(p)); \
        cb += VSH_MUL((q), vsh_rgba_b(p)); \
    }
#else
#define XC_ADD_CORNER(q, p)            \
    cr += VSH_MUL((q), vsh_rgba_r(p)); \
    cg += VSH_MUL((q), vsh_rgba_g(p)); \
    cb += VSH_MUL((q), vsh_rgba_b(p));
#endif

static VSH_ALWAYS_INLINE uint32_t xc_over(uint32_t old, uint32_t t, uint32_t c)
{
    const uint32_t sum = old + ((VSH_MUL(t, c) + 32768u) >> 16);
    return sum > 65535u ? 65535u : sum;
}

static VSH_ALWAYS_INLINE void sample(uint16_t *px, uint32_t threshold, const corner_weights *w, uint32_t p00,
                                     uint32_t p01, uint32_t p10, uint32_t p11, slice_counts *n)
{
    const uint32_t acc = VSH_LD(&px[3]);
    uint32_t q00, q01, q10, q11, qs, as, cr, cg, cb, c;
    (void)w; /* the weights are in this slice's tables */
    if (acc >= threshold) {
        n->terminated++;
        return;
    }
    if (((p00 | p01 | p10 | p11) >> 24) == 0u)
        return;
    q00 = VSH_LD(&xc_weight_alpha[0][p00 >> 24]);
    q01 = VSH_LD(&xc_weight_alpha[1][p01 >> 24]);
    q10 = VSH_LD(&xc_weight_alpha[2][p10 >> 24]);
    q11 = VSH_LD(&xc_weight_alpha[3][p11 >> 24]);
    qs = q00 + q01 + q10 + q11;
    if (qs == 0u)
        return;
    n->composited++;
    as = (qs + 128u) >> 8;
    cr = cg = cb = 32768u;
    XC_ADD_CORNER(q00, p00)
    XC_ADD_CORNER(q01, p01)
    XC_ADD_CORNER(q10, p10)
    XC_ADD_CORNER(q11, p11)
    cr >>= 16;
    cg >>= 16;
    cb >>= 16;
#if XC_SAMPLE_IDEAS >= 2
    if (acc == 0u) { /* t = 65536: the products are shifts (the pixel's channels are 0 too) */
        VSH_ST(&px[0], (uint16_t)(VSH_LD(&px[0]) + cr > 65535u ? 65535u : VSH_LD(&px[0]) + cr));
        VSH_ST(&px[1], (uint16_t)(VSH_LD(&px[1]) + cg > 65535u ? 65535u : VSH_LD(&px[1]) + cg));
        VSH_ST(&px[2], (uint16_t)(VSH_LD(&px[2]) + cb > 65535u ? 65535u : VSH_LD(&px[2]) + cb));
        VSH_ST(&px[3], (uint16_t)(as > 65535u ? 65535u : as));
        return;
    }
#endif
    VSH_ST(&px[0], (uint16_t)xc_over(VSH_LD(&px[0]), 65536u - acc, cr));
    VSH_ST(&px[1], (uint16_t)xc_over(VSH_LD(&px[1]), 65536u - acc, cg));
    VSH_ST(&px[2], (uint16_t)xc_over(VSH_LD(&px[2]), 65536u - acc, cb));
    c = acc + as - ((VSH_MUL(acc, as) + 32768u) >> 16);
    VSH_ST(&px[3], (uint16_t)(c > 65535u ? 65535u : c));
}

#endif /* XC_SAMPLE_IDEAS_H */
