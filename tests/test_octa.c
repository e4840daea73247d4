/* test_octa.c - the octahedral 16-bit normal code (octa.h) against a double-precision reference, and its cost in accuracy. */
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "support/oracle.h"
#include "volshade.h"

/* octa.h's stated bounds. */
#define DECODE_COMPONENT_BOUND 0.5                     /* LSB Q1.14, per component */
#define DECODE_LENGTH_BOUND (0.8660254037844386 + 1e-9) /* sqrt(3)/2 LSB */
#define LUT_BOUND (0.5 + 0.002)                         /* LSB Q1.14 */
/* The octa code's angular error, derived: each map coordinate is off by at
 * most half a grid step, 1/254; the octahedron point c(u, v) is piecewise
 * linear with |dc/du|, |dc/dv| <= sqrt(2), so |dc| <= 2 sqrt(2) / 254, and
 * |c| >= 1/sqrt(3): sin(angle) <= 2 sqrt(6) / 254. */
#define OCTA_ANGLE_BOUND (asin(2.0 * sqrt(6.0) / 254.0))
/* The spherical code's: half a phi bin plus half a theta bin (pi/512 + pi/256). */
#define SPHERE_ANGLE_BOUND (OR_PI / 512.0 + OR_PI / 256.0)

/* ---- the double-precision reference --------------------------------------- */

static int ref_grid(uint32_t byte)
{
    byte &= 0xFFu;
    return byte == 0u ? -127 : (int)byte - 128;
}

/* The code's exact integer vector on the octahedron |x| + |y| + |z| = 127. */
static void ref_vector(uint32_t code, int64_t c[3])
{
    int su = ref_grid(code >> 8), sv = ref_grid(code);
    double u = su / 127.0, v = sv / 127.0, z = 1.0 - fabs(u) - fabs(v);
    double x = u, y = v;
    if (z < 0.0) { /* unfold the lower hemisphere */
        x = (1.0 - fabs(v)) * (u < 0.0 ? -1.0 : 1.0);
        y = (1.0 - fabs(u)) * (v < 0.0 ? -1.0 : 1.0);
    }
    c[0] = llround(127.0 * x);
    c[1] = llround(127.0 * y);
    c[2] = llround(127.0 * z);
}

static void ref_dir(uint32_t code, double d[3])
{
    int64_t c[3];
    ref_vector(code, c);
    double len = sqrt((double)(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]));
    for (int i = 0; i < 3; i++) d[i] = (double)c[i] / len;
}

/* round(127 a / L) half up, in double, a near-tie decided exactly. */
static int ref_axis(int64_t a, int64_t len)
{
    double t = 127.0 * (double)a / (double)len;
    double below = floor(t);
    if (fabs(t - (below + 0.5)) < 1e-6) {
        int64_t k = (int64_t)below;
        return (int)(254 * a >= (2 * k + 1) * len ? k + 1 : k);
    }
    return (int)floor(t + 0.5);
}

/* octa.h's nearest grid point of the direction of (x, y, z). */
static uint32_t ref_code(int64_t x, int64_t y, int64_t z)
{
    int64_t ax = llabs(x), ay = llabs(y), az = llabs(z), len = ax + ay + az;
    int su, sv;
    if (len == 0) return VSH_OCTA_ZERO_CODE;
    if (z >= 0) {
        su = ref_axis(ax, len);
        sv = ref_axis(ay, len);
    } else {
        su = ref_axis(len - ay, len);
        sv = ref_axis(len - ax, len);
    }
    if (x < 0) su = -su;
    if (y < 0) sv = -sv;
    return ((uint32_t)(su + 128) << 8) | (uint32_t)(sv + 128);
}

/* The code the encoder gives for a code's own direction (octa.h): byte 0 is
 * byte 1, and on the square's border the lower-hemisphere codes take sgn 0 =
 * +1. */
static uint32_t canonical_code(uint32_t code)
{
    int su = ref_grid(code >> 8), sv = ref_grid(code);
    if (abs(su) + abs(sv) > 127) {
        if (abs(sv) == 127 && su < 0) su = -su;
        if (abs(su) == 127 && sv < 0) sv = -sv;
    }
    return ((uint32_t)(su + 128) << 8) | (uint32_t)(sv + 128);
}

static void random_unit(tu_rng *r, double d[3])
{
    double z = 2.0 * tu_unit(r) - 1.0, a = 2.0 * OR_PI * tu_unit(r), s = sqrt(1.0 - z * z);
    d[0] = s * cos(a);
    d[1] = s * sin(a);
    d[2] = z;
}

static void scaled(const double d[3], double m, int32_t g[3])
{
    for (int i = 0; i < 3; i++) g[i] = (int32_t)lround(d[i] * m);
}

