/* render_view.c - shear-warp view set-up: principal axis, shear, intermediate size, inverse warp (render.h).
 *
 * Integer-only, once per view.  64-bit values throughout; the divisions and
 * square root are done here bit by bit (MIPS I has no 64-bit divide, and the
 * library must not call libgcc's), and the few products that can exceed 64
 * bits go through a 64 x 64 -> 128-bit multiply made of 32 x 32 -> 64-bit
 * ones.  Formats of every quantity are in render.h; the bounds that keep each
 * intermediate inside int64 are stated where it is computed, for dimensions
 * <= 2^12, spacing < 2^16 (UQ8.8) and vector components <= 2^14.
 */
#include "volshade/render.h"
#include "internal.h"
#include "render_internal.h"

#define Q30_ONE ((int64_t)1 << 30)

static uint64_t mag64(int64_t a)
{
    return a < 0 ? (uint64_t)0 - (uint64_t)a : (uint64_t)a;
}

static int64_t with_sign(uint64_t m, int negative)
{
    VSH_ASSERT(m < ((uint64_t)1 << 63));
    return negative ? -(int64_t)m : (int64_t)m;
}

/* floor(n / d) and the remainder, d in [1, 2^63): restoring division. */
static uint64_t udiv64(uint64_t n, uint64_t d, uint64_t *rem)
{
    uint64_t q = 0, r = 0;
    int b;
    for (b = 63; b >= 0; --b) {
        r = (r << 1) | ((n >> b) & 1u);
        if (r >= d) {
            r -= d;
            q |= (uint64_t)1 << b;
        }
    }
    *rem = r;
    return q;
}

/* n / d rounded to nearest, halves away from zero; d != 0, |n|, |d| < 2^63. */
static int64_t div_round(int64_t n, int64_t d)
{
    uint64_t an = mag64(n), ad = mag64(d), r;
    uint64_t q = udiv64(an, ad, &r);
    if (r >= ad - r)
        q++;
    return with_sign(q, (n < 0) != (d < 0));
}

/* m 2^s / d rounded to nearest, halves up: m < 2^32, s <= 64, d in [1, 2^62),
 * the quotient below 2^63.  Restoring division of the 128-bit m 2^s, one bit
 * at a time from the top; the remainder stays below 2d < 2^63. */
static uint64_t udiv_shifted_round(uint64_t m, unsigned s, uint64_t d)
{
    uint64_t hi = s == 0u ? 0u : s >= 64u ? m << (s - 64u) : m >> (64u - s);
    uint64_t lo = s >= 64u ? 0u : m << s, q = 0, r = 0;
    int b;
    VSH_ASSERT(m < ((uint64_t)1 << 32) && s <= 64u && d != 0u && d < ((uint64_t)1 << 62));
    for (b = 127; b >= 0; --b) {
        r = (r << 1) | ((b >= 64 ? hi >> (b - 64) : lo >> b) & 1u);
        q <<= 1; /* the quotient's top 64 bits are zero: asserted by the caller's bounds */
        if (r >= d) {
            r -= d;
            q |= 1u;
        }
    }
    if (r >= d - r)
        q++;
    return q;
}

/* a * b / 2^s rounded to nearest, halves away from zero, s in 1..127, from
 * the exact 128-bit product; the result must be below 2^63 in magnitude. */
static int64_t mul_shift(int64_t a, int64_t b, unsigned s)
{
    const uint64_t m32 = 0xFFFFFFFFu;
    uint64_t x = mag64(a), y = mag64(b);
    uint32_t xl = (uint32_t)x, xh = (uint32_t)(x >> 32), yl = (uint32_t)y, yh = (uint32_t)(y >> 32);
    uint64_t ll = (uint64_t)xl * yl, lh = (uint64_t)xl * yh, hl = (uint64_t)xh * yl, hh = (uint64_t)xh * yh;
    uint64_t mid = (ll >> 32) + (lh & m32) + (hl & m32);
    uint64_t lo = (ll & m32) | (mid << 32);
    uint64_t hi = hh + (lh >> 32) + (hl >> 32) + (mid >> 32);
    uint64_t q;
    if (s <= 64u) {
        uint64_t half = (uint64_t)1 << (s - 1u);
        lo += half;
        hi += (uint64_t)(lo < half);
    } else {
        hi += (uint64_t)1 << (s - 65u);
    }
    if (s < 64u) {
        VSH_ASSERT((hi >> s) == 0u);
        q = (lo >> s) | (hi << (64u - s));
    } else {
        q = hi >> (s - 64u);
    }
    return with_sign(q, (a < 0) != (b < 0));
}

