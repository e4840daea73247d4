/* render_warp.c - shear-warp's 2-D warp: intermediate image -> RGB8 image by the inverse affine (render.h).
 *
 * Position.  Output pixel (px, py) maps to the intermediate position
 * (u, v) = (u0, v0) + py (du/dy, dv/dy) + px (du/dx, dv/dx), Q24 int64
 * (render.h).  Biased by half a Q15 step, t = u + 256, it splits into the
 * pixel x0 = floor(t / 2^24) and the weight fx = (t mod 2^24) >> 9, Q15 in
 * 0..32767 - exactly the earlier ((u + 256) >> 9) split into >> 15 and
 * & 32767.  Likewise y0, fy from v.  Row starts are sums of du/dy (the same
 * integers as u0 + py du/dy).  Along a row the split is stepped in 32 bits:
 * du/dx = D 2^24 + G with D = floor(du/dx / 2^24) (|D| <= 2^25) and
 * G in [0, 2^24); per pixel F += G, x0 += D + (F >> 24), F &= 2^24 - 1.
 * No multiplication and no 64-bit add per pixel, and no rounding: the same
 * x0, fx as the Q24 sum.
 *
 * Spans.  Per row the pixels with x0 in [-1, inter_w - 1] and y0 in
 * [-1, inter_h - 1] are one run (u and v are linear in px); outside it all
 * four neighbours are outside the image and the pixel is black.  Inside, the
 * pixels with x0 in [0, inter_w - 2] and y0 in [0, inter_h - 2] are again one
 * run: there all four neighbours are inside and the interpolation reads them
 * without a test.  Only the pixels between the two runs (at most a few per
 * row at the image's border) take the edge path, where a neighbour outside
 * reads as 0.  The runs' ends are found per row by a division with a 13-bit
 * quotient, bit by bit (no 64-bit divide on MIPS I, no libgcc helper).
 *
 * Interpolation, per channel, separably (c Q8, <= 65535; f Q15):
 *
 *   lerp(a, b, f) = (a (32768 - f) + b f + 2^14) >> 15
 *                 = (a 2^15 + (b - a) f + 2^14) >> 15
 *
 * The second form is the same integer with one multiplication; it is
 * computed modulo 2^32 (uint32), which is exact because the true value lies
 * in [0, 65535 * 32768 + 2^14] < 2^31.  Then top = lerp(c00, c10, fx),
 * bottom = lerp(c01, c11, fx), C = lerp(top, bottom, fy), Q8 <= 65535, and
 * the output byte is min(255, (C + 128) >> 8).  9 multiplications per output
 * pixel inside the volume's footprint, none outside it.
 */
#include "volshade/render.h"
#include "internal.h"
#include "render_internal.h"

#define WARP_FRAC_BITS 24u
#define WARP_FRAC_MASK ((uint32_t)0xFFFFFFu)
#define WARP_BIAS 256 /* half a Q15 step, in Q24 */

VSH_STATIC_ASSERT(VSHI_INTER_CHANNELS == 4u, warp_reads_rgba_pixels); /* warp_inside's offsets */

/* The split position of one output pixel along a row, and its step. */
typedef struct {
    int32_t x, y;    /* intermediate pixel of the top-left neighbour */
    uint32_t fu, fv; /* Q24 fraction of t = position + WARP_BIAS, < 2^24 */
} warp_pos;

typedef struct {
    int32_t dx, dy;  /* whole pixels per output pixel (floor) */
    uint32_t gu, gv; /* Q24 remainder, < 2^24 */
} warp_step;

static VSH_ALWAYS_INLINE uint32_t lerp_q15(uint32_t a, uint32_t b, uint32_t f)
{
    return ((a << 15) + VSH_MUL(b - a, f) + 16384u) >> 15;
}

/* Q8 C <= 65535 to a byte: (C + 128) >> 8 is at most 256, and c - (c >> 8)
 * is min(255, c) for every c <= 256, without a branch. */
static VSH_ALWAYS_INLINE uint8_t out_byte(uint32_t c)
{
    c = (c + 128u) >> 8;
    return (uint8_t)(c - (c >> 8));
}