/* ---- decoding ------------------------------------------------------------- */

static void test_decode_every_code(void **state)
{
    (void)state;
    tu_tally t;
    tu_worst wc, wl;
    tu_tally_init(&t, "decode_q14: every code a unit vector within 1/2 LSB per component");
    tu_worst_init(&wc, "decode component error");
    tu_worst_init(&wl, "decode length error");
    for (uint32_t code = 0; code < 65536u; code++) {
        int32_t n[3] = {99999, 99999, 99999};
        double d[3];
        vsh_octa_decode_q14(code | 0xABCD0000u, n); /* the high bits are ignored */
        ref_dir(code, d);
        double len = 0.0;
        for (int i = 0; i < 3; i++) {
            double e = fabs((double)n[i] - 16384.0 * d[i]);
            tu_worst_add(&wc, e, "code 0x%04x axis %d: %d vs %.6f", code, i, n[i], 16384.0 * d[i]);
            TU_CHECK(&t, e <= DECODE_COMPONENT_BOUND + 1e-9, "code 0x%04x axis %d: %d vs %.6f", code, i, n[i],
                     16384.0 * d[i]);
            len += (double)n[i] * n[i];
        }
        double el = fabs(sqrt(len) - 16384.0);
        tu_worst_add(&wl, el, "code 0x%04x", code);
        TU_CHECK(&t, el <= DECODE_LENGTH_BOUND, "code 0x%04x: length %.4f", code, sqrt(len));
    }
    int32_t pole[3];
    vsh_octa_decode_q14(VSH_OCTA_POLE_CODE, pole);
    TU_CHECK(&t, pole[0] == 0 && pole[1] == 0 && pole[2] == 16384, "+z pole decodes to (%d,%d,%d)", pole[0], pole[1],
             pole[2]);
    vsh_octa_decode_q14(0xFFFFu, pole);
    TU_CHECK(&t, pole[0] == 0 && pole[1] == 0 && pole[2] == -16384, "-z pole decodes to (%d,%d,%d)", pole[0], pole[1],
             pole[2]);
    vsh_octa_decode_q14(0x1234u, NULL); /* must not crash */
    tu_worst_print(&wc, "LSB");
    tu_worst_print(&wl, "LSB");
    tu_tally_done(&t);
}

/* encode(direction of code c) == canonical(c) for every code, at several
 * scales, and canonical(c) has the same direction: the exact round trip. */
static void test_round_trip(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "encode(decode(c)) == c for canonical codes, canonical(c) otherwise");
    tu_rng r;
    tu_seed(&r, 0x6F637461u);
    unsigned canonical = 0;
    for (uint32_t code = 0; code < 65536u; code++) {
        int64_t c[3];
        ref_vector(code, c);
        uint32_t want = canonical_code(code);
        if (want == code) canonical++;
        int64_t k = 1 + (int64_t)tu_below(&r, (1u << 25) / 127u);
        int64_t scales[3] = {1, k, (1 << 25) / 127};
        for (int s = 0; s < 3; s++) {
            int32_t g[3] = {(int32_t)(c[0] * scales[s]), (int32_t)(c[1] * scales[s]), (int32_t)(c[2] * scales[s])};
            uint32_t m = 0, got = 0;
            vsh_status st = vsh_octa_encode_gradient(g, 0, &m, &got);
            TU_CHECK(&t, st == VSH_OK && got == want, "code 0x%04x x%lld: got 0x%04x want 0x%04x (st %d)", code,
                     (long long)scales[s], got, want, st);
        }
        int64_t cw[3];
        ref_vector(want, cw);
        TU_CHECK(&t, cw[0] == c[0] && cw[1] == c[1] && cw[2] == c[2], "code 0x%04x and its canonical 0x%04x differ",
                 code, want);
    }
    printf("  distinct code directions: %u of 65536 codes (255^2 = 65025 with bytes >= 1, minus 507 border\n"
           "  duplicates, which the encoder still gives to directions just off x = 0 or y = 0)\n",
           canonical);
    TU_CHECK(&t, canonical == 65025u - 507u, "canonical count %u", canonical);
    tu_tally_done(&t);
}

/* ---- encoding ------------------------------------------------------------- */

typedef struct enc_run {
    tu_tally t;
    unsigned long n, mag_vs_cordic_differ;
} enc_run;

