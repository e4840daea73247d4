/* test_normalize.c - preprocessing: gradient, encoders (integer vs float vs double), sphere normals, classification, sizes. */
#include "support/fixture.h"
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/oracle.h"
#include "volshade.h"
#include "volshade/host.h"

/* The integer encoder's allowed precision at a decision boundary, in code
 * steps (as in test_light.c: 8 guard bits below the 8-bit code). */
#define TAU (1.0 / 256.0)
/* The float encoder works in double: its angle error is a few ulp of pi, at
 * most ~1e-13 code steps even next to the poles (acos-style loss is at worst
 * 1e-16 / sin(u)); 1e-9 steps leaves three orders of margin. */
#define FLOAT_TAU 1e-9

/* ---- encoders ------------------------------------------------------------- */

typedef struct enc_stats {
    tu_tally t;
    long n, same_all, int_vs_exact_dir, int_dir_ties, int_vs_exact_mag;
    double worst_int_dir_margin, worst_int_mag_margin;
} enc_stats;

static double mag_tie_margin(const int32_t g[3], uint32_t shift)
{
    double len = sqrt((double)g[0] * g[0] + (double)g[1] * g[1] + (double)g[2] * g[2]);
    double v = ldexp(len, -(int)(shift + 1u));
    if (v >= 255.5 + 1.0) return INFINITY; /* saturated well clear of 255 */
    return or_tie_distance(v);
}

static void check_gradient(enc_stats *s, int32_t gx, int32_t gy, int32_t gz, uint32_t shift)
{
    int32_t g[3] = {gx, gy, gz};
    uint32_t mi = 999, pi = 999, ti = 999, mf = 999, pf = 999, tf = 999;
    vsh_status si = vsh_encode_gradient(g, shift, &mi, &pi, &ti);
    vsh_status sf = vsh_encode_gradient_float(g, shift, &mf, &pf, &tf);
    TU_CHECK(&s->t, si == VSH_OK && sf == VSH_OK, "g=(%d,%d,%d) s=%u: status %d / %d", gx, gy, gz, shift, si, sf);
    if (si != VSH_OK || sf != VSH_OK) return;
    s->n++;
    int zero = gx == 0 && gy == 0 && gz == 0;
    if (zero) {
        TU_CHECK(&s->t, mi == 0 && pi == 0 && ti == 0, "zero gradient int: (%u,%u,%u)", mi, pi, ti);
        TU_CHECK(&s->t, mf == 0 && pf == 0 && tf == 0, "zero gradient float: (%u,%u,%u)", mf, pf, tf);
        return;
    }
    TU_CHECK(&s->t, pi <= 255 && ti <= 255 && mi >= 1 && mi <= 255, "g=(%d,%d,%d) s=%u int codes (%u,%u,%u)", gx, gy,
             gz, shift, mi, pi, ti);
    TU_CHECK(&s->t, mf >= 1 && mf <= 255, "g=(%d,%d,%d) s=%u float magnitude %u", gx, gy, gz, shift, mf);
    /* int vs float: normalize.h's contract, one code (theta circular) */
    TU_CHECK(&s->t, or_phi_diff(pi, pf) <= 1 && or_theta_diff(ti, tf) <= 1 && or_phi_diff(mi, mf) <= 1,
             "g=(%d,%d,%d) s=%u: int (%u,%u,%u) float (%u,%u,%u)", gx, gy, gz, shift, mi, pi, ti, mf, pf, tf);
    if (mi == mf && pi == pf && ti == tf) s->same_all++;
    /* float vs the exact codes: voxel.h's definition, to double precision */
    or_code c;
    or_encode_int(gx, gy, gz, &c);
    uint32_t alt;
    uint32_t mexact = or_magnitude_code(g, shift, &alt);
    TU_CHECK(&s->t, pf == c.phi || c.phi_margin <= FLOAT_TAU, "g=(%d,%d,%d): float phi %u, exact %u (pos %.12f)", gx,
             gy, gz, pf, c.phi, c.phi_pos);
    TU_CHECK(&s->t, c.theta_free || tf == c.theta || c.theta_margin <= FLOAT_TAU,
             "g=(%d,%d,%d): float theta %u, exact %u (pos %.12f)", gx, gy, gz, tf, c.theta, c.theta_pos);
    TU_CHECK(&s->t, mf == mexact || mf == alt, "g=(%d,%d,%d) s=%u: float magnitude %u, exact %u", gx, gy, gz, shift,
             mf, mexact);
    /* int vs the exact codes: the magnitude within TAU of a tie (asserted),
     * the angles reported (test_light.c asserts the same encoder strictly) */
    if (mi != mexact && mi != alt) {
        s->int_vs_exact_mag++;
        double mm = mag_tie_margin(g, shift);
        if (mm > s->worst_int_mag_margin) s->worst_int_mag_margin = mm;
        TU_CHECK(&s->t, or_phi_diff(mi, mexact) <= 1 && mm <= TAU,
                 "g=(%d,%d,%d) s=%u: int magnitude %u, exact %u (%.3g from the tie)", gx, gy, gz, shift, mi, mexact,
                 mm);
    }
    int pbad = pi != c.phi, tbad = !c.theta_free && ti != c.theta;
    if (pbad || tbad) {
        s->int_vs_exact_dir++;
        double m = 0.0;
        if (pbad) m = c.phi_margin;
        if (tbad && c.theta_margin > m) m = c.theta_margin;
        if (isinf(m)) s->int_dir_ties++;
        else if (m > s->worst_int_dir_margin) s->worst_int_dir_margin = m;
    }
}

static void enc_init(enc_stats *s, const char *what)
{
    memset(s, 0, sizeof *s);
    tu_tally_init(&s->t, what);
}

static void enc_done(enc_stats *s)
{
    printf("  %ld gradients: int and float codes identical for %.4f%%\n", s->n, 100.0 * (double)s->same_all / (double)s->n);
    printf("  int angle codes differing from the exact coding: %ld (%ld at exact ties; worst non-tie margin %.3g steps)\n",
           s->int_vs_exact_dir, s->int_dir_ties, s->worst_int_dir_margin);
    printf("  int magnitude codes differing from the exact round: %ld (worst distance from the tie %.3g)\n",
           s->int_vs_exact_mag, s->worst_int_mag_margin);
    tu_tally_done(&s->t);
}

static void test_encode_random(void **state)
{
    (void)state;
    enc_stats s;
    enc_init(&s, "encode_gradient: int ~ float ~ exact, random gradients");
    tu_rng r;
    tu_seed(&r, 0x656E63u);
    static const int32_t ranges[] = {1 << 25, 1 << 20, 65535, 510, 16, 2};
    static const uint32_t shifts[] = {0, 1, 4, 9, 17, 24};
    for (unsigned ri = 0; ri < 6; ri++) {
        for (int i = 0; i < 150000; i++) {
            int32_t a = ranges[ri];
            check_gradient(&s, tu_range(&r, -a, a), tu_range(&r, -a, a), tu_range(&r, -a, a), shifts[tu_below(&r, 6)]);
        }
    }
    enc_done(&s);
}