/* Channel ch of intermediate pixel (x, y), or 0 outside the image. */
static VSH_ALWAYS_INLINE uint32_t inter_at(const uint16_t *inter, uint32_t w, uint32_t h, int32_t x, int32_t y,
                                           uint32_t ch)
{
    if (x < 0 || y < 0 || (uint32_t)x >= w || (uint32_t)y >= h)
        return 0u;
    return VSH_LD(&inter[((size_t)(uint32_t)y * w + (uint32_t)x) * VSHI_INTER_CHANNELS + ch]);
}

static VSH_ALWAYS_INLINE void pos_advance(warp_pos *p, const warp_step *s)
{
    p->fu += s->gu;
    p->fv += s->gv;
    p->x += s->dx + (int32_t)(p->fu >> WARP_FRAC_BITS);
    p->y += s->dy + (int32_t)(p->fv >> WARP_FRAC_BITS);
    p->fu &= WARP_FRAC_MASK;
    p->fv &= WARP_FRAC_MASK;
}

/* The split of Q24 positions u, v (|.| < 2^62): x = floor((u + bias) / 2^24),
 * which lies in [-1, 4096] for every pixel it is used for. */
static warp_pos pos_split(int64_t u, int64_t v)
{
    warp_pos p;
    const int64_t tu = u + WARP_BIAS, tv = v + WARP_BIAS;
    p.x = (int32_t)(tu >> WARP_FRAC_BITS);
    p.y = (int32_t)(tv >> WARP_FRAC_BITS);
    p.fu = (uint32_t)tu & WARP_FRAC_MASK;
    p.fv = (uint32_t)tv & WARP_FRAC_MASK;
    return p;
}

/* Pixels [px, end) of a row through the bounds-checked path. */
static void warp_edge(const vsh_render_view *v, const uint16_t *inter, warp_pos *p, const warp_step *s,
                      uint32_t px, uint32_t end, uint8_t *out)
{
    const uint32_t w = v->inter_w, h = v->inter_h;
    uint32_t ch;
    for (; px < end; ++px, out += 3) {
        const uint32_t fx = p->fu >> 9, fy = p->fv >> 9;
        for (ch = 0; ch < 3u; ++ch) {
            uint32_t top = lerp_q15(inter_at(inter, w, h, p->x, p->y, ch), inter_at(inter, w, h, p->x + 1, p->y, ch), fx);
            uint32_t bot = lerp_q15(inter_at(inter, w, h, p->x, p->y + 1, ch),
                                    inter_at(inter, w, h, p->x + 1, p->y + 1, ch), fx);
            VSH_ST(&out[ch], out_byte(lerp_q15(top, bot, fy)));
        }
        pos_advance(p, s);
    }
}

/* One channel from its four neighbours c00 (top left), c10, c01, c11. */
static VSH_ALWAYS_INLINE uint8_t bilinear(uint32_t c00, uint32_t c10, uint32_t c01, uint32_t c11, uint32_t fx,
                                          uint32_t fy)
{
    return out_byte(lerp_q15(lerp_q15(c00, c10, fx), lerp_q15(c01, c11, fx), fy));
}

/* Pixels [px, end) of a row whose four neighbours are all inside the image:
 * the pixel's index is stepped with the position, no bounds test and no
 * multiply for it.  Index sums wrap modulo size_t, so the step past the
 * run's last pixel (and a step as wide as a one-pixel run may have) is
 * defined; within the run the index is exact.  Where the four neighbours are
 * black in R, G and B (the background between the volume's footprint and
 * its box) every lerp gives 0, so the pixel is black without the 9
 * multiplications. */