static void check_encode(enc_run *e, int32_t x, int32_t y, int32_t z, uint32_t shift)
{
    int32_t g[3] = {x, y, z};
    uint32_t m = 999, code = 999999, mc, pc, tc, alt;
    vsh_status st = vsh_octa_encode_gradient(g, shift, &m, &code);
    TU_CHECK(&e->t, st == VSH_OK, "g=(%d,%d,%d): status %d", x, y, z, st);
    if (st != VSH_OK) return;
    e->n++;
    uint32_t want = ref_code(x, y, z);
    TU_CHECK(&e->t, code == want, "g=(%d,%d,%d): code 0x%04x, reference 0x%04x", x, y, z, code, want);
    uint32_t mexact = or_magnitude_code(g, shift, &alt);
    TU_CHECK(&e->t, m == mexact || m == alt, "g=(%d,%d,%d) s=%u: magnitude %u, exact %u", x, y, z, shift, m, mexact);
    assert_int_equal(vsh_encode_gradient(g, shift, &mc, &pc, &tc), VSH_OK);
    TU_CHECK(&e->t, or_phi_diff(m, mc) <= 1, "g=(%d,%d,%d) s=%u: magnitude %u, CORDIC %u", x, y, z, shift, m, mc);
    if (m != mc) e->mag_vs_cordic_differ++;
}

static void test_encode_reference(void **state)
{
    (void)state;
    enc_run e;
    memset(&e, 0, sizeof e);
    tu_tally_init(&e.t, "octa encode == double nearest-grid-point reference");
    tu_rng r;
    tu_seed(&r, 0x656E636Fu);
    const int32_t M = 1 << 25;
    double d[3];
    int32_t g[3];
    /* uniform directions at every scale */
    for (int i = 0; i < 1000000; i++) {
        random_unit(&r, d);
        scaled(d, ldexp(1.0, 4 + (int)tu_below(&r, 21)) * (1.0 + tu_unit(&r)), g); /* <= 2^25 */
        check_encode(&e, g[0], g[1], g[2], tu_below(&r, 25));
    }
    /* small integer vectors: exact .5 ties of 127 a / L */
    for (int i = 0; i < 200000; i++)
        check_encode(&e, tu_range(&r, -300, 300), tu_range(&r, -300, 300), tu_range(&r, -300, 300), tu_below(&r, 4));
    /* poles, axes, the equator z = 0, the octant edges x = 0 and y = 0 in both
     * hemispheres (the folded border u, v = +-1), just off the equator (the
     * fold diagonal |u| + |v| = 1), and the encoder's limit 2^25 */
    for (int i = 0; i < 20000; i++) {
        int32_t a = tu_range(&r, -M, M), b = tu_range(&r, -M, M), k = tu_range(&r, 1, M), s = tu_range(&r, -3, 3);
        check_encode(&e, 0, 0, k, 0);
        check_encode(&e, 0, 0, -k, 0);
        check_encode(&e, a, b, 0, 5);
        check_encode(&e, a, b, s, 5);
        check_encode(&e, 0, a, b, 1);
        check_encode(&e, a, 0, b, 1);
        check_encode(&e, s, a, b, 2);
        check_encode(&e, a, s, -k, 2);
        check_encode(&e, a, b, -k, 3);
        check_encode(&e, a, b, k, 3);
    }
    static const int32_t edge[] = {-(1 << 25), -(1 << 25) + 1, -1, 0, 1, (1 << 25) - 1, 1 << 25};
    for (unsigned i = 0; i < 7; i++)
        for (unsigned j = 0; j < 7; j++)
            for (unsigned k = 0; k < 7; k++)
                for (uint32_t sh = 0; sh <= 24u; sh += 8u) check_encode(&e, edge[i], edge[j], edge[k], sh);
    printf("  %lu gradients; magnitude differs from vsh_encode_gradient's CORDIC (by one) in %lu\n", e.n,
           e.mag_vs_cordic_differ);
    assert_true(e.n > 1000000ul);
    tu_tally_done(&e.t);
}