static void test_encode_edges(void **state)
{
    (void)state;
    enc_stats s;
    enc_init(&s, "encode_gradient: axes, 1-LSB and 2^25 components");
    const int32_t M = 1 << 25;
    static const uint32_t shifts[] = {0, 3, 24};
    for (unsigned si = 0; si < 3; si++) {
        uint32_t sh = shifts[si];
        /* every vector with components in {-1, 0, 1}, {-M, 0, M}, and mixes of tiny and huge */
        static const int32_t small[] = {-1, 0, 1};
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                for (int c = 0; c < 3; c++) {
                    check_gradient(&s, small[a], small[b], small[c], sh);
                    check_gradient(&s, small[a] * M, small[b] * M, small[c] * M, sh);
                    check_gradient(&s, small[a] * M, small[b], small[c] * M, sh);
                    check_gradient(&s, small[a], small[b] * M, small[c], sh);
                    check_gradient(&s, small[a] * (M - 1), small[b] * 2, small[c] * 3, sh);
                }
        for (int32_t v = 1; v <= M; v *= 2) {
            check_gradient(&s, v, 0, 0, sh);
            check_gradient(&s, 0, -v, 0, sh);
            check_gradient(&s, 0, 0, v, sh);
            check_gradient(&s, 0, 0, -v, sh);
            check_gradient(&s, v, 1, 0, sh);
            check_gradient(&s, 1, 1, v, sh);
            check_gradient(&s, -v, 0, 1, sh);
        }
    }
    enc_done(&s);
}

static void test_encode_rules(void **state)
{
    (void)state;
    uint32_t m, p, t;
    int32_t zero[3] = {0, 0, 0};
    for (uint32_t sh = 0; sh <= 24u; sh++) {
        m = p = t = 7;
        assert_int_equal(vsh_encode_gradient(zero, sh, &m, &p, &t), VSH_OK);
        assert_true(m == 0 && p == 0 && t == 0);
        m = p = t = 7;
        assert_int_equal(vsh_encode_gradient_float(zero, sh, &m, &p, &t), VSH_OK);
        assert_true(m == 0 && p == 0 && t == 0);
    }
    /* smallest non-zero gradient with the largest shift: 1 / 2^25 rounds to 0, coded 1 */
    int32_t tiny[3] = {1, 0, 0};
    assert_int_equal(vsh_encode_gradient(tiny, 24, &m, &p, &t), VSH_OK);
    assert_int_equal(m, 1);
    assert_int_equal(vsh_encode_gradient_float(tiny, 24, &m, &p, &t), VSH_OK);
    assert_int_equal(m, 1);
    /* saturation */
    int32_t huge[3] = {1 << 25, 1 << 25, 1 << 25};
    assert_int_equal(vsh_encode_gradient(huge, 0, &m, &p, &t), VSH_OK);
    assert_int_equal(m, 255);
    assert_int_equal(vsh_encode_gradient_float(huge, 0, &m, &p, &t), VSH_OK);
    assert_int_equal(m, 255);
    /* |g| = 2^25: with shift 24 the code is exactly 1; |g| = 2^25 sqrt(3) -> 2 */
    int32_t ax[3] = {0, 0, -(1 << 25)};
    assert_int_equal(vsh_encode_gradient(ax, 24, &m, &p, &t), VSH_OK);
    assert_int_equal(m, 1);
    assert_int_equal(p, 255);
    assert_int_equal(vsh_encode_gradient(huge, 24, &m, &p, &t), VSH_OK);
    assert_int_equal(m, 2);
    /* an exact code: |g| = 2 * 100 * 2^3 -> 100 with shift 3 */
    int32_t g100[3] = {960, 0, 1280}; /* |g| = 1600 */
    assert_int_equal(vsh_encode_gradient(g100, 3, &m, &p, &t), VSH_OK);
    assert_int_equal(m, 100);
    assert_int_equal(vsh_encode_gradient_float(g100, 3, &m, &p, &t), VSH_OK);
    assert_int_equal(m, 100);
    /* range */
    int32_t over[3] = {(1 << 25) + 1, 0, 0};
    assert_int_equal(vsh_encode_gradient(over, 0, &m, &p, &t), VSH_ERR_RANGE);
    int32_t under[3] = {0, 0, INT32_MIN};
    assert_int_equal(vsh_encode_gradient(under, 0, &m, &p, &t), VSH_ERR_RANGE);
    assert_int_equal(vsh_encode_gradient(tiny, 25, &m, &p, &t), VSH_ERR_RANGE);
    assert_int_equal(vsh_encode_gradient(NULL, 0, &m, &p, &t), VSH_ERR_NULL);
    assert_int_equal(vsh_encode_gradient(tiny, 0, NULL, &p, &t), VSH_ERR_NULL);
    assert_int_equal(vsh_encode_gradient(tiny, 0, &m, NULL, &t), VSH_ERR_NULL);
    assert_int_equal(vsh_encode_gradient(tiny, 0, &m, &p, NULL), VSH_ERR_NULL);
    assert_true(vsh_encode_gradient_float(NULL, 0, &m, &p, &t) < 0);
    assert_true(vsh_encode_gradient_float(tiny, 0, NULL, &p, &t) < 0);
}

/* ---- volumes -------------------------------------------------------------- */

static int32_t sample(const vsh_volume *v, uint32_t x, uint32_t y, uint32_t z)
{
    size_t i = ((size_t)z * v->ny + y) * v->nx + x;
    switch (v->type) {
    case VSH_SCALAR_U8: return ((const uint8_t *)v->data)[i];
    case VSH_SCALAR_S8: return ((const int8_t *)v->data)[i];
    case VSH_SCALAR_U16: return ((const uint16_t *)v->data)[i];
    case VSH_SCALAR_S16: return ((const int16_t *)v->data)[i];
    }
    return 0;
}

/* normalize.h's gradient, written out: Q8 for UQ8.8 weights. */
static void ref_gradient(const vsh_volume *v, const uint16_t w[3], uint32_t x, uint32_t y, uint32_t z, int32_t g[3])
{
    uint32_t n[3] = {v->nx, v->ny, v->nz};
    uint32_t p[3] = {x, y, z};
    for (int a = 0; a < 3; a++) {
        uint32_t lo[3] = {x, y, z}, hi[3] = {x, y, z};
        int32_t f = 1;
        if (n[a] == 1) {
            g[a] = 0;
            continue;
        }
        if (p[a] == 0) {
            hi[a] = 1;
            f = 2;
        } else if (p[a] == n[a] - 1) {
            lo[a] = p[a] - 1;
            f = 2;
        } else {
            lo[a] = p[a] - 1;
            hi[a] = p[a] + 1;
        }
        g[a] = (int32_t)w[a] * f * (sample(v, hi[0], hi[1], hi[2]) - sample(v, lo[0], lo[1], lo[2]));
    }
}

/* normalize.h's step from the Q8 gradient to the encoder, written out: the
 * least e in 0..8 with mag_shift + 8 - e <= 24 and every |round(g / 2^e)| <= 2^25. */