static void warp_inside(const vsh_render_view *v, const uint16_t *inter, const warp_pos *p, const warp_step *s,
                        uint32_t px, uint32_t end, uint8_t *out)
{
    const size_t row = (size_t)v->inter_w * VSHI_INTER_CHANNELS;
    const size_t base = (size_t)(((int64_t)s->dy * v->inter_w + s->dx) * (int64_t)VSHI_INTER_CHANNELS);
    size_t at = ((size_t)(uint32_t)p->y * v->inter_w + (size_t)(uint32_t)p->x) * VSHI_INTER_CHANNELS;
    const uint32_t gu = s->gu, gv = s->gv;
    uint32_t fu = p->fu, fv = p->fv;
    for (; px < end; ++px, out += 3) {
        const uint16_t *q = inter + at, *q1 = q + row;
        const uint32_t r00 = VSH_LD(&q[0]), g00 = VSH_LD(&q[1]), b00 = VSH_LD(&q[2]);
        const uint32_t r10 = VSH_LD(&q[4]), g10 = VSH_LD(&q[5]), b10 = VSH_LD(&q[6]);
        const uint32_t r01 = VSH_LD(&q1[0]), g01 = VSH_LD(&q1[1]), b01 = VSH_LD(&q1[2]);
        const uint32_t r11 = VSH_LD(&q1[4]), g11 = VSH_LD(&q1[5]), b11 = VSH_LD(&q1[6]);
        if ((r00 | g00 | b00 | r10 | g10 | b10 | r01 | g01 | b01 | r11 | g11 | b11) == 0u) {
            VSH_ST(&out[0], (uint8_t)0);
            VSH_ST(&out[1], (uint8_t)0);
            VSH_ST(&out[2], (uint8_t)0);
        } else {
            const uint32_t fx = fu >> 9, fy = fv >> 9;
            /* three independent chains, written out for the compiler to interleave */
            const uint8_t r = bilinear(r00, r10, r01, r11, fx, fy), g = bilinear(g00, g10, g01, g11, fx, fy),
                          b = bilinear(b00, b10, b01, b11, fx, fy);
            VSH_ST(&out[0], r);
            VSH_ST(&out[1], g);
            VSH_ST(&out[2], b);
        }
        fu += gu;
        fv += gv;
        at += base;
        if (fu > WARP_FRAC_MASK)
            at += VSHI_INTER_CHANNELS;
        if (fv > WARP_FRAC_MASK)
            at += row;
        fu &= WARP_FRAC_MASK;
        fv &= WARP_FRAC_MASK;
    }
}

static void fill_black(uint8_t *out, uint32_t pixels)
{
    uint32_t i;
    for (i = 0; i < 3u * pixels; ++i)
        VSH_ST(&out[i], (uint8_t)0);
}

/* The first px in [0, n] with a + px b >= t, for b in [1, 2^49], |a| < 2^62,
 * |t| < 2^38 (n when no px below n reaches t, n <= 4096): the least q with
 * q b >= t - a is floor((t - a - 1) / b) + 1, the quotient found bit by bit
 * once it is known to be below 2^13 (b 2^12 < 2^62: no overflow). */
static uint32_t first_reaching(int64_t a, int64_t b, int64_t t, uint32_t n)
{
    uint64_t rem, ub = (uint64_t)b;
    uint32_t q = 0;
    int bit;
    if (a >= t)
        return 0u;
    rem = (uint64_t)(t - a) - 1u;
    if ((rem >> 13) >= ub)
        return n;
    for (bit = 12, ub <<= 12; bit >= 0; --bit, ub >>= 1) {
        if (rem >= ub) {
            rem -= ub;
            q |= (uint32_t)1u << bit;
        }
    }
    return q + 1u < n ? q + 1u : n;
}

/* The px in [0, n) with lo <= a + px b <= hi, one run [*s, *e) (empty: *s ==
 * *e); |b| <= 2^49 (vshi_render_view_ok), |a| < 2^62, |lo|, |hi| < 2^37. */
static void span_within(int64_t a, int64_t b, int64_t lo, int64_t hi, uint32_t n, uint32_t *s, uint32_t *e)
{
    if (b > 0) {
        *s = first_reaching(a, b, lo, n);
        *e = first_reaching(a, b, hi + 1, n);
    } else if (b < 0) {
        *s = first_reaching(-a, -b, -hi, n);
        *e = first_reaching(-a, -b, 1 - lo, n);
    } else {
        *s = 0u;
        *e = a >= lo && a <= hi ? n : 0u;
    }
    if (*e < *s)
        *e = *s;
}

/* The px of a row whose top-left neighbour (x0, y0) lies in [lo, size - hi_gap]
 * on both axes: Q24 positions with lo <= floor((u + bias) / 2^24) <= size -
 * hi_gap, i.e. lo 2^24 - bias <= u <= (size - hi_gap + 1) 2^24 - bias - 1. */