static void test_encode_rules(void **state)
{
    (void)state;
    uint32_t m = 7, c = 7;
    int32_t zero[3] = {0, 0, 0};
    for (uint32_t sh = 0; sh <= 24u; sh++) {
        m = c = 7;
        assert_int_equal(vsh_octa_encode_gradient(zero, sh, &m, &c), VSH_OK);
        assert_true(m == 0 && c == VSH_OCTA_ZERO_CODE);
    }
    int32_t up[3] = {0, 0, 5}, down[3] = {0, 0, -5};
    assert_int_equal(vsh_octa_encode_gradient(up, 0, &m, &c), VSH_OK);
    assert_int_equal(c, VSH_OCTA_POLE_CODE);
    assert_int_equal(m, 3); /* round(5 / 2) half up */
    assert_int_equal(vsh_octa_encode_gradient(down, 0, &m, &c), VSH_OK);
    assert_int_equal(c, 0xFFFFu);
    int32_t tiny[3] = {1, 0, 0};
    assert_int_equal(vsh_octa_encode_gradient(tiny, 24, &m, &c), VSH_OK);
    assert_int_equal(m, 1);
    assert_int_equal(c, 0xFF80u); /* +x: u = 1, v = 0 */
    int32_t huge[3] = {1 << 25, 1 << 25, 1 << 25};
    assert_int_equal(vsh_octa_encode_gradient(huge, 0, &m, &c), VSH_OK);
    assert_int_equal(m, 255);
    /* errors, and nothing written on error */
    int32_t over[3] = {0, (1 << 25) + 1, 0}, under[3] = {INT32_MIN, 0, 0};
    m = c = 77;
    assert_int_equal(vsh_octa_encode_gradient(over, 0, &m, &c), VSH_ERR_RANGE);
    assert_int_equal(vsh_octa_encode_gradient(under, 0, &m, &c), VSH_ERR_RANGE);
    assert_int_equal(vsh_octa_encode_gradient(tiny, 25, &m, &c), VSH_ERR_RANGE);
    assert_true(m == 77 && c == 77);
    assert_int_equal(vsh_octa_encode_gradient(NULL, 0, &m, &c), VSH_ERR_NULL);
    assert_int_equal(vsh_octa_encode_gradient(tiny, 0, NULL, &c), VSH_ERR_NULL);
    assert_int_equal(vsh_octa_encode_gradient(tiny, 0, &m, NULL), VSH_ERR_NULL);
}

/* ---- the LUT -------------------------------------------------------------- */

static void test_lut_entries(void **state)
{
    (void)state;
    tu_tally t;
    tu_worst w;
    tu_tally_init(&t, "octa LUT entry == round(2^14 n(code) . l), clamped, within 1/2 + 0.002 LSB");
    tu_worst_init(&w, "LUT entry error");
    vsh_light lights[48];
    unsigned nl = fx_lights(lights, 48, 12, 0x6C757431u);
    vsh_q14 *lut = tu_alloc(VSH_LUT_BYTES);
    double *dirs = tu_alloc(65536u * 3u * sizeof(double));
    for (uint32_t code = 0; code < 65536u; code++) ref_dir(code, &dirs[code * 3u]);
    for (unsigned li = 0; li < nl; li++) {
        double l[3];
        or_code_dir(lights[li].phi, lights[li].theta, l);
        assert_int_equal(vsh_octa_lut_build(&lights[li], lut, VSH_LUT_BYTES), VSH_OK);
        for (uint32_t code = 0; code < 65536u; code++) {
            double exact = 16384.0 * or_dot3(&dirs[code * 3u], l);
            if (exact > 16384.0) exact = 16384.0;
            if (exact < -16384.0) exact = -16384.0;
            double e = fabs((double)lut[code] - exact);
            tu_worst_add(&w, e, "light (%u,%u) code 0x%04x: %d vs %.5f", lights[li].phi, lights[li].theta, code,
                         lut[code], exact);
            TU_CHECK(&t, e <= LUT_BOUND && lut[code] >= -16384 && lut[code] <= 16384,
                     "light (%u,%u) code 0x%04x: %d vs %.5f", lights[li].phi, lights[li].theta, code, lut[code], exact);
        }
    }
    /* errors */
    TU_CHECK(&t, vsh_octa_lut_build(NULL, lut, VSH_LUT_BYTES) == VSH_ERR_NULL, "NULL light");
    TU_CHECK(&t, vsh_octa_lut_build(&lights[0], NULL, VSH_LUT_BYTES) == VSH_ERR_NULL, "NULL lut");
    TU_CHECK(&t, vsh_octa_lut_build(&lights[0], lut, VSH_LUT_BYTES - 1u) == VSH_ERR_SIZE, "short lut");
    TU_CHECK(&t, vsh_octa_lut_build(&lights[0], tu_offset(lut, 1), VSH_LUT_BYTES) == VSH_ERR_ALIGN, "odd lut");
    printf("  %u lights x 65536 codes\n", nl);
    tu_worst_print(&w, "LSB");
    free(dirs);
    free(lut);
    tu_tally_done(&t);
}

/* ---- shading through vsh_shade --------------------------------------------- */

static const vsh_material shade_material = {3277, 29491, 240, 230, 210, 255};

typedef struct nl_err {
    double max, sum_sq;
    unsigned long n;
} nl_err;

static void nl_add(nl_err *e, double err)
{
    err = fabs(err);
    if (err > e->max) e->max = err;
    e->sum_sq += err * err;
    e->n++;
}

