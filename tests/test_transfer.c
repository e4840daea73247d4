/* test_transfer.c - transfer.h's ramps, classification and opacity table against a double-precision reference. */
#include "support/fixture.h"
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "volshade.h"

/* ---- the reference: the same definitions in double ---------------------------------------- */

/* The exact (unrounded) level of a ramp at v, written from transfer.h's definition. */
static double ref_level(const vsh_tf_point *p, uint32_t n, double v)
{
    uint32_t i;
    if (v < p[0].value)
        return p[0].level;
    if (v >= p[n - 1].value)
        return p[n - 1].level;
    for (i = 0; i + 1 < n; ++i)
        if (p[i].value <= v && v < p[i + 1].value) {
            const double t = (v - p[i].value) / (double)(p[i + 1].value - p[i].value);
            return p[i].level + t * ((double)p[i + 1].level - p[i].level);
        }
    return p[n - 1].level;
}

static double ref_channel(const vsh_tf_colour_point *p, uint32_t n, double v, int ch)
{
    vsh_tf_point q[VSH_TF_MAX_POINTS];
    uint32_t i;
    for (i = 0; i < n; ++i) {
        q[i].value = p[i].value;
        q[i].level = (vsh_uq15)(ch == 0 ? p[i].r : ch == 1 ? p[i].g : p[i].b);
    }
    return ref_level(q, n, v);
}

/* Random sorted ramp of n points over lo .. hi (steps included when equal values are drawn). */
static void random_ramp(tu_rng *r, vsh_tf_point *p, uint32_t n, int32_t lo, int32_t hi)
{
    uint32_t i, j;
    for (i = 0; i < n; ++i) {
        p[i].value = tu_range(r, lo, hi);
        p[i].level = (vsh_uq15)tu_below(r, VSH_UQ15_ONE + 1u);
    }
    for (i = 1; i < n; ++i)
        for (j = i; j > 0 && p[j - 1].value > p[j].value; --j) {
            const vsh_tf_point t = p[j];
            p[j] = p[j - 1];
            p[j - 1] = t;
        }
}

/* ---- vsh_tf_eval ----------------------------------------------------------------------------- */

/* Every value of a ramp's neighbourhood: within half a level of the exact value, and never
 * outside the two points' levels. */
static double worst_eval_error(const vsh_tf_point *p, uint32_t n, int32_t lo, int32_t hi)
{
    double worst = 0.0;
    int32_t v;
    for (v = lo; v <= hi; ++v) {
        vsh_uq15 got = 0;
        assert_int_equal(vsh_tf_eval(p, n, v, &got), VSH_OK);
        {
            const double want = ref_level(p, n, v), err = fabs(got - want);
            if (err > worst)
                worst = err;
            if (err > 0.5 + 1e-9)
                fail_msg("value %d: got %u, exact %.6f", (int)v, (unsigned)got, want);
        }
    }
    return worst;
}

static void test_eval_hard_cases(void **state)
{
    (void)state;
    /* one point: constant everywhere */
    const vsh_tf_point one[] = {{100, 12345}};
    /* all values equal: a step, the later point's level at the value itself */
    const vsh_tf_point step[] = {{0, 0}, {0, 32768}};
    const vsh_tf_point step3[] = {{-5, 100}, {-5, 200}, {-5, 300}};
    /* extreme slopes: 0 -> 1 over one value, and 1 -> 0 across the whole value range */
    const vsh_tf_point steep[] = {{1000, 0}, {1001, 32768}};
    const vsh_tf_point flat[] = {{VSH_TF_VALUE_MIN, 32768}, {VSH_TF_VALUE_MAX, 0}};
    const vsh_tf_point halves[] = {{0, 0}, {2, 1}}; /* exact half at v = 1: away from y_0 */
    const vsh_tf_point down_halves[] = {{0, 1}, {2, 0}};
    vsh_uq15 y = 7;
    assert_true(worst_eval_error(one, 1, -200, 400) == 0.0);
    assert_int_equal(vsh_tf_eval(step, 2, -1, &y), VSH_OK);
    assert_int_equal(y, 0);
    assert_int_equal(vsh_tf_eval(step, 2, 0, &y), VSH_OK);
    assert_int_equal(y, 32768);
    assert_int_equal(vsh_tf_eval(step3, 3, -5, &y), VSH_OK);
    assert_int_equal(y, 300);
    assert_int_equal(vsh_tf_eval(step3, 3, -6, &y), VSH_OK);
    assert_int_equal(y, 100);
    worst_eval_error(steep, 2, 990, 1010);
    assert_int_equal(vsh_tf_eval(steep, 2, 1000, &y), VSH_OK);
    assert_int_equal(y, 0);
    assert_int_equal(vsh_tf_eval(steep, 2, 1001, &y), VSH_OK);
    assert_int_equal(y, 32768);
    /* saturation at both ends of the full value range */
    assert_int_equal(vsh_tf_eval(steep, 2, VSH_TF_VALUE_MIN, &y), VSH_OK);
    assert_int_equal(y, 0);
    assert_int_equal(vsh_tf_eval(steep, 2, VSH_TF_VALUE_MAX, &y), VSH_OK);
    assert_int_equal(y, 32768);
    printf("full-range ramp: worst error %.4f level\n", worst_eval_error(flat, 2, VSH_TF_VALUE_MIN, VSH_TF_VALUE_MAX));
    assert_int_equal(vsh_tf_eval(halves, 2, 1, &y), VSH_OK);
    assert_int_equal(y, 1);
    assert_int_equal(vsh_tf_eval(down_halves, 2, 1, &y), VSH_OK);
    assert_int_equal(y, 0);
}