/* round(sqrt(x)), x < 2^62 (bit by bit). */
static uint64_t isqrt_round(uint64_t x)
{
    uint64_t op = x, res = 0, one = (uint64_t)1 << 62;
    while (one > op)
        one >>= 2;
    while (one != 0u) {
        if (op >= res + one) {
            op -= res + one;
            res = (res >> 1) + one;
        } else {
            res >>= 1;
        }
        one >>= 2;
    }
    return op > res ? res + 1u : res; /* x - res^2 > res  <=>  x > (res + 1/2)^2 - 1/4 */
}

/* w / |w| in Q30.  |w_a| <= 2^29, not all zero: |w|^2 < 2^60 is scaled by 4^e
 * into [2^60, 2^62), so N = round(2^e |w|) is in [2^30, 2^31] and
 * |w_a| 2^(e+30) <= 2^61.  Error: 1/2 LSB from the division, and N's 1/2
 * relative to >= 2^30, under 1 LSB in all. */
static void unit_q30(const int32_t w[3], int32_t out[3])
{
    uint64_t l2 = 0, n;
    unsigned e = 0;
    int a;
    for (a = 0; a < 3; ++a)
        l2 += (uint64_t)((int64_t)w[a] * w[a]);
    VSH_ASSERT(l2 != 0u && l2 < ((uint64_t)1 << 60));
    while (l2 < ((uint64_t)1 << 60)) {
        l2 <<= 2;
        e++;
    }
    n = isqrt_round(l2);
    for (a = 0; a < 3; ++a)
        out[a] = (int32_t)div_round((int64_t)w[a] * ((int64_t)1 << (30u + e)), (int64_t)n);
}

/* a b - c d (Q30 factors: widening 32 x 32 -> 64-bit products, < 2^61) to
 * Q30, rounded half up. */
static int32_t cross_q30(int32_t a, int32_t b, int32_t c, int32_t d)
{
    return (int32_t)(((int64_t)a * b - (int64_t)c * d + ((int64_t)1 << 29)) >> 30);
}

static int vec_ok(const int32_t v[3])
{
    int a;
    for (a = 0; a < 3; ++a)
        if (v[a] < -VSH_RENDER_VEC_MAX || v[a] > VSH_RENDER_VEC_MAX)
            return 0;
    return 1;
}

static int dim_ok(uint32_t n)
{
    return n >= 1u && n <= VSH_RENDER_DIM_MAX;
}

/* The slice axes for principal axis k: the other two, ascending. */
static void slice_axes(uint32_t k, uint32_t *i, uint32_t *j)
{
    *i = k == 0u ? 1u : 0u;
    *j = k == 2u ? 1u : 2u;
}

/* Offset range of one shear over nk slices gives the intermediate size:
 * max off = |s| (nk - 1) (Q16, < 2^28), rounded to Q8 as the compositor does. */
static uint32_t inter_extent(uint32_t n, int32_t shear, uint32_t nk)
{
    int32_t maxoff = (shear < 0 ? -shear : shear) * (int32_t)(nk - 1u);
    return n + 1u + (uint32_t)(((maxoff + 128) >> 8) >> 8);
}