static void test_shade_against_lambert(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "vsh_shade with vsh_octa_shader_set_light ~ double Lambert");
    size_t tbytes, mbytes;
    vsh_q14 *tables = fx_tables(VSH_LAYOUT_QUARTER, &tbytes);
    uint32_t *mtab = fx_material_table(&shade_material, 1, &mbytes);
    vsh_q14 *lut = tu_alloc(VSH_LUT_BYTES);
    const size_t N = 65536;
    uint32_t *octa = tu_alloc(N * 4u), *sph = tu_alloc(N * 4u), *rgba = tu_alloc(N * 4u);
    vsh_q14 *nl = tu_alloc(N * 2u);
    double *dirs = tu_alloc(N * 3u * sizeof(double));
    tu_rng r;
    tu_seed(&r, 0x6C616D62u);
    for (size_t i = 0; i < N; i++) {
        int32_t g[3];
        uint32_t m, code, p, th;
        random_unit(&r, &dirs[i * 3u]);
        scaled(&dirs[i * 3u], 1e6, g);
        double len = sqrt((double)g[0] * g[0] + (double)g[1] * g[1] + (double)g[2] * g[2]);
        for (int a = 0; a < 3; a++) dirs[i * 3u + a] = g[a] / len; /* the integer gradient's own direction */
        if (i % 61 == 0) g[0] = g[1] = g[2] = 0;                  /* zero gradients */
        assert_int_equal(vsh_octa_encode_gradient(g, 12, &m, &code), VSH_OK);
        octa[i] = ((uint32_t)m << 16) | code;
        assert_int_equal(vsh_encode_gradient(g, 12, &m, &p, &th), VSH_OK);
        sph[i] = vsh_voxel_pack(0, m, p, th);
    }
    vsh_light lights[64];
    unsigned n_fx = fx_lights(lights, 64, 6, 0x73686164u), n_lights = n_fx;
    while (n_lights < n_fx + 16u) { /* uniform lights: the printed comparison uses these only */
        double ld[3];
        random_unit(&r, ld);
        assert_int_equal(vsh_light_from_vector((int32_t)lround(ld[0] * 1e6), (int32_t)lround(ld[1] * 1e6),
                                               (int32_t)lround(ld[2] * 1e6), &lights[n_lights]), VSH_OK);
        n_lights++;
    }
    nl_err eo[2], es[2], ec;
    memset(eo, 0, sizeof eo);
    memset(es, 0, sizeof es);
    memset(&ec, 0, sizeof ec);
    double bound = 16384.0 * sin(OCTA_ANGLE_BOUND) + LUT_BOUND;
    for (int sides = 0; sides < 2; sides++) {
        vsh_shader sh, ss;
        fx_shader(&sh, VSH_KERNEL_LUT, VSH_LAYOUT_QUARTER, tables, tbytes, lut, mtab, mbytes, 1, (vsh_sides)sides);
        for (unsigned li = 0; li < n_lights; li++) {
            double l[3];
            or_code_dir(lights[li].phi, lights[li].theta, l);
            assert_int_equal(vsh_octa_shader_set_light(&sh, lights[li]), VSH_OK);
            assert_int_equal(vsh_shade_nl(&sh, octa, nl, N), VSH_OK);
            assert_int_equal(vsh_shade(&sh, octa, rgba, N), VSH_OK);
            for (size_t i = 0; i < N; i++) {
                double dot = or_dot3(&dirs[i * 3u], l);
                double want = sides ? fabs(dot) : fmax(0.0, dot);
                uint32_t code = octa[i] & 0xFFFFu;
                if ((octa[i] >> 16) == 0u) { /* zero gradient: ambient only */
                    TU_CHECK(&t, nl[i] == 0 && rgba[i] == mtab[0], "zero gradient %zu: nl %d rgba 0x%08x", i, nl[i],
                             rgba[i]);
                    continue;
                }
                double err = (double)nl[i] - 16384.0 * want;
                if (li >= n_fx) nl_add(&eo[sides], err / 16384.0);
                TU_CHECK(&t, fabs(err) <= bound, "light (%u,%u) voxel %zu: nl %d vs %.3f", lights[li].phi,
                         lights[li].theta, i, nl[i], 16384.0 * want);
                /* against the code's own direction: the LUT's bound */
                double cd[3];
                ref_dir(code, cd);
                double dc = or_dot3(cd, l);
                double wc = sides ? fabs(dc) : fmax(0.0, dc);
                nl_add(&ec, (double)nl[i] / 16384.0 - wc);
                TU_CHECK(&t, fabs((double)nl[i] - 16384.0 * wc) <= LUT_BOUND, "voxel %zu code 0x%04x: nl %d vs %.4f",
                         i, code, nl[i], 16384.0 * wc);
                TU_CHECK(&t, rgba[i] == mtab[fx_level(nl[i])], "light %u sides %d voxel %zu: rgba 0x%08x, level %u", li, sides, i, rgba[i],
                         fx_level(nl[i]));
            }
            /* the spherical code through the same LUT kernel, for comparison */
            fx_shader(&ss, VSH_KERNEL_LUT, VSH_LAYOUT_QUARTER, tables, tbytes, lut, mtab, mbytes, 1, (vsh_sides)sides);
            assert_int_equal(vsh_shader_set_light(&ss, lights[li]), VSH_OK);
            assert_int_equal(vsh_shade_nl(&ss, sph, nl, N), VSH_OK);
            for (size_t i = 0; i < N && li >= n_fx; i++) {
                if (i % 61 == 0) continue;
                double dot = or_dot3(&dirs[i * 3u], l);
                double want = sides ? fabs(dot) : fmax(0.0, dot);
                nl_add(&es[sides], (double)nl[i] / 16384.0 - want);
            }
        }
    }
    for (int s = 0; s < 2; s++)
        printf("  %s N.L vs double Lambert of the exact normal, %lu voxels x %u uniform lights:\n"
               "    octa LUT      max %.6f  RMS %.6f\n    spherical LUT max %.6f  RMS %.6f\n",
               s ? "two-sided" : "one-sided", eo[s].n / (n_lights - n_fx), n_lights - n_fx, eo[s].max, sqrt(eo[s].sum_sq / (double)eo[s].n),
               es[s].max, sqrt(es[s].sum_sq / (double)es[s].n));
    printf("  octa N.L vs Lambert of the code direction: max %.6f (%.3f LSB), RMS %.7f\n", ec.max, ec.max * 16384.0,
           sqrt(ec.sum_sq / (double)ec.n));
    /* A level table attached to the LUT shader (shade.h) is derived again by
     * vsh_octa_shader_set_light: same words as without it, even after the
     * spherical set_light filled it for another light first. */
    {
        vsh_q14 *lut2 = tu_alloc(VSH_LUT_BYTES);
        uint16_t *levels = tu_alloc(VSH_LUT_LEVELS_BYTES);
        uint32_t *with = tu_alloc(N * 4u);
        vsh_shader plain, lv;
        fx_shader(&plain, VSH_KERNEL_LUT, VSH_LAYOUT_QUARTER, tables, tbytes, lut, mtab, mbytes, 1, VSH_ONE_SIDED);
        fx_shader(&lv, VSH_KERNEL_LUT, VSH_LAYOUT_QUARTER, tables, tbytes, lut2, mtab, mbytes, 1, VSH_ONE_SIDED);
        assert_int_equal(vsh_shader_attach_lut_levels(&lv, levels, VSH_LUT_LEVELS_BYTES), VSH_OK);
        for (unsigned li = 0; li < 6u; li++) {
            assert_int_equal(vsh_shader_set_light(&lv, lights[(li + 1u) % n_lights]), VSH_OK);
            assert_int_equal(vsh_octa_shader_set_light(&lv, lights[li]), VSH_OK);
            assert_int_equal(vsh_octa_shader_set_light(&plain, lights[li]), VSH_OK);
            assert_int_equal(vsh_shade(&plain, octa, rgba, N), VSH_OK);
            assert_int_equal(vsh_shade(&lv, octa, with, N), VSH_OK);
            size_t differ = 0;
            for (size_t i = 0; i < N; i++)
                differ += rgba[i] != with[i];
            TU_CHECK(&t, differ == 0, "light %u: %zu words differ with a level table attached", li, differ);
        }
        free(with);
        free(levels);
        free(lut2);
    }
    /* errors */
    vsh_shader q;
    fx_shader(&q, VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, tables, tbytes, NULL, mtab, mbytes, 1, VSH_ONE_SIDED);
    TU_CHECK(&t, vsh_octa_shader_set_light(&q, lights[0]) == VSH_ERR_LAYOUT, "a quarter shader accepted");
    TU_CHECK(&t, vsh_octa_shader_set_light(NULL, lights[0]) == VSH_ERR_NULL, "NULL shader accepted");
    TU_CHECK(&t, vsh_shade(&q, octa, rgba, 1) == VSH_ERR_NULL, "the refused shader got a light");
    free(dirs);
    free(nl);
    free(rgba);
    free(sph);
    free(octa);
    free(lut);
    free(mtab);
    free(tables);
    tu_tally_done(&t);
}

