/* render_sample.h - one compositing sample, the arithmetic both compositors share (render.h, rle.h).
 *
 * render_composite.c (every slice position) calls sample(); render_rle.c
 * (only the positions runs reach, only open pixels) calls its separable form
 * (sample_columns, below), which forms the same integer sums in another
 * order and then the same over step (over_pixel).  So their images can only
 * differ by which samples they visit - and both visit every sample that
 * changes a pixel.  Formats are render.h's: corner weights Q16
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

/* A channel into the pixel, saturating at 65535. */
static VSH_ALWAYS_INLINE void store_sat(uint16_t *ch, uint32_t c)
{
    VSH_ST(ch, (uint16_t)(c > 65535u ? 65535u : c));
}

/* The over step: the sample's A_s (Q16) and C_s (Q8) behind the pixel's A =
 * acc.  4 multiplications. */
static VSH_ALWAYS_INLINE void over_pixel(uint16_t *px, uint32_t acc, uint32_t as, uint32_t cr, uint32_t cg, uint32_t cb)
{
    const uint32_t t = 65536u - acc;
    store_sat(&px[0], VSH_LD(&px[0]) + ((VSH_MUL(t, cr) + 32768u) >> 16));
    store_sat(&px[1], VSH_LD(&px[1]) + ((VSH_MUL(t, cg) + 32768u) >> 16));
    store_sat(&px[2], VSH_LD(&px[2]) + ((VSH_MUL(t, cb) + 32768u) >> 16));
    store_sat(&px[3], acc + as - ((VSH_MUL(acc, as) + 32768u) >> 16));
}

/* One sample of the sheared slice into the intermediate pixel px. */
static VSH_ALWAYS_INLINE void sample(uint16_t *px, uint32_t threshold, const corner_weights *w, uint32_t p00,
                                     uint32_t p01, uint32_t p10, uint32_t p11, slice_counts *n)
{
    uint32_t acc = VSH_LD(&px[3]);
    uint32_t q00, q01, q10, q11, qs, as, cr, cg, cb;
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
    over_pixel(px, acc, as, cr, cg, cb);
}

/* Where slice k lands: whole pixels (ou, ov) and the corner weights of its
 * fractions.  Offset along a slice axis, Q16 -> Q8: (trans + shear k + 128)
 * >> 8 = 256 o + f (>= 0 for a valid view); weights 1-D Q8 f and 256 - f, so
 * the four products are Q16 and sum to exactly 65536.  6 multiplications. */
typedef struct slice_place {
    uint32_t ou, ov;
    uint32_t fi, fj; /* the fractions, Q8: weights of the left column and the top row */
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
    p->fi = fi;
    p->fj = fj;
    p->w.w00 = VSH_MUL(fi, fj);
    p->w.w01 = VSH_MUL(fi, 256u - fj);
    p->w.w10 = VSH_MUL(256u - fi, fj);
    p->w.w11 = VSH_MUL(256u - fi, 256u - fj);
}

/* The separable form of sample()'s two sums, for a compositor that walks a
 * sample row left to right (render_rle.c) and so can form each buffer
 * column's vertical half once for the two samples that read it.
 *
 * sample() forms qs = sum_c w_c a9_c and, per channel, sum_c w_c a9_c col_c,
 * with w_c = (fi or 256 - fi) x (fj or 256 - fj): fi weighs the left column
 * (slice column c1 - 1), fj the top row (r1 - 1).  Factored, exactly:
 *
 *   row weights   top[a] = fj a9(a), bottom[a] = (256 - fj) a9(a): Q16,
 *                 <= 65536, per slice, built by additions (a9 steps by 2 at
 *                 a = 128);
 *   column b      A_b = top[a(top_b)] + bottom[a(bottom_b)]       (Q16, <= 65536)
 *                 C_b = top[..] col(top_b) + bottom[..] col(bottom_b)  (<= 65536 x 255)
 *   sample        S = fi X_left + (256 - fi) X_right, computed as
 *                 256 X_right + fi (X_left - X_right) in uint32.
 *
 * Overflow: the last line's difference and product wrap modulo 2^32, but the
 * true value of S is in [0, 2^32) (qs <= 2^24; a colour sum <= 255 x 2^24 =
 * 4278190080, and + 2^15 still fits), so the wrapped result is that value.
 * The integers are sample()'s own sums, no rounding is moved, and the
 * compositing step after them is sample()'s, so the bits are the same.
 * Multiplications: 3 per column whose top and bottom are both visible (6),
 * or 3 when one is (0 when none), and 4 + 4 per sample (1 per sum, then
 * the over; none of the over's when the pixel is still at A = 0: T = 65536
 * makes (T C + 2^15) >> 16 = C and A + A_s - (A A_s + 2^15) >> 16 = A_s). */