vsh_status vsh_render_view_init(vsh_render_view *view, const vsh_render_params *p)
{
    int32_t d[3], upv[3], sp[3], nn[3], right[3], f[3], r[3], u[3], delta;
    int64_t xmax = 0, xmin = 0, ymax = 0, ymin = 0, dx, dy, lambda, x0, y0;
    int64_t a_ux, a_uy, a_vx, a_vy, ti, tj, di, dj;
    uint32_t k = 2u, i, j, a, e = 0u;
    if (p == NULL || view == NULL)
        return VSH_ERR_NULL;
    if (!vec_ok(p->dir) || !vec_ok(p->up))
        return VSH_ERR_RANGE;
    if (p->dir[0] == 0 && p->dir[1] == 0 && p->dir[2] == 0)
        return VSH_ERR_ZERO;
    if (!dim_ok(p->nx) || !dim_ok(p->ny) || !dim_ok(p->nz) || !dim_ok(p->width) || !dim_ok(p->height))
        return VSH_ERR_RANGE;
    if (p->ert_threshold == 0u || p->ert_threshold > VSH_RENDER_ERT_MAX)
        return VSH_ERR_RANGE;
    for (a = 0; a < 3u; ++a) {
        if (p->spacing[a] < 1u)
            return VSH_ERR_RANGE;
        d[a] = p->dir[a];
        upv[a] = p->up[a];
        sp[a] = (int32_t)p->spacing[a];
    }
    nn[0] = (int32_t)p->nx;
    nn[1] = (int32_t)p->ny;
    nn[2] = (int32_t)p->nz;
    /* right = dir x up: 32-bit, components <= 2 * 2^28 */
    right[0] = d[1] * upv[2] - d[2] * upv[1];
    right[1] = d[2] * upv[0] - d[0] * upv[2];
    right[2] = d[0] * upv[1] - d[1] * upv[0];
    if (right[0] == 0 && right[1] == 0 && right[2] == 0)
        return VSH_ERR_RANGE;

    /* Principal axis: largest |d_a| / s_a, compared as |d_a| s_b > |d_b| s_a
     * (< 2^30, in 64 bits); a tie keeps the later axis. */
    for (a = 2u; a-- > 0u;)
        if ((int64_t)(d[a] < 0 ? -d[a] : d[a]) * sp[k] > (int64_t)(d[k] < 0 ? -d[k] : d[k]) * sp[a])
            k = a;
    slice_axes(k, &i, &j);
    view->axis = (vsh_axis)k;
    view->axis_i = (vsh_axis)i;
    view->axis_j = (vsh_axis)j;
    view->nx = p->nx;
    view->ny = p->ny;
    view->nz = p->nz;
    view->ni = (uint32_t)nn[i];
    view->nj = (uint32_t)nn[j];
    view->nk = (uint32_t)nn[k];
    view->k_step = d[k] > 0 ? 1 : -1;
    view->k_first = d[k] > 0 ? 0u : view->nk - 1u;

    /* Shear -v_i / v_k = -(d_i s_k) / (d_k s_i), |.| <= 1: numerator < 2^46,
     * denominator < 2^30. */
    view->shear_i = (int32_t)div_round((int64_t)(-d[i]) * sp[k] * 65536, (int64_t)d[k] * sp[i]);
    view->shear_j = (int32_t)div_round((int64_t)(-d[j]) * sp[k] * 65536, (int64_t)d[k] * sp[j]);
    view->trans_i = view->shear_i < 0 ? -view->shear_i * (int32_t)(view->nk - 1u) : 0;
    view->trans_j = view->shear_j < 0 ? -view->shear_j * (int32_t)(view->nk - 1u) : 0;
    view->inter_w = inter_extent(view->ni, view->shear_i, view->nk);
    view->inter_h = inter_extent(view->nj, view->shear_j, view->nk);

    /* Camera, Q30: f = dir / |dir|, r = right / |right|, u = r x f (Q60 sums
     * of two products < 2^61, rounded to Q30). */
    unit_q30(d, f);
    unit_q30(right, r);
    u[0] = cross_q30(r[1], f[2], r[2], f[1]);
    u[1] = cross_q30(r[2], f[0], r[0], f[2]);
    u[2] = cross_q30(r[0], f[1], r[1], f[0]);

    /* Screen extent of the volume's box [-1/2, n - 1/2] s per axis, in doubled
     * world units (spacing LSBs, so the corners are the integers -s and
     * (2n - 1) s, |.| < 2^29) times the Q30 vectors: each term < 2^59, the
     * sums of three < 2^61, then rounded to Q(30 - e), e the least shift
     * that brings the largest corner (2n - 1) s below 2^17 (so < 2^49, and
     * e = 0 - no rounding - for the old integer spacings up to 16). */
    for (a = 0; a < 3u; ++a) {
        uint32_t corner = (2u * (uint32_t)nn[a] - 1u) * (uint32_t)sp[a]; /* < 2^29: 32-bit */
        while ((corner >> e) > ((uint32_t)1 << 17))
            e++;
    }
    for (a = 0; a < 3u; ++a) {
        int32_t lo = -sp[a], hi = (2 * nn[a] - 1) * sp[a]; /* widening 32 x 32 -> 64-bit products */
        int64_t x1 = (int64_t)lo * r[a], x2 = (int64_t)hi * r[a], y1 = (int64_t)lo * u[a], y2 = (int64_t)hi * u[a];
        xmax += x1 > x2 ? x1 : x2;
        xmin += x1 > x2 ? x2 : x1;
        ymax += y1 > y2 ? y1 : y2;
        ymin += y1 > y2 ? y2 : y1;
    }
    if (e != 0u) {
        xmax = mul_shift(xmax, 1, e);
        xmin = mul_shift(xmin, 1, e);
        ymax = mul_shift(ymax, 1, e);
        ymin = mul_shift(ymin, 1, e);
    }
    dx = xmax - xmin;
    dy = ymax - ymin;
    VSH_ASSERT(dx > 0 && dy > 0);
    /* World units per output pixel: the larger of the two fits, extent / size
     * = d / (2 size) * 2^(e - 30), in Q(40 - e): d 2^9 / size < 2^58. */
    if (dx * (int64_t)p->height >= dy * (int64_t)p->width)
        lambda = div_round(dx * 512, (int64_t)p->width);
    else
        lambda = div_round(dy * 512, (int64_t)p->height);
    /* Screen position of pixel (0, 0)'s centre, Q(32 - e): the box centre
     * (max + min) / 2 of doubled Q(30 - e) coordinates is max + min in
     * Q(32 - e); then (1/2 - W/2) lambda right and (H/2 - 1/2) lambda up
     * (Q(40 - e) * int >> 9). */
    x0 = xmax + xmin + mul_shift(1 - (int64_t)p->width, lambda, 9u);
    y0 = ymax + ymin + mul_shift((int64_t)p->height - 1, lambda, 9u);

    /* Inverse of (u - t_i, v - t_j) -> screen: with M = [s_i r_i  s_j r_j;
     * s_i u_i  s_j u_j] and delta = r_i u_j - r_j u_i (= -+f_k, |.| >= 1/sqrt(513)
     * since axis k is principal), u - t_i = (u_j X - r_j Y) / (s_i delta) and
     * v - t_j = (r_i Y - u_i X) / (s_j delta).  Coefficients Q46 index units
     * per world unit: |Q30 component| 2^46 / (s delta) with s delta >= 2^25
     * (denominator < 2^46), so |.| < 2^52; their sign is taken apart. */
    delta = cross_q30(r[i], u[j], r[j], u[i]);
    VSH_ASSERT(delta != 0);
    di = (int64_t)sp[i] * (delta < 0 ? -(int64_t)delta : delta);
    dj = (int64_t)sp[j] * (delta < 0 ? -(int64_t)delta : delta);
    a_ux = with_sign(udiv_shifted_round(mag64(u[j]), 46u, (uint64_t)di), (u[j] < 0) != (delta < 0));
    a_uy = with_sign(udiv_shifted_round(mag64(r[j]), 46u, (uint64_t)di), (r[j] > 0) != (delta < 0));
    a_vx = with_sign(udiv_shifted_round(mag64(u[i]), 46u, (uint64_t)dj), (u[i] > 0) != (delta < 0));
    a_vy = with_sign(udiv_shifted_round(mag64(r[i]), 46u, (uint64_t)dj), (r[i] < 0) != (delta < 0));
    /* Q46 * Q(40 - e) >> (62 - e) = Q24 per pixel; screen Y grows upwards,
     * rows down. */
    view->warp_du_dx = mul_shift(a_ux, lambda, 62u - e);
    view->warp_dv_dx = mul_shift(a_vx, lambda, 62u - e);
    view->warp_du_dy = -mul_shift(a_uy, lambda, 62u - e);
    view->warp_dv_dy = -mul_shift(a_vy, lambda, 62u - e);
    /* Q46 * Q(32 - e) >> (54 - e) = Q24, plus t (Q16 * 2^8). */
    ti = (int64_t)view->trans_i * 256;
    tj = (int64_t)view->trans_j * 256;
    view->warp_u0 = ti + mul_shift(a_ux, x0, 54u - e) + mul_shift(a_uy, y0, 54u - e);
    view->warp_v0 = tj + mul_shift(a_vx, x0, 54u - e) + mul_shift(a_vy, y0, 54u - e);

    view->width = p->width;
    view->height = p->height;
    view->ert_threshold = p->ert_threshold;
    return VSH_OK;
}