static uint32_t ref_encoder_input(const int32_t g_q8[3], uint32_t mag_shift, int32_t g[3])
{
    for (uint32_t e = 0; e <= 8u; e++) {
        int fits = mag_shift + 8u - e <= 24u;
        for (int a = 0; a < 3; a++) {
            double q = fabs((double)g_q8[a]) / (double)(1u << e);
            double m = floor(q + 0.5); /* halves away from zero */
            g[a] = (int32_t)(g_q8[a] < 0 ? -m : m);
            if (m > 33554432.0) fits = 0;
        }
        if (fits) return mag_shift + 8u - e;
    }
    fail_msg("no shift fits");
    return 0;
}

/* A weight: a whole number 1..16 (a multiple of 256) or any UQ8.8 value 1..4096. */
static uint16_t random_weight(tu_rng *r)
{
    return tu_below(r, 2) ? (uint16_t)(256u * (1u + tu_below(r, 16))) : (uint16_t)(1u + tu_below(r, 4096));
}

static int32_t type_min(vsh_scalar t)
{
    return t == VSH_SCALAR_S8 ? -128 : t == VSH_SCALAR_S16 ? -32768 : 0;
}

static unsigned type_bits(vsh_scalar t)
{
    return (t == VSH_SCALAR_U8 || t == VSH_SCALAR_S8) ? 8u : 16u;
}

static void *random_volume(tu_rng *r, vsh_scalar type, uint32_t nx, uint32_t ny, uint32_t nz, vsh_volume *v)
{
    size_t n = (size_t)nx * ny * nz;
    unsigned bits = type_bits(type);
    void *d = tu_alloc(n * (bits / 8u));
    int32_t lo = type_min(type), hi = lo + (1 << bits) - 1;
    for (size_t i = 0; i < n; i++) {
        int32_t val = tu_range(r, lo, hi);
        if (i % 7 == 0) val = (i % 14 == 0) ? lo : hi;
        switch (type) {
        case VSH_SCALAR_U8: ((uint8_t *)d)[i] = (uint8_t)val; break;
        case VSH_SCALAR_S8: ((int8_t *)d)[i] = (int8_t)val; break;
        case VSH_SCALAR_U16: ((uint16_t *)d)[i] = (uint16_t)val; break;
        case VSH_SCALAR_S16: ((int16_t *)d)[i] = (int16_t)val; break;
        }
    }
    v->data = d;
    v->type = type;
    v->nx = nx;
    v->ny = ny;
    v->nz = nz;
    return d;
}

static uint8_t *make_classify(vsh_scalar type, uint32_t shift, size_t *len)
{
    size_t n = fx_classify_map_length(type, shift);
    assert_true(n > 0);
    uint8_t *m = tu_alloc(n);
    for (size_t i = 0; i < n; i++) m[i] = (uint8_t)((i * 167u + 13u) ^ (i >> 8));
    if (len) *len = n;
    return m;
}

static const vsh_scalar all_types[4] = {VSH_SCALAR_U8, VSH_SCALAR_S8, VSH_SCALAR_U16, VSH_SCALAR_S16};
static const uint32_t dims[][3] = {{7, 5, 4}, {1, 1, 1}, {1, 5, 4}, {7, 1, 4}, {7, 5, 1}, {2, 2, 2}, {2, 1, 3}, {3, 2, 1}};
#define N_DIMS (sizeof dims / sizeof dims[0])

/* vsh_gradient exactly as normalize.h defines it, every voxel incl. borders,
 * size-1 and size-2 axes, every type, random weights. */
static void test_gradient_exact(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "vsh_gradient == central/one-sided differences");
    tu_rng r;
    tu_seed(&r, 0x67726164u);
    for (unsigned ti = 0; ti < 4; ti++) {
        for (unsigned di = 0; di < N_DIMS; di++) {
            vsh_volume v;
            void *d = random_volume(&r, all_types[ti], dims[di][0], dims[di][1], dims[di][2], &v);
            uint16_t w[3] = {random_weight(&r), random_weight(&r), VSH_WEIGHT_MAX};
            if (di == 0) w[0] = w[1] = w[2] = VSH_WEIGHT_MAX; /* the extreme weight on extreme values: |g| near 2^29 */
            for (uint32_t z = 0; z < v.nz; z++)
                for (uint32_t y = 0; y < v.ny; y++)
                    for (uint32_t x = 0; x < v.nx; x++) {
                        int32_t g[3] = {7, 7, 7}, e[3];
                        vsh_status st = vsh_gradient(&v, w, x, y, z, g);
                        ref_gradient(&v, w, x, y, z, e);
                        TU_CHECK(&t, st == VSH_OK && g[0] == e[0] && g[1] == e[1] && g[2] == e[2],
                                 "type %d dims %ux%ux%u w=(%u,%u,%u) at (%u,%u,%u): (%d,%d,%d) want (%d,%d,%d) st %d",
                                 all_types[ti], v.nx, v.ny, v.nz, w[0], w[1], w[2], x, y, z, g[0], g[1], g[2], e[0], e[1],
                                 e[2], st);
                    }
            int32_t g[3];
            TU_CHECK(&t, vsh_gradient(&v, w, v.nx, 0, 0, g) < 0, "x out of range accepted");
            TU_CHECK(&t, vsh_gradient(&v, w, 0, v.ny, 0, g) < 0, "y out of range accepted");
            TU_CHECK(&t, vsh_gradient(&v, w, 0, 0, v.nz, g) < 0, "z out of range accepted");
            free(d);
        }
    }
    tu_tally_done(&t);
}

/* ---- the 3x3x3 Sobel filter ------------------------------------------------ */

static uint32_t clamp_index(int64_t a, uint32_t n) { return a < 0 ? 0u : a >= (int64_t)n ? n - 1u : (uint32_t)a; }

/* normalize.h's Sobel gradient in double: at each of the 3 x 3 positions
 * across axis a (clamped to the volume), the doubled difference along a
 * (one-sided and doubled at a border, 0 on an axis of one sample), weighted
 * (1,2,1) x (1,2,1), summed, times w_a / 16, rounded half up. */
static void ref_sobel(const vsh_volume *v, const uint16_t w[3], uint32_t x, uint32_t y, uint32_t z, int32_t g[3])
{
    const uint32_t n[3] = {v->nx, v->ny, v->nz};
    const int64_t p[3] = {x, y, z};
    const double smooth[3] = {1.0, 2.0, 1.0};
    for (int a = 0; a < 3; a++) {
        int b = (a + 1) % 3, c = (a + 2) % 3;
        double sum = 0.0;
        for (int j = -1; j <= 1; j++)
            for (int k = -1; k <= 1; k++) {
                uint32_t lo[3], hi[3];
                lo[b] = hi[b] = clamp_index(p[b] + j, n[b]);
                lo[c] = hi[c] = clamp_index(p[c] + k, n[c]);
                lo[a] = clamp_index(p[a] - 1, n[a]);
                hi[a] = clamp_index(p[a] + 1, n[a]);
                double d = (double)sample(v, hi[0], hi[1], hi[2]) - (double)sample(v, lo[0], lo[1], lo[2]);
                if (hi[a] - lo[a] == 1u) d *= 2.0; /* one-sided at a border */
                sum += smooth[j + 1] * smooth[k + 1] * d;
            }
        g[a] = (int32_t)floor((double)w[a] * sum / 16.0 + 0.5);
    }
}