/* ---- what the accuracy is: octa against the paper's 8 + 8-bit code -------- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static void test_angular_error(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "angular error of the codes over uniform directions");
    const unsigned N = 1000000;
    double *eo = tu_alloc(N * sizeof(double)), *es = tu_alloc(N * sizeof(double));
    unsigned char *seen_o = calloc(65536, 1), *seen_s = calloc(65536, 1);
    assert_non_null(seen_o);
    assert_non_null(seen_s);
    double so = 0.0, ss = 0.0, sa = 0.0, ma = 0.0;
    unsigned long not_nearest = 0;
    tu_rng r;
    tu_seed(&r, 0x616E676Cu);
    for (unsigned i = 0; i < N; i++) {
        double d[3], c[3];
        int32_t g[3];
        uint32_t m, code, p, th;
        random_unit(&r, d);
        scaled(d, 16777216.0, g); /* 2^24: the integer direction is within 1e-7 rad of d */
        assert_int_equal(vsh_octa_encode_gradient(g, 0, &m, &code), VSH_OK);
        assert_int_equal(vsh_encode_gradient(g, 0, &m, &p, &th), VSH_OK);
        ref_dir(code, c);
        eo[i] = or_angle(d, c);
        or_code_dir(p, th, c);
        es[i] = or_angle(d, c);
        /* informational: the angle-nearest of the 3 x 3 grid points around the
         * code (double; the library rounds on the map, octa.h) */
        double best = eo[i];
        for (int du = -1; du <= 1; du++)
            for (int dv = -1; dv <= 1; dv++) {
                int u = (int)(code >> 8) + du, v = (int)(code & 255u) + dv;
                if (u < 1 || u > 255 || v < 1 || v > 255) continue;
                double cn[3];
                ref_dir((uint32_t)(u << 8 | v), cn);
                double a = or_angle(d, cn);
                if (a < best) best = a;
            }
        if (best < eo[i]) not_nearest++;
        sa += best * best;
        if (best > ma) ma = best;
        so += eo[i] * eo[i];
        ss += es[i] * es[i];
        seen_o[code] = 1;
        seen_s[(p << 8) | th] = 1;
        TU_CHECK(&t, eo[i] <= OCTA_ANGLE_BOUND + 1e-6, "octa: d=(%.6f,%.6f,%.6f) code 0x%04x angle %.5f deg", d[0], d[1],
                 d[2], code, eo[i] * 180.0 / OR_PI);
        TU_CHECK(&t, es[i] <= SPHERE_ANGLE_BOUND + 1e-6, "sphere: d=(%.6f,%.6f,%.6f) angle %.5f deg", d[0], d[1], d[2],
                 es[i] * 180.0 / OR_PI);
    }
    unsigned uo = 0, us = 0;
    for (unsigned k = 0; k < 65536u; k++) {
        uo += seen_o[k];
        us += seen_s[k];
    }
    qsort(eo, N, sizeof(double), cmp_double);
    qsort(es, N, sizeof(double), cmp_double);
    const double deg = 180.0 / OR_PI;
    printf("  %u uniform directions, angle to the code's direction (degrees):\n", N);
    printf("    code            max      RMS      median   99th pct   codes hit\n");
    printf("    octa 8+8     %8.4f %8.4f %8.4f %8.4f    %u\n", eo[N - 1] * deg, sqrt(so / N) * deg, eo[N / 2] * deg,
           eo[N / 100 * 99] * deg, uo);
    printf("    spherical 8+8 %7.4f %8.4f %8.4f %8.4f    %u\n", es[N - 1] * deg, sqrt(ss / N) * deg, es[N / 2] * deg,
           es[N / 100 * 99] * deg, us);
    printf("    (derived bounds: octa %.4f, spherical %.4f)\n", OCTA_ANGLE_BOUND * deg, SPHERE_ANGLE_BOUND * deg);
    printf("    informational, not the library: the angle-nearest of the 3x3 octa grid points would give max %.4f,\n"
           "    RMS %.4f; the map-nearest code is not the angle-nearest for %.2f%% of directions\n",
           ma * deg, sqrt(sa / N) * deg, 100.0 * (double)not_nearest / N);
    /* the comparison the trade-off rests on must hold */
    TU_CHECK(&t, sqrt(so / N) < sqrt(ss / N), "octa RMS %.5f not below spherical %.5f", sqrt(so / N) * deg,
             sqrt(ss / N) * deg);
    free(seen_s);
    free(seen_o);
    free(es);
    free(eo);
    tu_tally_done(&t);
}

