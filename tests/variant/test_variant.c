/* test_variant.c - one accuracy variant (built per -DVSHV_ANGLE_BITS, -DVSHV_ENTRY_BITS) against double precision, itself and the main library.
 *
 * Bounds, derived here:
 *   entry      |E(k, d) - 2^Q cos(k pi/N) cos^2(d pi/N)| <= 1/2 LSB + the
 *              integer cosine's share: three Q30 factors each within a few
 *              LSB of 2^-30 give < 2^-24 relative, under 1e-3 LSB at Q = 14.
 *   N.L        F + G of a (normal, light) code pair within 2 * (1/2 + 1e-3)
 *              LSB of the exact dot product of the two code directions
 *              (clamping to [-1, 1] only brings it closer).
 *   encoder    the direction of an integer vector lies in its phi bin
 *              [p, p + 1) pi/N, and within half a theta step pi/N of its theta
 *              code, up to the CORDIC's angle error (inputs scaled to
 *              2^26: about 2^-24 rad; 1e-6 rad allowed).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "variant_config.h"
#include "volshade.h"

#define N VSHV_N
#define PI 3.14159265358979323846
#define ENTRY_SLACK 1e-3 /* LSB: the integer cosine's share, see above */
#define ANGLE_SLACK 1e-6 /* rad: the CORDIC's */

static const vshv_layout table_layouts[3] = {VSHV_LAYOUT_PAPER768, VSHV_LAYOUT_PAPER128, VSHV_LAYOUT_QUARTER};
static void *tables[3];
static uint32_t materials[VSH_MATERIAL_ROW_WORDS * 2u];
static const vsh_material material_defs[2] = {{3277, 29491, 240, 230, 210, 255}, {0, 32768, 100, 200, 50, 128}};

static double exact_entry(int32_t k, int32_t d)
{
    double c = cos((double)k * PI / N), h = cos((double)d * PI / N);
    return ldexp(c * h * h, VSHV_Q);
}

static void code_dir(uint32_t p, uint32_t t, double v[3])
{
    double phi = ((double)p + 0.5) * PI / N, theta = (double)t * 2.0 * PI / N;
    v[0] = sin(phi) * cos(theta);
    v[1] = sin(phi) * sin(theta);
    v[2] = cos(phi);
}