/* vsh_gradient_filtered(SOBEL) against the double reference at every voxel,
 * borders and size-1 / size-2 axes, every type, random and extreme weights;
 * CENTRAL is vsh_gradient; an unknown filter is refused. */
static void test_sobel_exact(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "vsh_gradient_filtered(SOBEL) == double reference");
    tu_rng r;
    tu_seed(&r, 0x736f6265u);
    long checked = 0;
    for (unsigned ti = 0; ti < 4; ti++) {
        for (unsigned di = 0; di < N_DIMS; di++) {
            vsh_volume v;
            void *d = random_volume(&r, all_types[ti], dims[di][0], dims[di][1], dims[di][2], &v);
            uint16_t w[3] = {random_weight(&r), random_weight(&r), random_weight(&r)};
            if (di == 0) w[0] = w[1] = w[2] = VSH_WEIGHT_MAX; /* extreme weights on extreme values */
            for (uint32_t z = 0; z < v.nz; z++)
                for (uint32_t y = 0; y < v.ny; y++)
                    for (uint32_t x = 0; x < v.nx; x++) {
                        int32_t g[3] = {7, 7, 7}, e[3], c[3], cr[3];
                        vsh_status st = vsh_gradient_filtered(&v, w, VSH_GRADIENT_SOBEL, x, y, z, g);
                        ref_sobel(&v, w, x, y, z, e);
                        TU_CHECK(&t, st == VSH_OK && g[0] == e[0] && g[1] == e[1] && g[2] == e[2],
                                 "type %d dims %ux%ux%u w=(%u,%u,%u) at (%u,%u,%u): (%d,%d,%d) want (%d,%d,%d) st %d",
                                 all_types[ti], v.nx, v.ny, v.nz, w[0], w[1], w[2], x, y, z, g[0], g[1], g[2], e[0],
                                 e[1], e[2], st);
                        st = vsh_gradient_filtered(&v, w, VSH_GRADIENT_CENTRAL, x, y, z, c);
                        ref_gradient(&v, w, x, y, z, cr);
                        TU_CHECK(&t, st == VSH_OK && c[0] == cr[0] && c[1] == cr[1] && c[2] == cr[2],
                                 "CENTRAL differs from vsh_gradient at (%u,%u,%u)", x, y, z);
                        checked++;
                    }
            int32_t g[3] = {7, 7, 7};
            TU_CHECK(&t, vsh_gradient_filtered(&v, w, (vsh_gradient_filter)2, 0, 0, 0, g) == VSH_ERR_RANGE
                             && g[0] == 7 && g[1] == 7 && g[2] == 7,
                     "unknown filter accepted or wrote");
            TU_CHECK(&t, vsh_gradient_filtered(&v, w, VSH_GRADIENT_SOBEL, v.nx, 0, 0, g) == VSH_ERR_RANGE,
                     "x out of range accepted");
            free(d);
        }
    }
    print_message("%ld voxels checked\n", checked);
    tu_tally_done(&t);
}

/* On a linear field the Sobel filter is the central difference inside the
 * volume; on a noisy plane it is closer to the true gradient. */
static void test_sobel_linear_and_noise(void **state)
{
    (void)state;
    enum { N = 12 };
    static uint16_t lin[N * N * N], noisy[N * N * N];
    tu_rng r;
    tu_seed(&r, 0x6e6f6973u);
    for (uint32_t z = 0; z < N; z++)
        for (uint32_t y = 0; y < N; y++)
            for (uint32_t x = 0; x < N; x++) {
                size_t i = ((size_t)z * N + y) * N + x;
                lin[i] = (uint16_t)(1000u + 37u * x + 101u * y + 5u * z);
                noisy[i] = (uint16_t)((int32_t)lin[i] + tu_range(&r, -20, 20));
            }
    vsh_volume vl = {lin, VSH_SCALAR_U16, N, N, N}, vn = {noisy, VSH_SCALAR_U16, N, N, N};
    const uint16_t w[3] = {256, 256, 256};
    double err_central = 0.0, err_sobel = 0.0;
    for (uint32_t z = 1; z + 1 < N; z++)
        for (uint32_t y = 1; y + 1 < N; y++)
            for (uint32_t x = 1; x + 1 < N; x++) {
                int32_t gs[3], gc[3];
                assert_int_equal(vsh_gradient_filtered(&vl, w, VSH_GRADIENT_SOBEL, x, y, z, gs), VSH_OK);
                assert_int_equal(vsh_gradient(&vl, w, x, y, z, gc), VSH_OK);
                assert_int_equal(gs[0], gc[0]);
                assert_int_equal(gs[1], gc[1]);
                assert_int_equal(gs[2], gc[2]);
                assert_int_equal(gs[0], 2 * 37 * 256);
                assert_int_equal(vsh_gradient_filtered(&vn, w, VSH_GRADIENT_SOBEL, x, y, z, gs), VSH_OK);
                assert_int_equal(vsh_gradient(&vn, w, x, y, z, gc), VSH_OK);
                const double truth[3] = {2 * 37 * 256, 2 * 101 * 256, 2 * 5 * 256};
                for (int a = 0; a < 3; a++) {
                    err_central += (gc[a] - truth[a]) * (gc[a] - truth[a]);
                    err_sobel += (gs[a] - truth[a]) * (gs[a] - truth[a]);
                }
            }
    print_message("noise +-20 on a plane: gradient RMS error central %.1f, Sobel %.1f (Q8)\n",
                  sqrt(err_central / (3.0 * 1000)), sqrt(err_sobel / (3.0 * 1000)));
    assert_true(err_sobel < 0.5 * err_central);
}

/* vsh_normalize_filtered(SOBEL) words = the reference gradient encoded by
 * the public steps; slabs of any size with their halo give the same words;
 * CENTRAL gives vsh_normalize's words; bad filters write nothing. */