/* ---- normalization -------------------------------------------------------- */

static void test_normalize_words(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "octa normalize: word = (classify, magnitude, octa code of -gradient); slabs; errors");
    tu_rng r;
    tu_seed(&r, 0x6E6F6374u);
    const uint32_t nx = 9, ny = 7, nz = 6;
    int32_t vals[9 * 7 * 6];
    for (unsigned i = 0; i < nx * ny * nz; i++) vals[i] = (i % 5 == 0) ? 1000 : tu_range(&r, -32768, 32767);
    vsh_volume v;
    void *data = fx_volume(VSH_SCALAR_S16, nx, ny, nz, vals, &v);
    size_t maplen;
    uint8_t *map = fx_classify_map(VSH_SCALAR_S16, 8, &maplen);
    vsh_normalize_params p;
    memset(&p, 0, sizeof p);
    p.classify = map;
    p.classify_shift = 8;
    p.weight_q8[0] = 2u * VSH_WEIGHT_ONE;
    p.weight_q8[1] = 3u * VSH_WEIGHT_ONE;
    p.weight_q8[2] = 16u * VSH_WEIGHT_ONE;
    p.mag_shift = 4;
    size_t n = (size_t)nx * ny * nz;
    uint32_t *out = tu_alloc((n + 1u) * 4u), *slab = tu_alloc(n * 4u), *sph = tu_alloc(n * 4u);
    out[n] = 0xCAFEF00Du;
    assert_int_equal(vsh_octa_normalize(&v, &p, out, n), VSH_OK);
    assert_int_equal(vsh_normalize(&v, &p, sph, n), VSH_OK);
    TU_CHECK(&t, out[n] == 0xCAFEF00Du, "wrote past the output");
    for (uint32_t z = 0; z < nz; z++)
        for (uint32_t y = 0; y < ny; y++)
            for (uint32_t x = 0; x < nx; x++) {
                size_t i = ((size_t)z * ny + y) * nx + x;
                int32_t g[3];
                uint32_t m, code;
                assert_int_equal(vsh_gradient(&v, p.weight_q8, x, y, z, g), VSH_OK);
                int32_t nrm_q8[3] = {-g[0], -g[1], -g[2]}, nrm[3];
                uint32_t shift;
                assert_int_equal(vsh_gradient_encoder_input(nrm_q8, p.mag_shift, nrm, &shift), VSH_OK);
                assert_int_equal(vsh_octa_encode_gradient(nrm, shift, &m, &code), VSH_OK);
                TU_CHECK(&t, code == ref_code(nrm[0], nrm[1], nrm[2]), "(%u,%u,%u): reference code", x, y, z);
                uint32_t want = (vsh_voxel_material(sph[i]) << 24) | (m << 16) | code;
                TU_CHECK(&t, out[i] == want, "(%u,%u,%u): 0x%08x want 0x%08x", x, y, z, out[i], want);
            }
    for (uint32_t z0 = 0; z0 < nz; z0++)
        for (uint32_t z1 = z0 + 1u; z1 <= nz; z1++) {
            size_t cnt = (size_t)(z1 - z0) * nx * ny;
            assert_int_equal(vsh_octa_normalize_slab(&v, &p, z0, z1, slab, cnt), VSH_OK);
            TU_CHECK(&t, memcmp(slab, out + (size_t)z0 * nx * ny, cnt * 4u) == 0, "slab %u..%u differs", z0, z1);
        }
    TU_CHECK(&t, vsh_octa_normalize(NULL, &p, out, n) == VSH_ERR_NULL, "NULL volume");
    TU_CHECK(&t, vsh_octa_normalize(&v, NULL, out, n) == VSH_ERR_NULL, "NULL params");
    TU_CHECK(&t, vsh_octa_normalize(&v, &p, NULL, n) == VSH_ERR_NULL, "NULL out");
    TU_CHECK(&t, vsh_octa_normalize(&v, &p, out, n - 1u) == VSH_ERR_SIZE, "short out");
    TU_CHECK(&t, vsh_octa_normalize(&v, &p, tu_offset(out, 2), n) == VSH_ERR_ALIGN, "misaligned out");
    TU_CHECK(&t, vsh_octa_normalize_slab(&v, &p, 3, 3, out, n) == VSH_ERR_RANGE, "empty slab");
    TU_CHECK(&t, vsh_octa_normalize_slab(&v, &p, 0, nz + 1u, out, n) == VSH_ERR_RANGE, "slab past the end");
    p.mag_shift = 25;
    TU_CHECK(&t, vsh_octa_normalize(&v, &p, out, n) == VSH_ERR_RANGE, "mag_shift 25");
    p.mag_shift = 4;
    p.weight_q8[1] = 0;
    TU_CHECK(&t, vsh_octa_normalize(&v, &p, out, n) == VSH_ERR_RANGE, "weight 0");
    p.weight_q8[1] = 3u * VSH_WEIGHT_ONE;
    v.nz = 0;
    TU_CHECK(&t, vsh_octa_normalize(&v, &p, out, n) == VSH_ERR_RANGE, "zero dimension");
    free(sph);
    free(slab);
    free(out);
    free(map);
    free(data);
    tu_tally_done(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_decode_every_code),
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_encode_reference),
        cmocka_unit_test(test_encode_rules),
        cmocka_unit_test(test_lut_entries),
        cmocka_unit_test(test_shade_against_lambert),
        cmocka_unit_test(test_angular_error),
        cmocka_unit_test(test_normalize_words),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