typedef struct row_weights {
    uint32_t top[256], bottom[256]; /* fj a9(a) and (256 - fj) a9(a), Q16 */
} row_weights;

typedef struct column_sums {
    uint32_t a, r, g, b; /* A_b (Q16) and C_b per channel */
} column_sums;

/* This slice's row weights, by additions only (1020 per slice). */
static inline void vshi_row_weights(uint32_t fj, row_weights *t)
{
    const uint32_t wt = fj, wb = 256u - fj;
    uint32_t a, top = 0, bottom = 0;
    VSH_ST(&t->top[0], 0u);
    VSH_ST(&t->bottom[0], 0u);
    for (a = 1; a < 256u; ++a) {
        top += a == 128u ? wt + wt : wt; /* a9(128) = 129 = a9(127) + 2 */
        bottom += a == 128u ? wb + wb : wb;
        VSH_ST(&t->top[a], top);
        VSH_ST(&t->bottom[a], bottom);
    }
}

/* Column b's vertical half from its top (row r1 - 1) and bottom (row r1) words. */
static VSH_ALWAYS_INLINE void column_sums_of(const row_weights *t, uint32_t top, uint32_t bottom, column_sums *s)
{
    const uint32_t wt = VSH_LD(&t->top[top >> 24]), wb = VSH_LD(&t->bottom[bottom >> 24]);
    uint32_t r = 0, g = 0, b = 0;
    if (wt != 0u) {
        r = VSH_MUL(wt, vsh_rgba_r(top));
        g = VSH_MUL(wt, vsh_rgba_g(top));
        b = VSH_MUL(wt, vsh_rgba_b(top));
    }
    if (wb != 0u) {
        r += VSH_MUL(wb, vsh_rgba_r(bottom));
        g += VSH_MUL(wb, vsh_rgba_g(bottom));
        b += VSH_MUL(wb, vsh_rgba_b(bottom));
    }
    s->a = wt + wb;
    s->r = r;
    s->g = g;
    s->b = b;
}

/* fi x_left + (256 - fi) x_right, exact when the true value is below 2^32 (above). */
static VSH_ALWAYS_INLINE uint32_t lerp_columns(uint32_t fi, uint32_t x_left, uint32_t x_right)
{
    return (x_right << 8) + VSH_MUL(fi, x_left - x_right);
}

/* One sample from its two columns' sums into the open pixel px (A below the
 * threshold): sample()'s bits.  1 when it composited (qs > 0). */
static VSH_ALWAYS_INLINE uint32_t sample_columns(uint16_t *px, uint32_t fi, const column_sums *l, const column_sums *r)
{
    const uint32_t acc = VSH_LD(&px[3]);
    const uint32_t qs = lerp_columns(fi, l->a, r->a);
    uint32_t as, cr, cg, cb;
    if (qs == 0u)
        return 0u;
    as = (qs + 128u) >> 8;
    cr = (lerp_columns(fi, l->r, r->r) + 32768u) >> 16;
    cg = (lerp_columns(fi, l->g, r->g) + 32768u) >> 16;
    cb = (lerp_columns(fi, l->b, r->b) + 32768u) >> 16;
    if (acc == 0u) { /* T = 65536: the over's products are shifts */
        store_sat(&px[0], VSH_LD(&px[0]) + cr);
        store_sat(&px[1], VSH_LD(&px[1]) + cg);
        store_sat(&px[2], VSH_LD(&px[2]) + cb);
        store_sat(&px[3], as);
    } else {
        over_pixel(px, acc, as, cr, cg, cb);
    }
    return 1u;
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