static void test_sobel_normalize_and_slabs(void **state)
{
    (void)state;
    tu_rng r;
    tu_seed(&r, 0x736c6162u);
    for (unsigned ti = 0; ti < 4; ti++) {
        vsh_volume v;
        void *d = random_volume(&r, all_types[ti], 6, 5, 7, &v);
        size_t len, n = 6 * 5 * 7;
        uint8_t *map = make_classify(v.type, 2, &len);
        vsh_normalize_params p = {map, 2, {256, 512, 300}, 3};
        uint32_t *whole = tu_alloc(n * 4), *central = tu_alloc(n * 4), *plain = tu_alloc(n * 4), *part = tu_alloc(n * 4);
        assert_int_equal(vsh_normalize_filtered(&v, &p, VSH_GRADIENT_SOBEL, whole, n), VSH_OK);
        assert_int_equal(vsh_normalize_filtered(&v, &p, VSH_GRADIENT_CENTRAL, central, n), VSH_OK);
        assert_int_equal(vsh_normalize(&v, &p, plain, n), VSH_OK);
        assert_memory_equal(central, plain, n * 4);
        int differs = 0;
        for (uint32_t z = 0; z < v.nz; z++)
            for (uint32_t y = 0; y < v.ny; y++)
                for (uint32_t x = 0; x < v.nx; x++) {
                    size_t i = ((size_t)z * v.ny + y) * v.nx + x;
                    int32_t gq[3], g[3];
                    uint32_t shift, mag, phi, theta;
                    ref_sobel(&v, p.weight_q8, x, y, z, gq);
                    for (int a = 0; a < 3; a++) gq[a] = -gq[a];
                    assert_int_equal(vsh_gradient_encoder_input(gq, p.mag_shift, g, &shift), VSH_OK);
                    assert_int_equal(vsh_encode_gradient(g, shift, &mag, &phi, &theta), VSH_OK);
                    uint32_t material = map[(uint32_t)(sample(&v, x, y, z) - type_min(v.type)) >> 2];
                    assert_int_equal(whole[i], vsh_voxel_pack(material, mag, phi, theta));
                    differs |= whole[i] != plain[i];
                }
        assert_true(differs);
        for (uint32_t z0 = 0; z0 < v.nz; z0++)
            for (uint32_t z1 = z0 + 1; z1 <= v.nz; z1++) {
                uint32_t w0 = z0 > 0 ? z0 - 1 : 0, w1 = z1 + 1 < v.nz ? z1 + 1 : v.nz;
                size_t slice = (size_t)v.nx * v.ny, bytes = type_bits(v.type) / 8u;
                vsh_volume win = v;
                win.data = (const char *)v.data + (size_t)w0 * slice * bytes;
                win.nz = w1 - w0;
                memset(part, 0xAB, n * 4);
                assert_int_equal(vsh_normalize_slab_filtered(&win, &p, VSH_GRADIENT_SOBEL, z0 - w0, z1 - w0, part, n),
                                 VSH_OK);
                assert_memory_equal(part, whole + (size_t)z0 * slice, (z1 - z0) * slice * 4);
            }
        memset(part, 0xAB, n * 4);
        assert_int_equal(vsh_normalize_filtered(&v, &p, (vsh_gradient_filter)7, part, n), VSH_ERR_RANGE);
        for (size_t i = 0; i < n; i++) assert_int_equal(part[i], 0xABABABABu);
        free(whole);
        free(central);
        free(plain);
        free(part);
        free(map);
        free(d);
    }
}

static void run_normalize(const vsh_volume *v, const vsh_normalize_params *p, uint32_t *out, size_t n, int use_float)
{
    vsh_status st = use_float ? vsh_normalize_float(v, p, out, n) : vsh_normalize(v, p, out, n);
    assert_int_equal(st, VSH_OK);
}

/* Each output word is classify[(value - min) >> shift] and the codes of the
 * normal -g of the exact gradient g (the encoders are checked above); a slab
 * split gives the same words as the whole volume. */
static void test_normalize_words(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "normalize: word = (classify, encode(gradient)); slabs");
    tu_rng r;
    tu_seed(&r, 0x6E6F726Du);
    for (unsigned ti = 0; ti < 4; ti++) {
        unsigned bits = type_bits(all_types[ti]);
        uint32_t shifts[5] = {0, 1, 3, bits - 1u, bits};
        for (unsigned di = 0; di < N_DIMS; di++) {
            vsh_volume v;
            void *d = random_volume(&r, all_types[ti], dims[di][0], dims[di][1], dims[di][2], &v);
            size_t n = (size_t)v.nx * v.ny * v.nz, count = 0;
            assert_int_equal(vsh_volume_voxels(&v, &count), VSH_OK);
            assert_int_equal(count, n);
            uint32_t sh = shifts[di % 5];
            size_t maplen;
            uint8_t *map = make_classify(v.type, sh, &maplen);
            TU_CHECK(&t, maplen == ((size_t)1 << (bits - sh)), "map length %zu for %u bits shift %u", maplen, bits, sh);
            vsh_normalize_params p;
            p.classify = map;
            p.classify_shift = sh;
            p.weight_q8[0] = random_weight(&r);
            p.weight_q8[1] = random_weight(&r);
            p.weight_q8[2] = random_weight(&r);
            p.mag_shift = (uint8_t)tu_below(&r, 25);
            size_t plane = (size_t)v.nx * v.ny;
            uint32_t *out = tu_alloc((n + plane + 4u) * 4u);
            for (int f = 0; f < 2; f++) {
                out[n] = 0xCAFEF00Du;
                run_normalize(&v, &p, out, n, f);
                TU_CHECK(&t, out[n] == 0xCAFEF00Du, "wrote past the output");
                for (uint32_t z = 0; z < v.nz; z++)
                    for (uint32_t y = 0; y < v.ny; y++)
                        for (uint32_t x = 0; x < v.nx; x++) {
                            size_t i = ((size_t)z * v.ny + y) * v.nx + x;
                            int32_t g[3], nrm[3], lib_nrm[3];
                            ref_gradient(&v, p.weight_q8, x, y, z, g);
                            int32_t nrm_q8[3] = {-g[0], -g[1], -g[2]}; /* normalize.h: the normal -grad f is coded */
                            uint32_t m, ph, th, shift = ref_encoder_input(nrm_q8, p.mag_shift, nrm), lib_shift = 99;
                            assert_int_equal(vsh_gradient_encoder_input(nrm_q8, p.mag_shift, lib_nrm, &lib_shift), VSH_OK);
                            TU_CHECK(&t, lib_shift == shift && lib_nrm[0] == nrm[0] && lib_nrm[1] == nrm[1]
                                             && lib_nrm[2] == nrm[2], "encoder input at (%u,%u,%u)", x, y, z);
                            vsh_status st = f ? vsh_encode_gradient_float(nrm, shift, &m, &ph, &th)
                                              : vsh_encode_gradient(nrm, shift, &m, &ph, &th);
                            assert_int_equal(st, VSH_OK);
                            /* whole weights: the codes of the old integer gradient g / 256, mag_shift as given */
                            if (p.weight_q8[0] % 256u == 0 && p.weight_q8[1] % 256u == 0 && p.weight_q8[2] % 256u == 0) {
                                int32_t old_g[3] = {nrm_q8[0] / 256, nrm_q8[1] / 256, nrm_q8[2] / 256};
                                uint32_t om, oph, oth;
                                assert_int_equal(f ? vsh_encode_gradient_float(old_g, p.mag_shift, &om, &oph, &oth)
                                                   : vsh_encode_gradient(old_g, p.mag_shift, &om, &oph, &oth),
                                                 VSH_OK);
                                TU_CHECK(&t, om == m && oph == ph && oth == th,
                                         "whole weights at (%u,%u,%u): codes differ from the integer gradient's", x, y,
                                         z);
                            }
                            uint32_t cls = map[(uint32_t)(sample(&v, x, y, z) - type_min(v.type)) >> sh];
                            uint32_t want = vsh_voxel_pack(cls, m, ph, th);
                            TU_CHECK(&t, out[i] == want, "%s type %d %ux%ux%u at (%u,%u,%u): 0x%08x want 0x%08x",
                                     f ? "float" : "int", v.type, v.nx, v.ny, v.nz, x, y, z, out[i], want);
                        }
            }
            /* slabs: every split point, against the whole-volume words */
            uint32_t *whole = tu_alloc(n * 4u);
            run_normalize(&v, &p, whole, n, 0);
            for (uint32_t z0 = 0; z0 < v.nz; z0++) {
                for (uint32_t z1 = z0 + 1u; z1 <= v.nz; z1++) {
                    size_t cnt = (z1 - z0) * plane;
                    memset(out, 0, cnt * 4u);
                    assert_int_equal(vsh_normalize_slab(&v, &p, z0, z1, out, cnt), VSH_OK);
                    TU_CHECK(&t, memcmp(out, whole + z0 * plane, cnt * 4u) == 0, "slab %u..%u differs", z0, z1);
                    TU_CHECK(&t, vsh_normalize_slab(&v, &p, z0, z1, out, cnt - 1u) == VSH_ERR_SIZE, "slab size");
                }
            }
            TU_CHECK(&t, vsh_normalize_slab(&v, &p, 0, v.nz + 1u, out, n + plane) == VSH_ERR_RANGE, "slab past nz");
            TU_CHECK(&t, vsh_normalize(&v, &p, out, n - 1u) == VSH_ERR_SIZE, "normalize size");
            free(whole);
            free(out);
            free(map);
            free(d);
        }
    }
    tu_tally_done(&t);
}

