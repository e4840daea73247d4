/* render_sample.h - one compositing sample, the arithmetic both compositors share (render.h, rle.h).
 *
 * render_composite.c (every slice position) and render_rle.c (only the
 * positions runs reach, only open pixels) call this one function, so their
 * images can only differ by which samples they visit - and both visit every
 * sample that changes a pixel.  Formats are render.h's: corner weights Q16
 * (summing to 65536), alpha9 Q8 (0..256), q_c Q24, A_s Q16, C_s Q8, the
 * pixel's R, G, B Q8 and A Q16 in uint16.
 *
 * Overflow: none in uint32.  q_c = w_c * alpha9 and the four sum to at most
 * 2^24, so sum(q_c * colour) <= 2^24 * 255 < 2^32 and C_s (alpha-weighted,
 * Q8) <= 65280; (1 - A) <= 2^16, so (1 - A) * C_s + 2^15 < 2^32; A <= 65535
 * and A_s <= 65536, so A * A_s + 2^15 < 2^32.  Each stored channel saturates
 * at 65535.  Rounding: half up at every shift.
 */
#ifndef VSH_RENDER_SAMPLE_H
#define VSH_RENDER_SAMPLE_H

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

/* Where slice k lands: whole pixels (ou, ov) and the corner weights of its
 * fractions.  Offset along a slice axis, Q16 -> Q8: (trans + shear k + 128)
 * >> 8 = 256 o + f (>= 0 for a valid view); weights 1-D Q8 f and 256 - f, so
 * the four products are Q16 and sum to exactly 65536.  6 multiplications. */
typedef struct slice_place {
    uint32_t ou, ov;
    corner_weights w;
} slice_place;

static inline int32_t vshi_offset_q8(int32_t trans, int32_t shear, uint32_t k)
{
    return (trans + shear * (int32_t)k + 128) >> 8;
}

static inline void vshi_slice_place(const vsh_render_view *v, uint32_t k, slice_place *p)
{
    int32_t oi = vshi_offset_q8(v->trans_i, v->shear_i, k);
    int32_t oj = vshi_offset_q8(v->trans_j, v->shear_j, k);
    uint32_t fi = (uint32_t)oi & 255u, fj = (uint32_t)oj & 255u;
    p->ou = (uint32_t)oi >> 8;
    p->ov = (uint32_t)oj >> 8;
    p->w.w00 = VSH_MUL(fi, fj);
    p->w.w01 = VSH_MUL(fi, 256u - fj);
    p->w.w10 = VSH_MUL(256u - fi, fj);
    p->w.w11 = VSH_MUL(256u - fi, 256u - fj);
}

/* 1 when every slice of the view lands inside the intermediate image with a
 * column and a row to spare: offsets are affine in k, so both ends suffice. */
static inline int vshi_slice_offsets_ok(const vsh_render_view *v)
{
    const uint32_t last = v->nk - 1u;
    const int32_t i0 = vshi_offset_q8(v->trans_i, v->shear_i, 0), i1 = vshi_offset_q8(v->trans_i, v->shear_i, last);
    const int32_t j0 = vshi_offset_q8(v->trans_j, v->shear_j, 0), j1 = vshi_offset_q8(v->trans_j, v->shear_j, last);
    return i0 >= 0 && i1 >= 0 && j0 >= 0 && j1 >= 0 && (uint32_t)(i0 >> 8) + v->ni < v->inter_w
        && (uint32_t)(i1 >> 8) + v->ni < v->inter_w && (uint32_t)(j0 >> 8) + v->nj < v->inter_h
        && (uint32_t)(j1 >> 8) + v->nj < v->inter_h;
}

#endif /* VSH_RENDER_SAMPLE_H */