static void row_span(const vsh_render_view *v, int64_t u, int64_t w, int32_t lo, int32_t hi_gap, uint32_t *s,
                     uint32_t *e)
{
    const int64_t one = (int64_t)1 << WARP_FRAC_BITS;
    uint32_t su, eu, sv, ev;
    span_within(u, v->warp_du_dx, lo * one - WARP_BIAS, ((int64_t)v->inter_w - hi_gap + 1) * one - WARP_BIAS - 1,
                v->width, &su, &eu);
    span_within(w, v->warp_dv_dx, lo * one - WARP_BIAS, ((int64_t)v->inter_h - hi_gap + 1) * one - WARP_BIAS - 1,
                v->width, &sv, &ev);
    *s = su > sv ? su : sv;
    *e = eu < ev ? eu : ev;
    if (*e < *s)
        *e = *s;
}

void vshi_render_warp_image(const vsh_render_view *view, const uint16_t *inter, uint8_t *image)
{
    warp_step step;
    int64_t u = view->warp_u0, w = view->warp_v0;
    uint32_t py;
    step.dx = (int32_t)(view->warp_du_dx >> WARP_FRAC_BITS);
    step.dy = (int32_t)(view->warp_dv_dx >> WARP_FRAC_BITS);
    step.gu = (uint32_t)view->warp_du_dx & WARP_FRAC_MASK;
    step.gv = (uint32_t)view->warp_dv_dx & WARP_FRAC_MASK;
    for (py = 0; py < view->height; ++py, u += view->warp_du_dy, w += view->warp_dv_dy) {
        uint8_t *out = image + (size_t)py * view->width * 3u;
        uint32_t o0, o1, i0, i1;
        row_span(view, u, w, -1, 1, &o0, &o1); /* some neighbour inside */
        row_span(view, u, w, 0, 2, &i0, &i1);  /* all four inside */
        if (i0 >= i1)
            i0 = i1 = o1;
        VSH_ASSERT(o0 <= i0 && i0 <= i1 && i1 <= o1);
        fill_black(out, o0);
        if (o0 < o1) {
            warp_pos p = pos_split(u + (int64_t)o0 * view->warp_du_dx, w + (int64_t)o0 * view->warp_dv_dx);
            warp_edge(view, inter, &p, &step, o0, i0, out + (size_t)o0 * 3u);
            if (i0 < i1) {
                warp_inside(view, inter, &p, &step, i0, i1, out + (size_t)i0 * 3u);
                p = pos_split(u + (int64_t)i1 * view->warp_du_dx, w + (int64_t)i1 * view->warp_dv_dx);
            }
            warp_edge(view, inter, &p, &step, i1, o1, out + (size_t)i1 * 3u);
        }
        fill_black(out + (size_t)o1 * 3u, view->width - o1);
    }
}

vsh_status vsh_render_warp(const vsh_render_view *view, const void *workspace, size_t workspace_bytes,
                           uint8_t *image, size_t image_bytes)
{
    size_t need;
    if (view == NULL || workspace == NULL || image == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(view))
        return VSH_ERR_RANGE;
    need = vshi_render_bytes(view->inter_w, view->inter_h, view->ni, view->nj, NULL);
    if (need == 0u)
        return VSH_ERR_OVERFLOW;
    if (workspace_bytes < need || image_bytes / 3u / view->width < view->height)
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(workspace, 4))
        return VSH_ERR_ALIGN;
    if (vshi_bytes_overlap(workspace, workspace_bytes, image, image_bytes))
        return VSH_ERR_RANGE;
    vshi_render_warp_image(view, (const uint16_t *)workspace, image);
    return VSH_OK;
}

vsh_status vsh_render(const vsh_render_view *view, vsh_render_slice_fn shade_slice, void *ctx,
                      void *workspace, size_t workspace_bytes, uint8_t *image, size_t image_bytes,
                      vsh_render_stats *stats)
{
    vsh_status s = vshi_render_image_check(view, workspace, workspace_bytes, image, image_bytes);
    if (s != VSH_OK)
        return s;
    s = vsh_render_composite(view, shade_slice, ctx, workspace, workspace_bytes, stats);
    if (s != VSH_OK)
        return s;
    return vsh_render_warp(view, workspace, workspace_bytes, image, image_bytes);
}