size_t vshi_render_bytes(uint32_t w, uint32_t h, uint32_t ni, uint32_t nj, size_t *inter_bytes)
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

vsh_status vshi_render_image_check(const vsh_render_view *v, const void *workspace, size_t workspace_bytes,
                                   const uint8_t *image, size_t image_bytes)
{
    if (v == NULL || image == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(v))
        return VSH_ERR_RANGE;
    if (image_bytes / 3u / v->width < v->height) /* before the work, not after */
        return VSH_ERR_SIZE;
    if (workspace != NULL && vshi_bytes_overlap(workspace, workspace_bytes, image, image_bytes))
        return VSH_ERR_RANGE;
    return VSH_OK;
}

vsh_status vshi_workspace_check(size_t need, const void *workspace, size_t workspace_bytes)
{
    if (need == 0u)
        return VSH_ERR_OVERFLOW;
    if (workspace_bytes < need)
        return VSH_ERR_SIZE;
    if (!VSH_IS_ALIGNED(workspace, 4))
        return VSH_ERR_ALIGN;
    return VSH_OK;
}

int vshi_render_view_ok(const vsh_render_view *v)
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
    {
        /* The slice axes are the two others, i first, as vsh_render_view_init sets them. */
        uint32_t si, sj;
        slice_axes((uint32_t)v->axis, &si, &sj);
        if ((uint32_t)v->axis_i != si || (uint32_t)v->axis_j != sj)
            return 0;
    }
    {
        /* The warp (Q24, render_warp.c): u = u0 + py du_dy + px du_dx in int64.  Positions
         * within 2^50 and steps within 2^49 (2^25 intermediate pixels per output pixel, which
         * a spacing ratio up to 65535 can need) keep |u| below 2^50 + 2 * 4096 * 2^49 < 2^63:
         * no sum can overflow. */
        const int64_t pos_max = (int64_t)1 << 50, step_max = (int64_t)1 << 49;
        if (v->warp_u0 < -pos_max || v->warp_u0 > pos_max || v->warp_v0 < -pos_max || v->warp_v0 > pos_max)
            return 0;
        if (v->warp_du_dx < -step_max || v->warp_du_dx > step_max || v->warp_dv_dx < -step_max
            || v->warp_dv_dx > step_max || v->warp_du_dy < -step_max || v->warp_du_dy > step_max
            || v->warp_dv_dy < -step_max || v->warp_dv_dy > step_max)
            return 0;
    }
    return 1;
}