/* Classification on every type at its extremes: (value - min_of_type) >> shift. */
static void test_classify_indexing(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "classification index (value - min) >> shift, 4 types");
    for (unsigned ti = 0; ti < 4; ti++) {
        vsh_scalar type = all_types[ti];
        unsigned bits = type_bits(type);
        size_t len = 0;
        TU_CHECK(&t, vsh_classify_map_length(type, bits + 1u, &len) == VSH_ERR_RANGE, "length for shift > bits");
        TU_CHECK(&t, vsh_classify_map_length(type, bits, &len) == VSH_OK && len == 1, "length for shift = bits");
        uint32_t nvals = 1u << bits;
        uint32_t nx = nvals < 4096u ? nvals : 4096u;
        for (uint32_t sh = 0; sh <= bits; sh++) {
            size_t len;
            uint8_t *map = make_classify(type, sh, &len);
            TU_CHECK(&t, len == ((size_t)1 << (bits - sh)), "type %d shift %u length %zu", type, sh, len);
            /* 16-bit types: 16 volumes of 4096 values each cover all 65536 */
            for (uint32_t base = 0; base < nvals; base += nx) {
                vsh_volume v = {NULL, type, nx, 1, 1};
                void *d = tu_alloc((size_t)nx * 2u);
                for (uint32_t i = 0; i < nx; i++) {
                    int32_t val = type_min(type) + (int32_t)(base + i);
                    if (bits == 8) ((uint8_t *)d)[i] = (uint8_t)(val & 0xFF);
                    else ((uint16_t *)d)[i] = (uint16_t)(val & 0xFFFF);
                }
                v.data = d;
                vsh_normalize_params p = {map, sh, {256, 256, 256}, 0};
                uint32_t *out = tu_alloc((size_t)nx * 4u);
                assert_int_equal(vsh_normalize(&v, &p, out, nx), VSH_OK);
                for (uint32_t i = 0; i < nx; i++) {
                    uint32_t idx = (base + i) >> sh;
                    TU_CHECK(&t, vsh_voxel_material(out[i]) == map[idx], "type %d shift %u value %d: material %u want %u",
                             type, sh, type_min(type) + (int32_t)(base + i), vsh_voxel_material(out[i]), map[idx]);
                }
                free(out);
                free(d);
            }
            free(map);
        }
    }
    size_t len = 0;
    TU_CHECK(&t, vsh_classify_map_length((vsh_scalar)0, 0, &len) == VSH_ERR_RANGE, "unknown type");
    TU_CHECK(&t, vsh_classify_map_length((vsh_scalar)5, 0, &len) == VSH_ERR_RANGE, "unknown type");
    tu_tally_done(&t);
}

static void test_volume_voxels(void **state)
{
    (void)state;
    static uint8_t dummy[8];
    size_t c = 0;
    vsh_volume v = {dummy, VSH_SCALAR_U8, 2, 2, 2};
    assert_int_equal(vsh_volume_voxels(&v, &c), VSH_OK);
    assert_int_equal(c, 8);
    assert_int_equal(vsh_volume_voxels(NULL, &c), VSH_ERR_NULL);
    assert_int_equal(vsh_volume_voxels(&v, NULL), VSH_ERR_NULL);
    v.nx = 0;
    assert_int_equal(vsh_volume_voxels(&v, &c), VSH_ERR_RANGE);
    v.nx = 2;
    v.ny = 0;
    assert_int_equal(vsh_volume_voxels(&v, &c), VSH_ERR_RANGE);
    v.ny = 2;
    v.nz = 0;
    assert_int_equal(vsh_volume_voxels(&v, &c), VSH_ERR_RANGE);
    v.nz = 2;
    v.type = (vsh_scalar)0;
    assert_int_equal(vsh_volume_voxels(&v, &c), VSH_ERR_RANGE);
    v.type = VSH_SCALAR_S16;
    /* the largest dimensions: 2^96 voxels never fit */
    v.nx = v.ny = v.nz = 0xFFFFFFFFu;
    assert_int_equal(vsh_volume_voxels(&v, &c), VSH_ERR_OVERFLOW);
    /* 65536^3 = 2^48 voxels, 2^50 bytes of words: fits a 64-bit size_t, not a 32-bit one */
    v.nx = v.ny = v.nz = 65536u;
    if (SIZE_MAX > 0xFFFFFFFFu) {
        assert_int_equal(vsh_volume_voxels(&v, &c), VSH_OK);
        assert_true(c == (size_t)1 << 48);
        /* the byte count of the words is what overflows here: 2^62 voxels * 4 */
        v.nx = 0x80000000u;
        v.ny = 0x40000000u;
        v.nz = 1;
        assert_int_equal(vsh_volume_voxels(&v, &c), VSH_OK); /* 2^61 voxels, 2^63 bytes */
        v.nz = 2;
        assert_int_equal(vsh_volume_voxels(&v, &c), VSH_ERR_OVERFLOW); /* 2^62 voxels, 2^64 bytes */
        v.nz = 8;
        assert_int_equal(vsh_volume_voxels(&v, &c), VSH_ERR_OVERFLOW); /* 2^64 voxels */
    } else {
        assert_int_equal(vsh_volume_voxels(&v, &c), VSH_ERR_OVERFLOW);
    }
}

/* ---- the analytic sphere -------------------------------------------------- */

