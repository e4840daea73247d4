/* test_light.c - directional lights: codes, snapping a vector to the code grid, the Q1.14 light vector. */
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>

#include "support/oracle.h"
#include "volshade.h"

/* How far outside its code's bin (in code steps) an integer encoder may put
 * the exact direction.  light.h promises the nearest grid direction; an
 * integer encoder decides bin boundaries at its own internal precision.  We
 * allow 2^-8 of a step: an encoder carrying 8 guard bits below the 8-bit code
 * (a 16-bit binary angle, 0.0014 degrees in phi).  Anything coarser is not
 * "nearest" in any useful sense. */
#define TAU (1.0 / 256.0)

static void test_from_codes(void **state)
{
    (void)state;
    vsh_light l;
    for (uint32_t p = 0; p < 256u; p++) {
        for (uint32_t t = 0; t < 256u; t++) {
            l.phi = 7;
            l.theta = 7;
            assert_int_equal(vsh_light_from_codes(p, t, &l), VSH_OK);
            assert_int_equal(l.phi, p);
            assert_int_equal(l.theta, t);
        }
    }
    assert_int_equal(vsh_light_from_codes(256, 0, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_from_codes(0, 256, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_from_codes(0xFFFFFFFFu, 0, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_from_codes(0, 0x80000000u, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_from_codes(0, 0, NULL), VSH_ERR_NULL);
}

static double phi_excess(uint32_t p, double pos)
{
    double lo = (double)p - pos, hi = pos - ((double)p + 1.0);
    double e = lo > hi ? lo : hi;
    return e > 0.0 ? e : 0.0;
}

static double theta_excess(uint32_t t, double pos)
{
    double d = pos - (double)t;
    d -= 256.0 * floor((d + 128.0) / 256.0); /* into [-128, 128) */
    double e = fabs(d) - 0.5;
    return e > 0.0 ? e : 0.0;
}

typedef struct vec_stats {
    tu_tally t;
    tu_worst phi_out, theta_out;
    long phi_mismatch, theta_mismatch;
} vec_stats;

static void check_vector(vec_stats *s, int32_t x, int32_t y, int32_t z)
{
    vsh_light l;
    vsh_status st = vsh_light_from_vector(x, y, z, &l);
    TU_CHECK(&s->t, st == VSH_OK, "(%d,%d,%d): status %d", x, y, z, st);
    if (st != VSH_OK) return;
    or_code c;
    or_encode_int(x, y, z, &c);
    double pe = phi_excess(l.phi, c.phi_pos);
    tu_worst_add(&s->phi_out, pe, "(%d,%d,%d) phi %u pos %.6f", x, y, z, l.phi, c.phi_pos);
    if (l.phi != c.phi) {
        s->phi_mismatch++;
        TU_CHECK(&s->t, or_phi_diff(l.phi, c.phi) <= 1 && c.phi_margin <= TAU,
                 "(%d,%d,%d): phi %u, nearest %u (pos %.9f, margin %.3g steps)", x, y, z, l.phi, c.phi, c.phi_pos,
                 c.phi_margin);
    }
    if (c.theta_free) return;
    double te = theta_excess(l.theta, c.theta_pos);
    tu_worst_add(&s->theta_out, te, "(%d,%d,%d) theta %u pos %.6f", x, y, z, l.theta, c.theta_pos);
    if (l.theta != c.theta) {
        s->theta_mismatch++;
        TU_CHECK(&s->t, or_theta_diff(l.theta, c.theta) <= 1 && c.theta_margin <= TAU,
                 "(%d,%d,%d): theta %u, nearest %u (pos %.9f, margin %.3g steps)", x, y, z, l.theta, c.theta,
                 c.theta_pos, c.theta_margin);
    }
}

static void expect_codes(tu_tally *t, int32_t x, int32_t y, int32_t z, int phi, int theta)
{
    vsh_light l;
    vsh_status st = vsh_light_from_vector(x, y, z, &l);
    TU_CHECK(t, st == VSH_OK && l.phi == phi && (theta < 0 || l.theta == theta), "(%d,%d,%d): got (%u,%u), want (%d,%d)",
             x, y, z, l.phi, l.theta, phi, theta);
}

/* Axis vectors and the exact phi ties (z = 0, |z| = |(x,y)|): half-open bins
 * put a tie in the upper bin, so pi/2 -> 128, pi/4 -> 64, 3pi/4 -> 192. */
static void test_from_vector_axes(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "light_from_vector: axes and exact phi ties");
    static const int32_t scales[] = {1, 3, 38, 1000, 1 << 24};
    for (unsigned i = 0; i < sizeof scales / sizeof scales[0]; i++) {
        int32_t s = scales[i];
        expect_codes(&t, s, 0, 0, 128, 0);
        expect_codes(&t, 0, s, 0, 128, 64);
        expect_codes(&t, -s, 0, 0, 128, 128);
        expect_codes(&t, 0, -s, 0, 128, 192);
        expect_codes(&t, 0, 0, s, 0, -1); /* theta: any code is equally near at a pole */
        expect_codes(&t, 0, 0, -s, 255, -1);
        expect_codes(&t, s, 0, s, 64, 0);
        expect_codes(&t, s, 0, -s, 192, 0);
        expect_codes(&t, 0, s, s, 64, 64);
        expect_codes(&t, -s, 0, s, 64, 128);
        expect_codes(&t, s, s, 0, 128, 32);
        expect_codes(&t, -s, -s, 0, 128, 160);
    }
    tu_tally_done(&t);
}

static void test_from_vector_random(void **state)
{
    (void)state;
    vec_stats s;
    tu_tally_init(&s.t, "light_from_vector == nearest code (within 2^-8 step)");
    tu_worst_init(&s.phi_out, "phi: exact angle outside the code's bin");
    tu_worst_init(&s.theta_out, "theta: exact angle outside the code's bin");
    s.phi_mismatch = s.theta_mismatch = 0;
    tu_rng r;
    tu_seed(&r, 0x4C494748u);
    const int32_t M = 1 << 24;
    static const int32_t ranges[] = {1 << 24, 1 << 20, 4096, 100, 3};
    long n = 0;
    for (unsigned ri = 0; ri < 5; ri++) {
        for (int i = 0; i < 200000; i++) {
            int32_t a = ranges[ri];
            int32_t x = tu_range(&r, -a, a), y = tu_range(&r, -a, a), z = tu_range(&r, -a, a);
            if (x == 0 && y == 0 && z == 0) continue;
            check_vector(&s, x, y, z);
            n++;
        }
    }
    /* near the poles and the seam, where phi codes crowd and theta wraps */
    for (int i = 0; i < 200000; i++) {
        int32_t big = tu_range(&r, M / 2, M), e1 = tu_range(&r, -M / 64, M / 64), e2 = tu_range(&r, -M / 64, M / 64);
        check_vector(&s, e1, e2, (i & 1) ? big : -big);         /* near +z / -z */
        check_vector(&s, big, e1, e2);                          /* near theta 0 (the seam) */
        check_vector(&s, -big, e1, e2);                         /* near theta 128 */
        n += 3;
    }
    /* vectors 0.02 steps (5 TAU) off each phi and theta boundary: no excuse to miss */
    for (uint32_t b = 1; b < 256u; b++) {
        for (int side = -1; side <= 1; side += 2) {
            double ang = ((double)b + side * 0.02) * OR_U;
            check_vector(&s, (int32_t)lrint(sin(ang) * M), 0, (int32_t)lrint(cos(ang) * M));
            double th = ((double)b - 0.5 + side * 0.02) * 2.0 * OR_U;
            check_vector(&s, (int32_t)lrint(cos(th) * M), (int32_t)lrint(sin(th) * M), 12345);
            n += 2;
        }
    }
    printf("  %ld vectors: phi differs from the double coding %ld times, theta %ld times\n", n, s.phi_mismatch,
           s.theta_mismatch);
    tu_worst_print(&s.phi_out, "phi steps");
    tu_worst_print(&s.theta_out, "theta steps");
    tu_tally_done(&s.t);
}

static void test_from_vector_errors(void **state)
{
    (void)state;
    vsh_light l;
    const int32_t M = 1 << 24;
    assert_int_equal(vsh_light_from_vector(0, 0, 0, &l), VSH_ERR_ZERO);
    assert_int_equal(vsh_light_from_vector(1, 0, 0, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_light_from_vector(M + 1, 0, 0, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_from_vector(0, -M - 1, 0, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_from_vector(0, 0, INT32_MIN, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_from_vector(INT32_MAX, 1, 1, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_from_vector(M, M, M, &l), VSH_OK);
    assert_int_equal(vsh_light_from_vector(-M, -M, -M, &l), VSH_OK);
}

/* Q1.14 light vector within 1 LSB of 2^14 times the code direction, for every
 * one of the 65,536 lights (rounding gives 1/2; the integer cosine's error,
 * at most 2 * 8 * 2^-16 LSB for a product of two cosines, is far below the
 * other half). */
static void test_light_vector_q14(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "light_vector_q14 within 1 LSB of 2^14 dir");
    tu_worst w;
    tu_worst_init(&w, "|v - 2^14 dir| over all 65536 lights");
    long not_nearest = 0;
    for (uint32_t p = 0; p < 256u; p++) {
        for (uint32_t th = 0; th < 256u; th++) {
            vsh_light l = {(uint8_t)p, (uint8_t)th};
            int16_t v[3] = {99, 99, 99};
            assert_int_equal(vsh_light_vector_q14(&l, v), VSH_OK);
            double d[3];
            or_code_dir(p, th, d);
            for (int a = 0; a < 3; a++) {
                double ref = 16384.0 * d[a];
                double e = fabs((double)v[a] - ref);
                tu_worst_add(&w, e, "light(%u,%u) axis %d got %d ref %.5f", p, th, a, v[a], ref);
                TU_CHECK(&t, e <= 1.0, "light(%u,%u) axis %d got %d ref %.5f", p, th, a, v[a], ref);
                if (e > 0.5) not_nearest++;
            }
        }
    }
    tu_worst_print(&w, "LSB Q1.14");
    printf("  components not the nearest Q1.14 value: %ld of %d\n", not_nearest, 3 * 65536);
    tu_tally_done(&t);
    int16_t v[3];
    vsh_light l = {0, 0};
    assert_int_equal(vsh_light_vector_q14(NULL, v), VSH_ERR_NULL);
    assert_int_equal(vsh_light_vector_q14(&l, NULL), VSH_ERR_NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_from_codes),
        cmocka_unit_test(test_from_vector_axes),
        cmocka_unit_test(test_from_vector_random),
        cmocka_unit_test(test_from_vector_errors),
        cmocka_unit_test(test_light_vector_q14),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