vsh_status vsh_render_workspace_size(const vsh_render_view *view, size_t *bytes)
{
    size_t n;
    if (view == NULL || bytes == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(view))
        return VSH_ERR_RANGE;
    n = vshi_render_bytes(view->inter_w, view->inter_h, view->ni, view->nj, NULL);
    if (n == 0u)
        return VSH_ERR_OVERFLOW;
    *bytes = n;
    return VSH_OK;
}

vsh_status vsh_render_workspace_bound(uint32_t nx, uint32_t ny, uint32_t nz, size_t *bytes)
{
    uint32_t n[3], k;
    size_t most = 0;
    if (bytes == NULL)
        return VSH_ERR_NULL;
    if (!dim_ok(nx) || !dim_ok(ny) || !dim_ok(nz))
        return VSH_ERR_RANGE;
    n[0] = nx;
    n[1] = ny;
    n[2] = nz;
    for (k = 0; k < 3u; ++k) {
        uint32_t i, j;
        size_t b;
        slice_axes(k, &i, &j);
        /* |shear| <= 1: at most ni + nk by nj + nk (inter_extent with s = 1) */
        b = vshi_render_bytes(n[i] + n[k], n[j] + n[k], n[i], n[j], NULL);
        if (b == 0u)
            return VSH_ERR_OVERFLOW;
        if (b > most)
            most = b;
    }
    *bytes = most;
    return VSH_OK;
}

vsh_status vsh_render_image_size(const vsh_render_view *view, size_t *bytes)
{
    if (view == NULL || bytes == NULL)
        return VSH_ERR_NULL;
    if (!vshi_render_view_ok(view))
        return VSH_ERR_RANGE;
    if ((size_t)view->height > SIZE_MAX / 3u / view->width)
        return VSH_ERR_OVERFLOW;
    *bytes = (size_t)view->width * view->height * 3u;
    return VSH_OK;
}