/* A dense ball, f = round(F0 - S |p - c|): the gradient is -S times the
 * radial unit vector, so the normal -grad f (normalize.h) points outward.
 * For an interior voxel at distance r (no one-sided differences):
 *   truncation  g_a = -S (r(p+e_a) - r(p-e_a)) = -(2 S d_a r + (S/3) d_a^3 r(xi)),
 *               |d_a^3 r| = |3 x (r^2 - x^2)| / r^5 <= (2/sqrt 3) / r^2, and
 *               r(xi) >= r - 1, so the vector error is at most
 *               T = sqrt(3) (S/3) (2/sqrt 3) / (r-1)^2 = (2S/3) / (r-1)^2;
 *   rounding    each sample is off by <= 1/2, a difference by <= 1, the
 *               vector by <= sqrt(3);
 *   so the normal is within asin((T + sqrt 3) / (2S)) of radial;
 *   coding      the code centre is within |dphi| + sin(phi) |dtheta| <=
 *               (u/2 + u)(1 + TAU) of the normal (half a phi step along the
 *               meridian, half a theta step along the parallel; TAU for the
 *               integer encoder's precision, test_light.c). */
static void sphere_case(vsh_scalar type, double S, int use_float)
{
    const uint32_t n = 48;
    const double c[3] = {23.37, 24.11, 23.73};
    size_t nv = (size_t)n * n * n;
    const double f0 = type == VSH_SCALAR_U8 ? 255.0 : 65535.0;
    void *d = tu_alloc(nv * 2u);
    for (uint32_t z = 0; z < n; z++)
        for (uint32_t y = 0; y < n; y++)
            for (uint32_t x = 0; x < n; x++) {
                double dx = x - c[0], dy = y - c[1], dz = z - c[2];
                double f = floor(f0 - S * sqrt(dx * dx + dy * dy + dz * dz) + 0.5);
                size_t i = ((size_t)z * n + y) * n + x;
                assert_true(f >= 0.0);
                if (type == VSH_SCALAR_U8) {
                    ((uint8_t *)d)[i] = (uint8_t)f;
                } else {
                    ((uint16_t *)d)[i] = (uint16_t)f;
                }
            }
    vsh_volume v = {d, type, n, n, n};
    size_t maplen;
    uint8_t *map = make_classify(type, 0, &maplen);
    vsh_normalize_params p = {map, 0, {256, 256, 256}, 0};
    uint32_t *out = tu_alloc(nv * 4u);
    run_normalize(&v, &p, out, nv, use_float);
    const double *dirs = or_dir_table();
    const double code_bound = 1.5 * OR_U * (1.0 + TAU);
    tu_tally t;
    tu_tally_init(&t, use_float ? "sphere (float encoder): decoded normal ~ outward radial"
                                : "sphere (int encoder): decoded normal ~ outward radial");
    tu_worst wa, wr;
    tu_worst_init(&wa, "angle(decoded normal, radial)");
    tu_worst_init(&wr, "angle / derived bound");
    double max_bound = 0.0;
    long used = 0;
    for (uint32_t z = 1; z + 1 < n; z++)
        for (uint32_t y = 1; y + 1 < n; y++)
            for (uint32_t x = 1; x + 1 < n; x++) {
                double rv[3] = {x - c[0], y - c[1], z - c[2]};
                double r = sqrt(or_dot3(rv, rv));
                if (r < 6.0) continue; /* "clear gradient": the truncation term below stays small */
                double T = (2.0 * S / 3.0) / ((r - 1.0) * (r - 1.0));
                double arg = (T + sqrt(3.0)) / (2.0 * S);
                if (arg >= 0.5) continue;
                double bound = asin(arg) + code_bound;
                if (bound > max_bound) max_bound = bound;
                uint32_t w = out[((size_t)z * n + y) * n + x];
                TU_CHECK(&t, vsh_voxel_magnitude(w) != 0, "(%u,%u,%u) zero magnitude", x, y, z);
                double a = or_angle(&dirs[vsh_voxel_normal_code(w) * 3u], rv);
                used++;
                tu_worst_add(&wa, a * 180.0 / OR_PI, "(%u,%u,%u) r=%.2f codes (%u,%u)", x, y, z, r, vsh_voxel_phi(w),
                             vsh_voxel_theta(w));
                tu_worst_add(&wr, a / bound, "(%u,%u,%u) r=%.2f bound %.4f deg", x, y, z, r, bound * 180.0 / OR_PI);
                TU_CHECK(&t, a <= bound, "(%u,%u,%u) r=%.2f: angle %.4f deg > bound %.4f deg (codes %u,%u)", x, y, z,
                         r, a * 180.0 / OR_PI, bound * 180.0 / OR_PI, vsh_voxel_phi(w), vsh_voxel_theta(w));
            }
    printf("  %s S=%g: %ld voxels checked, bounds up to %.3f deg\n", type == VSH_SCALAR_U8 ? "u8" : "u16", S, used,
           max_bound * 180.0 / OR_PI);
    tu_worst_print(&wa, "deg");
    tu_worst_print(&wr, "");
    tu_tally_done(&t);
    assert_true(used > 10000);
    free(out);
    free(map);
    free(d);
}

static void test_sphere_u8(void **state)
{
    (void)state;
    sphere_case(VSH_SCALAR_U8, 5.9, 0); /* the farthest corner, r = 40.2: 255 - 237 >= 0 */
    sphere_case(VSH_SCALAR_U8, 5.9, 1);
}

static void test_sphere_u16(void **state)
{
    (void)state;
    sphere_case(VSH_SCALAR_U16, 1500.0, 0); /* 65535 - 40.2 * 1500 >= 0 */
    sphere_case(VSH_SCALAR_U16, 1500.0, 1);
}

/* ---- integer vs float normalization on a smooth, noisy volume -------------- */