static void test_eval_random(void **state)
{
    tu_rng r;
    uint32_t trial;
    double worst = 0.0;
    (void)state;
    tu_seed(&r, 0x7a11u);
    for (trial = 0; trial < 200; ++trial) {
        vsh_tf_point p[12];
        const uint32_t n = 1u + tu_below(&r, 12);
        const int32_t lo = tu_range(&r, VSH_TF_VALUE_MIN, VSH_TF_VALUE_MAX - 2000);
        double w;
        random_ramp(&r, p, n, lo, lo + 2000);
        w = worst_eval_error(p, n, lo - 3, lo + 2003 > VSH_TF_VALUE_MAX ? VSH_TF_VALUE_MAX : lo + 2003);
        worst = w > worst ? w : worst;
    }
    printf("random ramps: worst error against the exact level %.4f (bound 0.5)\n", worst);
}

static void test_eval_errors(void **state)
{
    const vsh_tf_point ok[] = {{0, 0}, {10, 32768}};
    const vsh_tf_point unsorted[] = {{10, 0}, {9, 32768}};
    const vsh_tf_point too_high[] = {{0, 32769}};
    const vsh_tf_point out_low[] = {{VSH_TF_VALUE_MIN - 1, 0}};
    const vsh_tf_point out_high[] = {{VSH_TF_VALUE_MAX + 1, 0}};
    const vsh_tf_colour_point cunsorted[] = {{5, 1, 2, 3}, {4, 1, 2, 3}};
    vsh_uq15 y = 77;
    uint8_t rgb[3] = {9, 9, 9};
    (void)state;
    assert_int_equal(vsh_tf_eval(NULL, 2, 0, &y), VSH_ERR_NULL);
    assert_int_equal(vsh_tf_eval(ok, 2, 0, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_tf_eval(ok, 0, 0, &y), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_eval(ok, VSH_TF_MAX_POINTS + 1u, 0, &y), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_eval(unsorted, 2, 0, &y), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_eval(too_high, 1, 0, &y), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_eval(out_low, 1, 0, &y), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_eval(out_high, 1, 0, &y), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_eval(ok, 2, VSH_TF_VALUE_MAX + 1, &y), VSH_ERR_RANGE);
    assert_int_equal(y, 77); /* nothing written */
    assert_int_equal(vsh_tf_colour_eval(cunsorted, 2, 0, rgb), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_colour_eval(NULL, 2, 0, rgb), VSH_ERR_NULL);
    assert_int_equal(vsh_tf_colour_eval(cunsorted, 1, 0, NULL), VSH_ERR_NULL);
    assert_int_equal(rgb[0], 9);
}

static void test_colour_eval(void **state)
{
    const vsh_tf_colour_point bone[] = {{-100, 0, 0, 0}, {300, 200, 150, 90}, {1500, 255, 255, 255}};
    int32_t v;
    (void)state;
    for (v = -300; v <= 1700; ++v) {
        uint8_t rgb[3];
        int ch;
        assert_int_equal(vsh_tf_colour_eval(bone, 3, v, rgb), VSH_OK);
        for (ch = 0; ch < 3; ++ch)
            assert_true(fabs(rgb[ch] - ref_channel(bone, 3, v, ch)) <= 0.5 + 1e-9);
    }
}

/* ---- vsh_tf_classify -------------------------------------------------------------------------- */

/* The map and materials against the reference: bin of each value, the ramps at the bin's
 * representative value.  Returns the worst |alpha of the voxel - 255 * ramp at its own value|. */
static double check_classify(const vsh_tf_point *op, uint32_t n_op, const vsh_tf_colour_point *col, uint32_t n_col,
                             vsh_scalar type, uint32_t shift, uint32_t n_materials)
{
    const size_t len = fx_classify_map_length(type, shift);
    uint8_t *map = malloc(len);
    vsh_tf_class mats[256];
    const int32_t tmin = type == VSH_SCALAR_S8 ? -128 : type == VSH_SCALAR_S16 ? -32768 : 0;
    int32_t lo = op[0].value, hi = op[n_op - 1].value;
    double span, middle, worst = 0.0;
    size_t e;
    assert_non_null(map);
    if (n_col > 0) {
        lo = col[0].value < lo ? col[0].value : lo;
        hi = col[n_col - 1].value > hi ? col[n_col - 1].value : hi;
    }
    span = (double)hi - lo + 1.0;
    middle = span < n_materials - 2.0 ? span : n_materials - 2.0;
    assert_int_equal(vsh_tf_classify(op, n_op, col, n_col, type, shift, map, len, mats, n_materials), VSH_OK);
    for (e = 0; e < len; ++e) {
        const double v = tmin + (double)(e << shift) + (double)((1u << shift) >> 1);
        uint32_t want_m;
        double rep;
        const vsh_tf_class *m = &mats[map[e]];
        if (middle == 0.0) {
            want_m = v <= hi ? 0u : 1u;
            rep = v <= hi ? hi : hi + 1.0;
        } else if (v < lo) {
            want_m = 0;
            rep = lo - 1.0;
        } else if (v > hi) {
            want_m = (uint32_t)middle + 1u;
            rep = hi + 1.0;
        } else {
            const double k = floor((v - lo) * middle / span);
            const double first = lo + ceil(k * span / middle), next = lo + ceil((k + 1.0) * span / middle);
            want_m = (uint32_t)k + 1u;
            rep = floor((first + next - 1.0) / 2.0);
        }
        if (rep < VSH_TF_VALUE_MIN)
            rep = VSH_TF_VALUE_MIN;
        if (rep > VSH_TF_VALUE_MAX)
            rep = VSH_TF_VALUE_MAX;
        if (map[e] != want_m)
            fail_msg("entry %zu (value %.0f): material %u, reference %u", e, v, map[e], want_m);
        assert_true(m->value == (int32_t)rep);
        {
            /* alpha: level rounded (0.5), then to 8 bits (another 0.5 of 255/32768 plus rounding) */
            const double want_a = ref_level(op, n_op, rep) * 255.0 / 32768.0;
            const double err = fabs(m->a - want_a);
            if (err > 0.5 + 255.0 / 32768.0)
                fail_msg("entry %zu: alpha %u, reference %.4f", e, m->a, want_a);
            worst = fmax(worst, fabs(m->a - ref_level(op, n_op, v) * 255.0 / 32768.0));
        }
        if (n_col > 0) {
            assert_true(fabs(m->r - ref_channel(col, n_col, rep, 0)) <= 0.5 + 1e-9);
            assert_true(fabs(m->g - ref_channel(col, n_col, rep, 1)) <= 0.5 + 1e-9);
            assert_true(fabs(m->b - ref_channel(col, n_col, rep, 2)) <= 0.5 + 1e-9);
        } else {
            assert_true(m->r == 255 && m->g == 255 && m->b == 255);
        }
    }
    free(map);
    return worst;
}

static void test_classify(void **state)
{
    const vsh_tf_point hu_skin[] = {{-500, 0}, {-200, 6554}, {200, 6554}, {400, 32768}};
    const vsh_tf_colour_point bone[] = {{-1000, 0, 0, 0}, {3000, 255, 255, 240}};
    const vsh_tf_point u8ramp[] = {{20, 0}, {80, 32768}};
    const vsh_tf_point one[] = {{50, 16384}};
    const vsh_tf_point step[] = {{1000, 0}, {1000, 32768}};
    const vsh_tf_point below[] = {{-32768, 0}, {-32000, 32768}}; /* outside u8's range */
    double w;
    tu_rng r;
    uint32_t trial;
    (void)state;
    w = check_classify(hu_skin, 4, bone, 2, VSH_SCALAR_S16, 0, 256);
    printf("HU ramp, s16, shift 0, 256 materials: worst |alpha - 255 ramp(v)| %.3f levels\n", w);
    check_classify(hu_skin, 4, NULL, 0, VSH_SCALAR_S16, 4, 256);
    w = check_classify(u8ramp, 2, NULL, 0, VSH_SCALAR_U8, 0, 256);
    printf("u8 ramp 20..80 (one material per value): worst %.3f levels\n", w);
    assert_true(w <= 0.5 + 255.0 / 32768.0);
    check_classify(u8ramp, 2, NULL, 0, VSH_SCALAR_U8, 0, 2);
    check_classify(u8ramp, 2, NULL, 0, VSH_SCALAR_U8, 0, 3);
    check_classify(one, 1, NULL, 0, VSH_SCALAR_U8, 0, 256);
    check_classify(one, 1, NULL, 0, VSH_SCALAR_S8, 3, 17);
    check_classify(step, 2, NULL, 0, VSH_SCALAR_U16, 0, 256);
    check_classify(below, 2, NULL, 0, VSH_SCALAR_U8, 0, 256);
    tu_seed(&r, 0xc1a55u);
    for (trial = 0; trial < 40; ++trial) {
        vsh_tf_point p[8];
        vsh_tf_colour_point c[5];
        const vsh_scalar types[4] = {VSH_SCALAR_U8, VSH_SCALAR_S8, VSH_SCALAR_U16, VSH_SCALAR_S16};
        const vsh_scalar t = types[tu_below(&r, 4)];
        const int wide = t == VSH_SCALAR_U16 || t == VSH_SCALAR_S16;
        const int32_t tmin = t == VSH_SCALAR_S8 ? -128 : t == VSH_SCALAR_S16 ? -32768 : 0;
        const int32_t tmax = tmin + (wide ? 65535 : 255);
        const uint32_t n = 1u + tu_below(&r, 8), nc = tu_below(&r, 5);
        uint32_t k;
        random_ramp(&r, p, n, tmin - 10, tmax + 10);
        for (k = 0; k < nc; ++k) {
            c[k].value = tu_range(&r, tmin, tmax);
            c[k].r = (uint8_t)tu_below(&r, 256);
            c[k].g = (uint8_t)tu_below(&r, 256);
            c[k].b = (uint8_t)tu_below(&r, 256);
        }
        for (k = 1; k < nc; ++k) {
            uint32_t j;
            for (j = k; j > 0 && c[j - 1].value > c[j].value; --j) {
                const vsh_tf_colour_point x = c[j];
                c[j] = c[j - 1];
                c[j - 1] = x;
            }
        }
        check_classify(p, n, nc ? c : NULL, nc, t, tu_below(&r, wide ? 9 : 4), 2u + tu_below(&r, 255));
    }
}

static void test_classify_errors(void **state)
{
    const vsh_tf_point op[] = {{0, 0}, {10, 32768}};
    const vsh_tf_point bad[] = {{10, 0}, {0, 32768}};
    const vsh_tf_colour_point cbad[] = {{10, 0, 0, 0}, {0, 1, 1, 1}};
    uint8_t map[256];
    vsh_tf_class mats[256];
    (void)state;
    memset(map, 0xAB, sizeof map);
    assert_int_equal(vsh_tf_classify(NULL, 2, NULL, 0, VSH_SCALAR_U8, 0, map, 256, mats, 256), VSH_ERR_NULL);
    assert_int_equal(vsh_tf_classify(op, 2, NULL, 1, VSH_SCALAR_U8, 0, map, 256, mats, 256), VSH_ERR_NULL);
    assert_int_equal(vsh_tf_classify(op, 2, NULL, 0, VSH_SCALAR_U8, 0, NULL, 256, mats, 256), VSH_ERR_NULL);
    assert_int_equal(vsh_tf_classify(op, 2, NULL, 0, VSH_SCALAR_U8, 0, map, 256, NULL, 256), VSH_ERR_NULL);
    assert_int_equal(vsh_tf_classify(bad, 2, NULL, 0, VSH_SCALAR_U8, 0, map, 256, mats, 256), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_classify(op, 2, cbad, 2, VSH_SCALAR_U8, 0, map, 256, mats, 256), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_classify(op, 2, NULL, 0, VSH_SCALAR_U8, 0, map, 256, mats, 1), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_classify(op, 2, NULL, 0, VSH_SCALAR_U8, 0, map, 256, mats, 257), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_classify(op, 2, NULL, 0, (vsh_scalar)9, 0, map, 256, mats, 256), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_classify(op, 2, NULL, 0, VSH_SCALAR_U8, 9, map, 256, mats, 256), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_classify(op, 2, NULL, 0, VSH_SCALAR_U8, 0, map, 255, mats, 256), VSH_ERR_SIZE);
    assert_int_equal(map[0], 0xAB);
    assert_int_equal(map[255], 0xAB);
}

/* ---- vsh_tf_opacity_table ------------------------------------------------------------------------ */

static void test_opacity_table(void **state)
{
    const vsh_tf_point grad[] = {{4, 0}, {40, 32768}};
    const vsh_tf_point bump[] = {{0, 0}, {10, 32768}, {10, 16384}, {255, 8192}};
    const uint8_t alpha[5] = {0, 1, 100, 254, 255};
    const size_t sz = fx_tf_opacity_table_size(5);
    uint8_t table[8 * 256];
    uint32_t m, g, pass;
    (void)state;
    assert_int_equal(sz, 8u * 256u);
    FX_SIZE_FAILS(VSH_ERR_RANGE, vsh_tf_opacity_table_size, 0);
    FX_SIZE_FAILS(VSH_ERR_RANGE, vsh_tf_opacity_table_size, 257);
    for (pass = 0; pass < 3; ++pass) {
        const vsh_tf_point *ramp = pass == 0 ? NULL : pass == 1 ? grad : bump;
        const uint32_t n = pass == 0 ? 0u : pass == 1 ? 2u : 4u;
        memset(table, 0xCD, sizeof table);
        assert_int_equal(vsh_tf_opacity_table(alpha, 5, ramp, n, table, sz), VSH_OK);
        for (m = 0; m < 8; ++m)
            for (g = 0; g < 256; ++g) {
                const double f = n ? ref_level(ramp, n, g) : 32768.0;
                /* the factor rounded to a level (0.5 of 2^-15), then the product (0.5) */
                const double want = m < 5 ? alpha[m] * f / 32768.0 : 0.0;
                const double err = fabs(table[m * 256 + g] - want);
                if (err > 0.5 + 255.0 / 65536.0 + 1e-9)
                    fail_msg("ramp %u, material %u, code %u: %u, reference %.4f", pass, m, g, table[m * 256 + g], want);
            }
    }
    assert_int_equal(table[4 * 256 + 10], 128); /* the step at 10: the later point (0.5) at its value, 127.5 */
    /* code 9: level (32768 9 + 5) / 10 = 29491, alpha (255 29491 + 2^14) >> 15 = 229 (exact 229.5) */
    assert_int_equal(table[4 * 256 + 9], 229);
}

static void test_opacity_table_errors(void **state)
{
    const vsh_tf_point bad[] = {{10, 0}, {0, 32768}};
    const uint8_t alpha[2] = {255, 255};
    uint8_t table[2 * 256];
    (void)state;
    memset(table, 0x5A, sizeof table);
    assert_int_equal(vsh_tf_opacity_table(NULL, 2, NULL, 0, table, sizeof table), VSH_ERR_NULL);
    assert_int_equal(vsh_tf_opacity_table(alpha, 2, NULL, 0, NULL, sizeof table), VSH_ERR_NULL);
    assert_int_equal(vsh_tf_opacity_table(alpha, 2, NULL, 3, table, sizeof table), VSH_ERR_NULL);
    assert_int_equal(vsh_tf_opacity_table(alpha, 2, bad, 2, table, sizeof table), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_opacity_table(alpha, 0, NULL, 0, table, sizeof table), VSH_ERR_RANGE);
    assert_int_equal(vsh_tf_opacity_table(alpha, 2, NULL, 0, table, sizeof table - 1), VSH_ERR_SIZE);
    assert_int_equal(table[0], 0x5A);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_eval_hard_cases),
        cmocka_unit_test(test_eval_random),
        cmocka_unit_test(test_eval_errors),
        cmocka_unit_test(test_colour_eval),
        cmocka_unit_test(test_classify),
        cmocka_unit_test(test_classify_errors),
        cmocka_unit_test(test_opacity_table),
        cmocka_unit_test(test_opacity_table_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
