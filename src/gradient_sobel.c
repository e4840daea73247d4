/* gradient_sobel.c - the 3x3x3 Sobel gradient, the option beside central differences (normalize.h). */
#include "volshade/normalize.h"
#include "internal.h"
#include "normalize_internal.h"

/* The three taps of one axis at position a of size n, clamped to the volume:
 * lo, mid, hi as sample offsets in units of the axis' stride, and how much
 * the difference f(hi) - f(lo) must be multiplied by to be the doubled
 * derivative (1 inside, 2 at a border where the step is one-sided, 0 for an
 * axis of one sample, where lo = hi anyway). */
typedef struct taps {
    int32_t lo, hi;
    int32_t doubling;
} taps;

static taps axis_taps(uint32_t a, uint32_t n)
{
    taps t;
    t.lo = a > 0u ? -1 : 0;
    t.hi = a + 1u < n ? 1 : 0;
    t.doubling = t.hi - t.lo == 2 ? 1 : t.hi - t.lo == 1 ? 2 : 0;
    return t;
}

/* w * s / 16 rounded (halves towards +infinity), without forming w * s:
 * s = 16 q + r with 0 <= r < 16, so w s / 16 = w q + w r / 16 exactly, and
 * floor(w s / 16 + 1/2) = w q + floor((w r + 8) / 16).  |s| < 2^21 and
 * w <= 2^12 (normalize.h) bound the result by 2^29 + 2^12 < 2^30. */
static int32_t weighted_sixteenth(uint16_t w, int32_t s)
{
    const int32_t q = s >= 0 ? s / 16 : -((15 - s) / 16); /* floor(s / 16) */
    const int32_t r = s - 16 * q;
    return (int32_t)w * q + (((int32_t)w * r + 8) >> 4);
}

/* The 3x3x3 Sobel gradient of normalize.h at (x, y, z), unchecked.
 *
 * Along axis a: the doubled difference across a, f(+1) - f(-1) (one-sided
 * and doubled at a border, as the central difference), at each of the 3 x 3
 * positions of the other two axes, summed with the smoothing weights
 * (1, 2, 1) x (1, 2, 1) (total 16), divided by 16: for a linear field it
 * equals the central difference.  Samples beyond a border are the border's
 * own (clamped).  Q8 like vsh_gradient: g_a = round(w_a * S_a / 16).
 * Bound: |f(+1) - f(-1)| <= 65535, doubled at a border <= 2^17, times the
 * weights' total 16: |S_a| < 2^21. */
void vshi_sobel_gradient_at(const vsh_volume *v, const uint16_t w[3], uint32_t x, uint32_t y, uint32_t z,
                            int32_t g[3])
{
    static const int32_t smooth[3] = {1, 2, 1};
    const ptrdiff_t sy = (ptrdiff_t)v->nx, sz = (ptrdiff_t)v->nx * (ptrdiff_t)v->ny;
    const size_t centre = (size_t)z * (size_t)sz + (size_t)y * (size_t)sy + x;
    const taps tx = axis_taps(x, v->nx), ty = axis_taps(y, v->ny), tz = axis_taps(z, v->nz);
    const int32_t ox[3] = {tx.lo, 0, tx.hi}, oy[3] = {ty.lo, 0, ty.hi}, oz[3] = {tz.lo, 0, tz.hi};
    int32_t f[3][3][3]; /* f[k][j][i]: z tap k, y tap j, x tap i */
    int32_t sx = 0, syy = 0, szz = 0;
    int i, j, k;
    for (k = 0; k < 3; ++k)
        for (j = 0; j < 3; ++j)
            for (i = 0; i < 3; ++i)
                f[k][j][i] = vshi_sample(v, (size_t)((ptrdiff_t)centre + oz[k] * sz + oy[j] * sy + ox[i]));
    for (k = 0; k < 3; ++k)
        for (j = 0; j < 3; ++j) {
            const int32_t s = smooth[k] * smooth[j];
            sx += s * (f[k][j][2] - f[k][j][0]);  /* x across, smoothed over (y, z) = (j, k) */
            syy += s * (f[k][2][j] - f[k][0][j]); /* y across, smoothed over (x, z) = (j, k) */
            szz += s * (f[2][k][j] - f[0][k][j]); /* z across, smoothed over (x, y) = (j, k) */
        }
    g[0] = weighted_sixteenth(w[0], sx * tx.doubling);
    g[1] = weighted_sixteenth(w[1], syy * ty.doubling);
    g[2] = weighted_sixteenth(w[2], szz * tz.doubling);
}