static void test_int_vs_float_volume(void **state)
{
    (void)state;
    const uint32_t nx = 64, ny = 56, nz = 40;
    size_t nv = (size_t)nx * ny * nz;
    uint16_t *d = tu_alloc(nv * 2u);
    tu_rng r;
    tu_seed(&r, 0x6E6F697365u);
    for (uint32_t z = 0; z < nz; z++)
        for (uint32_t y = 0; y < ny; y++)
            for (uint32_t x = 0; x < nx; x++) {
                double f = 20000.0 + 9000.0 * sin(0.21 * x + 0.05 * y) * cos(0.13 * z - 0.3 * y) +
                           7000.0 * sin(0.011 * x * y + 0.07 * z) + (double)tu_below(&r, 400);
                if ((x / 8 + y / 8 + z / 8) % 5 == 0) f = 30000.0; /* flat blocks: zero gradients inside */
                d[((size_t)z * ny + y) * nx + x] = (uint16_t)f;
            }
    vsh_volume v = {d, VSH_SCALAR_U16, nx, ny, nz};
    uint8_t *map = make_classify(VSH_SCALAR_U16, 8, NULL);
    vsh_normalize_params p = {map, 8, {512, 512, 256}, 6};
    uint32_t *wi = tu_alloc(nv * 4u), *wf = tu_alloc(nv * 4u);
    run_normalize(&v, &p, wi, nv, 0);
    run_normalize(&v, &p, wf, nv, 1);
    tu_tally t;
    tu_tally_init(&t, "normalize int vs float: each code within one");
    long same = 0, zero = 0;
    uint32_t md[3] = {0, 0, 0};
    for (size_t i = 0; i < nv; i++) {
        uint32_t a = wi[i], b = wf[i];
        if (a == b) same++;
        if (vsh_voxel_magnitude(b) == 0) zero++;
        uint32_t dm = or_phi_diff(vsh_voxel_magnitude(a), vsh_voxel_magnitude(b));
        uint32_t dp = or_phi_diff(vsh_voxel_phi(a), vsh_voxel_phi(b));
        uint32_t dt = or_theta_diff(vsh_voxel_theta(a), vsh_voxel_theta(b));
        if (dm > md[0]) md[0] = dm;
        if (dp > md[1]) md[1] = dp;
        if (dt > md[2]) md[2] = dt;
        TU_CHECK(&t, vsh_voxel_material(a) == vsh_voxel_material(b) && dm <= 1 && dp <= 1 && dt <= 1,
                 "voxel %zu: int 0x%08x float 0x%08x", i, a, b);
        TU_CHECK(&t, (vsh_voxel_magnitude(a) == 0) == (vsh_voxel_magnitude(b) == 0), "voxel %zu zero rule", i);
    }
    printf("  %zu voxels (%ld zero-gradient): identical words %.4f%%; max code difference magnitude %u, phi %u, theta %u\n",
           nv, zero, 100.0 * (double)same / (double)nv, md[0], md[1], md[2]);
    tu_tally_done(&t);
    assert_true(zero > 1000);
    free(wi);
    free(wf);
    free(map);
    free(d);
}

/* ---- the traditional kernels' voxels --------------------------------------- */

/* Float normals: -g / |g| of the exact gradient (host.h), within 8 2^-24 (a float
 * rounding of each component, plus the float sqrt and divide if done in
 * float, each 2^-24 relative); Q15 = round(n * 32767), so within 1/2 +
 * 32767 * 8 2^-24 of the exact n * 32767.  Zero gradient -> zero normal. */
static void test_trad_voxels(void **state)
{
    (void)state;
    tu_rng r;
    tu_seed(&r, 0x74726164u);
    tu_tally t;
    tu_tally_init(&t, "trad voxels: unit normals of the exact gradient");
    tu_worst wf, wq;
    tu_worst_init(&wf, "|n_float - (-g/|g|)|");
    tu_worst_init(&wq, "|n_q15 - 32767 (-g/|g|)|");
    for (unsigned ti = 0; ti < 4; ti++) {
        for (unsigned di = 0; di < N_DIMS; di++) {
            vsh_volume v;
            void *d = random_volume(&r, all_types[ti], dims[di][0], dims[di][1], dims[di][2], &v);
            /* a flat patch for zero gradients */
            if (di == 0) memset(d, 0, (size_t)v.nx * v.ny * 2u * (type_bits(v.type) / 8u));
            size_t n = (size_t)v.nx * v.ny * v.nz;
            uint8_t *map = make_classify(v.type, 2, NULL);
            vsh_normalize_params p = {map, 2, {3 * 256, 1 * 256 + 77, 2 * 256}, 1};
            vsh_float_voxel *fv = tu_alloc(n * sizeof *fv);
            vsh_trad_voxel *qv = tu_alloc(n * sizeof *qv);
            uint32_t *words = tu_alloc(n * 4u);
            assert_int_equal(vsh_trad_voxels_float(&v, &p, fv, n), VSH_OK);
            assert_int_equal(vsh_trad_voxels_q15(&v, &p, qv, n), VSH_OK);
            run_normalize(&v, &p, words, n, 0);
            for (uint32_t z = 0; z < v.nz; z++)
                for (uint32_t y = 0; y < v.ny; y++)
                    for (uint32_t x = 0; x < v.nx; x++) {
                        size_t i = ((size_t)z * v.ny + y) * v.nx + x;
                        int32_t g[3];
                        ref_gradient(&v, p.weight_q8, x, y, z, g);
                        double len = sqrt((double)g[0] * g[0] + (double)g[1] * g[1] + (double)g[2] * g[2]);
                        uint32_t cls = map[(uint32_t)(sample(&v, x, y, z) - type_min(v.type)) >> 2];
                        TU_CHECK(&t, fv[i].material == cls && qv[i].material == cls, "material at %zu", i);
                        TU_CHECK(&t, fv[i].magnitude == vsh_voxel_magnitude(words[i]) || fv[i].magnitude + 1u ==
                                     vsh_voxel_magnitude(words[i]) || fv[i].magnitude == vsh_voxel_magnitude(words[i]) + 1u,
                                 "float voxel magnitude %u vs word %u", fv[i].magnitude, vsh_voxel_magnitude(words[i]));
                        for (int a = 0; a < 3; a++) {
                            double e = len > 0.0 ? -g[a] / len : 0.0;
                            double ef = fabs((double)fv[i].n[a] - e);
                            double eq = fabs((double)qv[i].n[a] - 32767.0 * e);
                            tu_worst_add(&wf, ef, "g=(%d,%d,%d) axis %d", g[0], g[1], g[2], a);
                            tu_worst_add(&wq, eq, "g=(%d,%d,%d) axis %d got %d", g[0], g[1], g[2], a, qv[i].n[a]);
                            TU_CHECK(&t, ef <= 8.0 * ldexp(1.0, -24), "float normal g=(%d,%d,%d) axis %d: %.9g vs %.9g",
                                     g[0], g[1], g[2], a, (double)fv[i].n[a], e);
                            TU_CHECK(&t, eq <= 0.5 + 32767.0 * 8.0 * ldexp(1.0, -24),
                                     "q15 normal g=(%d,%d,%d) axis %d: %d vs %.4f", g[0], g[1], g[2], a, qv[i].n[a],
                                     32767.0 * e);
                        }
                    }
            free(fv);
            free(qv);
            free(words);
            free(map);
            free(d);
        }
    }
    tu_worst_print(&wf, "");
    tu_worst_print(&wq, "LSB Q15");
    tu_tally_done(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_encode_random),
        cmocka_unit_test(test_encode_edges),
        cmocka_unit_test(test_encode_rules),
        cmocka_unit_test(test_gradient_exact),
        cmocka_unit_test(test_sobel_exact),
        cmocka_unit_test(test_sobel_linear_and_noise),
        cmocka_unit_test(test_sobel_normalize_and_slabs),
        cmocka_unit_test(test_normalize_words),
        cmocka_unit_test(test_classify_indexing),
        cmocka_unit_test(test_volume_voxels),
        cmocka_unit_test(test_sphere_u8),
        cmocka_unit_test(test_sphere_u16),
        cmocka_unit_test(test_int_vs_float_volume),
        cmocka_unit_test(test_trad_voxels),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