static uint32_t next_random(uint32_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

static int setup(void **state)
{
    (void)state;
    for (int i = 0; i < 3; ++i) {
        size_t bytes = VSHV_NAME(table_bytes)(table_layouts[i]);
        tables[i] = malloc(bytes);
        if (tables[i] == NULL || VSHV_NAME(tables_build)(table_layouts[i], tables[i], bytes) != VSH_OK)
            return -1;
    }
    return vsh_material_table_build(material_defs, 2, materials, sizeof materials) == VSH_OK ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    for (int i = 0; i < 3; ++i)
        free(tables[i]);
    return 0;
}

/* Every entry of every layout, where the layout puts it, against double. */
static void test_tables_vs_double(void **state)
{
    (void)state;
    double worst = 0.0;
    long checked = 0, bad = 0;
    const vshv_entry *f = tables[0];
    const vshv_entry *g = f + (size_t)3 * N * N;
    for (int32_t r = 0; r < (int32_t)(3 * N); ++r)
        for (int32_t d = 0; d < (int32_t)N; ++d) {
            double ef = fabs(f[(size_t)r * N + (size_t)d] - exact_entry(r - (int32_t)N, d));
            double eg = fabs(g[(size_t)r * N + (size_t)d] - exact_entry(r - (int32_t)N, d + (int32_t)(N / 2)));
            worst = fmax(worst, fmax(ef, eg));
            bad += (ef > 0.5 + ENTRY_SLACK) + (eg > 0.5 + ENTRY_SLACK);
            checked += 2;
        }
    const vshv_entry *t = tables[1];
    for (int32_t k = 0; k <= (int32_t)N; ++k)
        for (int32_t d = 0; d < (int32_t)N; ++d) {
            double e = fabs(t[(size_t)k * N + (size_t)d] - exact_entry(k, d));
            worst = fmax(worst, e);
            bad += e > 0.5 + ENTRY_SLACK;
            ++checked;
        }
    const vshv_entry *q = tables[2];
    for (int32_t k = 0; k <= (int32_t)(N / 2); ++k)
        for (int32_t d = 0; d <= (int32_t)(N / 2); ++d) {
            double e = fabs(q[(size_t)k * (N / 2 + 1) + (size_t)d] - exact_entry(k, d));
            worst = fmax(worst, e);
            bad += e > 0.5 + ENTRY_SLACK;
            ++checked;
        }
    printf("  %s: %ld entries, worst |entry - exact| %.6f LSB of Q1.%d (bound %.3f)\n", VSHV_CONFIG_NAME, checked,
           worst, VSHV_Q, 0.5 + ENTRY_SLACK);
    assert_int_equal(bad, 0);
    assert_true(q[0] == VSHV_ONE); /* E(0, 0) = 1 exactly */
}

static void shade_codes(vshv_layout layout, const void *t, uint32_t pl, uint32_t tl, vsh_sides sides,
                        const uint32_t *voxels, uint32_t *out, int32_t *nl, size_t n)
{
    vshv_shader s;
    assert_int_equal(VSHV_NAME(shader_init)(&s, layout, t, VSHV_NAME(table_bytes)(layout), materials, sizeof materials,
                                            2, sides, pl, tl),
                     VSH_OK);
    VSHV_NAME(kernels).kernel[layout - 1](&s, voxels, out, n);
    VSHV_NAME(shade_nl)(&s, voxels, nl, n);
}

/* For lights at the poles, the equator, both sides of the theta seam and a
 * few others: every normal code gives the same words and N.L in every
 * layout and the LUT, and N.L is within the bound of the exact dot product. */
static void test_layouts_identical(void **state)
{
    (void)state;
    const size_t codes = (size_t)N * N;
    uint32_t *voxels = malloc(codes * 4), *ref_out = malloc(codes * 4), *out = malloc(codes * 4);
    int32_t *ref_nl = malloc(codes * 4), *nl = malloc(codes * 4);
    void *lut = malloc(VSHV_NAME(table_bytes)(VSHV_LAYOUT_LUT));
    assert_non_null(voxels);
    assert_non_null(ref_out);
    assert_non_null(out);
    assert_non_null(ref_nl);
    assert_non_null(nl);
    assert_non_null(lut);
    const uint32_t lights[][2] = {{0, 0},         {N - 1, 0},     {N / 2, 0},         {N / 2 - 1, N - 1},
                                  {1, 1},         {N / 4, N / 2}, {3 * N / 4, N / 4}, {N / 3, 2 * N / 3}};
    const size_t n_lights = N >= 1024 ? 4 : sizeof lights / sizeof lights[0];
    double worst = 0.0;
    long bad_nl = 0, differ = 0;
    for (size_t c = 0; c < codes; ++c)
        voxels[c] = VSHV_NAME(pack)((uint32_t)(c & 1u), 1u + (uint32_t)(c % VSHV_MAG_MAX), (uint32_t)(c / N),
                                    (uint32_t)(c % N));
    for (size_t li = 0; li < n_lights; ++li) {
        const uint32_t pl = lights[li][0], tl = lights[li][1];
        double l[3];
        code_dir(pl, tl, l);
        for (int sides = 0; sides < 2; ++sides) {
            shade_codes(VSHV_LAYOUT_PAPER768, tables[0], pl, tl, (vsh_sides)sides, voxels, ref_out, ref_nl, codes);
            for (int i = 1; i < 4; ++i) {
                const void *t = tables[i < 3 ? i : 0];
                if (i == 3) {
                    assert_int_equal(VSHV_NAME(lut_build)(VSHV_LAYOUT_QUARTER, tables[2], pl, tl, lut,
                                                          VSHV_NAME(table_bytes)(VSHV_LAYOUT_LUT)),
                                     VSH_OK);
                    t = lut;
                }
                shade_codes((vshv_layout)(i + 1), t, pl, tl, (vsh_sides)sides, voxels, out, nl, codes);
                differ += memcmp(out, ref_out, codes * 4) != 0 || memcmp(nl, ref_nl, codes * 4) != 0;
            }
        }
        vshv_shader s;
        assert_int_equal(VSHV_NAME(shader_init)(&s, VSHV_LAYOUT_PAPER128, tables[1],
                                                VSHV_NAME(table_bytes)(VSHV_LAYOUT_PAPER128), materials,
                                                sizeof materials, 2, VSH_ONE_SIDED, pl, tl),
                         VSH_OK);
        for (size_t c = 0; c < codes; ++c) {
            double v[3];
            code_dir((uint32_t)(c / N), (uint32_t)(c % N), v);
            double exact = v[0] * l[0] + v[1] * l[1] + v[2] * l[2];
            double e = fabs(ldexp(VSHV_NAME(code_nl)(&s, (uint32_t)c), -VSHV_Q) - exact) * ldexp(1.0, VSHV_Q);
            worst = fmax(worst, e);
            bad_nl += e > 2.0 * (0.5 + ENTRY_SLACK);
        }
    }
    printf("  %s: %zu lights x %zu codes x 2 sides: layouts differing %ld; worst |N.L - exact| %.4f LSB (bound %.3f)\n",
           VSHV_CONFIG_NAME, n_lights, codes, differ, worst, 2.0 * (0.5 + ENTRY_SLACK));
    assert_int_equal(differ, 0);
    assert_int_equal(bad_nl, 0);
    free(voxels);
    free(ref_out);
    free(out);
    free(ref_nl);
    free(nl);
    free(lut);
}

static void check_round_trip(const int32_t g[3], double *worst_phi, double *worst_theta, long *bad)
{
    uint32_t m, p, t;
    assert_int_equal(VSHV_NAME(encode_gradient)(g, 0, &m, &p, &t), VSH_OK);
    assert_true(p < N && t < N && m >= 1u && m <= VSHV_MAG_MAX);
    double len = sqrt((double)g[0] * g[0] + (double)g[1] * g[1] + (double)g[2] * g[2]);
    double phi = acos((double)g[2] / len);
    double lo = p * PI / N, hi = (p + 1) * PI / N;
    double out_phi = phi < lo ? lo - phi : (phi > hi ? phi - hi : 0.0);
    *worst_phi = fmax(*worst_phi, out_phi);
    *bad += out_phi > ANGLE_SLACK;
    if (g[0] != 0 || g[1] != 0) {
        double theta = atan2((double)g[1], (double)g[0]);
        double d = remainder(theta - t * 2.0 * PI / N, 2.0 * PI);
        /* under VSH_OPT_ZERO_CODE a phi-0 code may take theta one step over
         * (code 0 is the zero gradient's), where theta moves a normal least */
        double over = fabs(d) - PI / N - (VSH_OPT_ZERO_CODE && p == 0u ? 2.0 * PI / N : 0.0);
        *worst_theta = fmax(*worst_theta, fabs(d) / (PI / N));
        *bad += over > ANGLE_SLACK;
    }
}

static void test_encoder_round_trip(void **state)
{
    (void)state;
    uint32_t seed = 0x1234567u;
    double worst_phi = 0.0, worst_theta = 0.0;
    long bad = 0;
    for (int i = 0; i < 200000; ++i) {
        int32_t g[3];
        const uint32_t range = 1u << (1u + (uint32_t)(i % 25)); /* small and large gradients */
        for (int a = 0; a < 3; ++a)
            g[a] = (int32_t)(next_random(&seed) % (2u * range + 1u)) - (int32_t)range;
        if (g[0] == 0 && g[1] == 0 && g[2] == 0)
            continue;
        check_round_trip(g, &worst_phi, &worst_theta, &bad);
    }
    printf("  %s: 200,000 gradients: phi outside its bin by at most %.3g rad; theta within %.4f of half a step\n",
           VSHV_CONFIG_NAME, worst_phi, worst_theta);
    assert_int_equal(bad, 0);
}

static void encode(int32_t x, int32_t y, int32_t z, uint32_t *m, uint32_t *p, uint32_t *t)
{
    const int32_t g[3] = {x, y, z};
    assert_int_equal(VSHV_NAME(encode_gradient)(g, 0, m, p, t), VSH_OK);
}

/* Poles, the three phi edges, the theta seam, magnitude limits. */
static void test_poles_and_seam(void **state)
{
    (void)state;
    uint32_t m, p, t;
    encode(0, 0, 5, &m, &p, &t); /* theta 1 under VSH_OPT_ZERO_CODE: code 0 is the zero gradient's */
    assert_true(p == 0 && t == (VSH_OPT_ZERO_CODE ? 1u : 0u) && m == 3); /* round(5 / 2) */
    encode(0, 0, 0, &m, &p, &t);
    assert_true(p == 0 && t == 0 && m == 0);
    encode(0, 0, -5, &m, &p, &t);
    assert_true(p == N - 1 && t == 0);
    encode(3, 4, 5, &m, &p, &t); /* phi = pi/4 exactly: the bin above the edge */
    assert_int_equal(p, N / 4);
    encode(3, 4, -5, &m, &p, &t);
    assert_int_equal(p, 3 * N / 4);
    encode(7, -2, 0, &m, &p, &t);
    assert_int_equal(p, N / 2);
    /* theta just below 2 pi rounds to 0, just below the half step to 0, just above to 1 */
    encode(1000000, -1, 0, &m, &p, &t);
    assert_int_equal(t, 0);
    const double step = 2.0 * PI / N;
    encode((int32_t)lround(1e6 * cos(0.49 * step)), (int32_t)lround(1e6 * sin(0.49 * step)), 0, &m, &p, &t);
    assert_int_equal(t, 0);
    encode((int32_t)lround(1e6 * cos(0.51 * step)), (int32_t)lround(1e6 * sin(0.51 * step)), 0, &m, &p, &t);
    assert_int_equal(t, 1);
    encode((int32_t)lround(1e6 * cos(-0.51 * step)), (int32_t)lround(1e6 * sin(-0.51 * step)), 0, &m, &p, &t);
    assert_int_equal(t, N - 1);
    /* magnitude: at least 1, saturating at 2^M - 1 */
    encode(1, 0, 0, &m, &p, &t);
    assert_int_equal(m, 1);
    encode(1 << 24, 0, 0, &m, &p, &t);
    assert_int_equal(m, VSHV_MAG_MAX);
    /* the voxel word's fields */
    uint32_t w = VSHV_NAME(pack)(0xAB, VSHV_MAG_MAX, N - 1, 1);
    assert_int_equal(w >> 24, 0xAB);
    assert_int_equal((w >> VSHV_MAG_SHIFT) & VSHV_MAG_MAX, VSHV_MAG_MAX);
    assert_int_equal((w >> VSHV_PHI_SHIFT) & VSHV_CODE_MASK, N - 1);
    assert_int_equal(w & VSHV_CODE_MASK, 1);
}

/* A zero gradient is the reserved code and every kernel shades it ambient. */
static void test_zero_gradient(void **state)
{
    (void)state;
    uint32_t m, p, t;
    encode(0, 0, 0, &m, &p, &t);
    assert_true(m == 0 && p == 0 && t == 0);
    void *lut = malloc(VSHV_NAME(table_bytes)(VSHV_LAYOUT_LUT));
    assert_non_null(lut);
    uint32_t pl, tl;
    assert_int_equal(VSHV_NAME(light_from_vector)(0, 0, 1, &pl, &tl), VSH_OK);
    assert_int_equal(VSHV_NAME(lut_build)(VSHV_LAYOUT_PAPER768, tables[0], pl, tl, lut,
                                          VSHV_NAME(table_bytes)(VSHV_LAYOUT_LUT)),
                     VSH_OK);
    /* phi 0 faces the light: lit if it had a gradient, ambient without */
    const uint32_t voxels[2] = {VSHV_NAME(pack)(1, 0, 0, 0), VSHV_NAME(pack)(1, 1, 0, 0)};
    for (int i = 0; i < 4; ++i) {
        uint32_t out[2];
        int32_t nl[2];
        shade_codes((vshv_layout)(i + 1), i < 3 ? tables[i] : lut, pl, tl, VSH_TWO_SIDED, voxels, out, nl, 2);
        assert_int_equal(nl[0], 0);
        assert_int_equal(out[0], materials[VSH_MATERIAL_ROW_WORDS]); /* material 1, level 0 */
        assert_true(nl[1] > VSHV_ONE * 99 / 100);
    }
    free(lut);
}

static void test_errors(void **state)
{
    (void)state;
    vshv_shader s;
    uint32_t m, p, t;
    const int32_t big[3] = {1 << 26, 0, 0};
    static vshv_entry small[4];
    assert_int_equal(VSHV_NAME(tables_build)(VSHV_LAYOUT_QUARTER, NULL, 100), VSH_ERR_NULL);
    assert_int_equal(VSHV_NAME(tables_build)(VSHV_LAYOUT_LUT, small, sizeof small), VSH_ERR_LAYOUT);
    assert_int_equal(VSHV_NAME(tables_build)(VSHV_LAYOUT_QUARTER, small, sizeof small), VSH_ERR_SIZE);
    assert_int_equal(VSHV_NAME(lut_build)(VSHV_LAYOUT_QUARTER, tables[2], N, 0, small, sizeof small), VSH_ERR_RANGE);
    assert_int_equal(VSHV_NAME(encode_gradient)(big, 0, &m, &p, &t), VSH_ERR_RANGE);
    assert_int_equal(VSHV_NAME(encode_gradient)(NULL, 0, &m, &p, &t), VSH_ERR_NULL);
    assert_int_equal(VSHV_NAME(light_from_vector)(0, 0, 0, &p, &t), VSH_ERR_ZERO);
    assert_int_equal(VSHV_NAME(shader_init)(&s, VSHV_LAYOUT_QUARTER, tables[2], 2, materials, sizeof materials, 2,
                                            VSH_ONE_SIDED, 0, 0),
                     VSH_ERR_SIZE);
    assert_int_equal(VSHV_NAME(shader_init)(&s, VSHV_LAYOUT_QUARTER, tables[2], 1u << 30, materials, sizeof materials,
                                            2, VSH_ONE_SIDED, N, 0),
                     VSH_ERR_RANGE);
    assert_int_equal(VSHV_NAME(shader_init)(&s, (vshv_layout)9, tables[2], 1u << 30, materials, sizeof materials, 2,
                                            VSH_ONE_SIDED, 0, 0),
                     VSH_ERR_LAYOUT);
    assert_int_equal(VSHV_NAME(ops).angle_bits, VSHV_A);
    assert_int_equal(VSHV_NAME(ops).entry_bits, VSHV_ENTRY_BITS);
}

#if VSHV_ANGLE_BITS == 8 && VSHV_ENTRY_BITS == 16
/* The anchor: 8+8 bits with Q1.14 entries is the main library, bit for bit. */
static void test_equals_main_library(void **state)
{
    (void)state;
    static const vsh_layout main_layouts[3] = {VSH_LAYOUT_PAPER768, VSH_LAYOUT_PAPER128, VSH_LAYOUT_QUARTER};
    static const vsh_kernel main_kernels[3] = {VSH_KERNEL_PAPER768, VSH_KERNEL_PAPER128, VSH_KERNEL_QUARTER};
    for (int i = 0; i < 3; ++i) {
        size_t bytes = 0;
        assert_int_equal(vsh_tables_size(main_layouts[i], &bytes), VSH_OK);
        assert_int_equal(bytes, VSHV_NAME(table_bytes)(table_layouts[i]));
        vsh_q14 *m = malloc(bytes);
        assert_non_null(m);
        assert_int_equal(vsh_tables_build(main_layouts[i], m, bytes), VSH_OK);
        assert_memory_equal(m, tables[i], bytes);
        free(m);
    }
    uint32_t seed = 99u;
    for (int i = 0; i < 300000; ++i) {
        int32_t g[3];
        const uint32_t range = 1u << (uint32_t)(i % 25);
        for (int a = 0; a < 3; ++a)
            g[a] = (int32_t)(next_random(&seed) % (2u * range + 1u)) - (int32_t)range;
        if (i % 7 == 0)
            g[i % 3] = 0; /* axis planes and axes too */
        for (uint32_t shift = 0; shift <= 24; shift += 8) {
            uint32_t m1, p1, t1, m2, p2, t2;
            assert_int_equal(vsh_encode_gradient(g, shift, &m1, &p1, &t1), VSH_OK);
            assert_int_equal(VSHV_NAME(encode_gradient)(g, shift, &m2, &p2, &t2), VSH_OK);
            if (m1 != m2 || p1 != p2 || t1 != t2)
                fail_msg("g = (%d, %d, %d) shift %u: main (%u, %u, %u), variant (%u, %u, %u)", g[0], g[1], g[2], shift,
                         m1, p1, t1, m2, p2, t2);
        }
    }
    uint32_t *voxels = malloc(65536 * 4), *a = malloc(65536 * 4), *b = malloc(65536 * 4);
    vsh_q14 *main_lut = malloc(VSH_LUT_BYTES);
    void *lut = malloc(VSH_LUT_BYTES);
    assert_true(voxels && a && b && main_lut && lut);
    for (uint32_t c = 0; c < 65536; ++c)
        voxels[c] = vsh_voxel_pack(c & 1u, c % 7u, c >> 8, c & 255u);
    const uint32_t lights[][2] = {{0, 0}, {255, 0}, {128, 255}, {127, 1}, {37, 201}, {200, 64}};
    for (size_t li = 0; li < sizeof lights / sizeof lights[0]; ++li)
        for (int sides = 0; sides < 2; ++sides)
            for (int i = 0; i < 4; ++i) {
                vsh_shader ms;
                vsh_shader_config c = {0};
                vsh_light light;
                assert_int_equal(vsh_light_from_codes(lights[li][0], lights[li][1], &light), VSH_OK);
                c.kernel = i < 3 ? main_kernels[i] : VSH_KERNEL_LUT;
                c.layout = i < 3 ? main_layouts[i] : VSH_LAYOUT_QUARTER;
                c.tables = i < 3 ? tables[i] : tables[2];
                assert_int_equal(vsh_tables_size(c.layout, &c.table_bytes), VSH_OK);
                c.lut = main_lut;
                c.lut_bytes = VSH_LUT_BYTES;
                c.materials = materials;
                c.material_bytes = sizeof materials;
                c.n_materials = 2;
                c.sides = (vsh_sides)sides;
                assert_int_equal(vsh_shader_init(&ms, &c), VSH_OK);
                assert_int_equal(vsh_shader_set_light(&ms, light), VSH_OK);
                assert_int_equal(vsh_shade(&ms, voxels, a, 65536), VSH_OK);
                const void *t = tables[i < 3 ? i : 0];
                if (i == 3) {
                    assert_int_equal(VSHV_NAME(lut_build)(VSHV_LAYOUT_PAPER128, tables[1], lights[li][0],
                                                          lights[li][1], lut, VSH_LUT_BYTES),
                                     VSH_OK);
                    assert_memory_equal(lut, main_lut, VSH_LUT_BYTES);
                    t = lut;
                }
                vshv_shader vs;
                assert_int_equal(VSHV_NAME(shader_init)(&vs, (vshv_layout)(i + 1), t,
                                                        VSHV_NAME(table_bytes)((vshv_layout)(i + 1)), materials,
                                                        sizeof materials, 2, (vsh_sides)sides, lights[li][0],
                                                        lights[li][1]),
                                 VSH_OK);
                VSHV_NAME(kernels).kernel[i](&vs, voxels, b, 65536);
                assert_memory_equal(a, b, 65536 * 4);
            }
    printf("  a8e16 = main library: tables of 3 layouts, 1.2 M encodings, 6 lights x 2 sides x 4 kernels x 65,536 codes\n");
    free(voxels);
    free(a);
    free(b);
    free(main_lut);
    free(lut);
}
#endif

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tables_vs_double),
        cmocka_unit_test(test_layouts_identical),
        cmocka_unit_test(test_encoder_round_trip),
        cmocka_unit_test(test_poles_and_seam),
        cmocka_unit_test(test_zero_gradient),
        cmocka_unit_test(test_errors),
#if VSHV_ANGLE_BITS == 8 && VSHV_ENTRY_BITS == 16
        cmocka_unit_test(test_equals_main_library),
#endif
    };
    return cmocka_run_group_tests_name(VSHV_CONFIG_NAME, tests, setup, teardown);
}
