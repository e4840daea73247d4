/* test_trig.c - vsh_cos_q30, the integer cosine: accuracy against libm and its exact symmetries. */
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>

#include "support/oracle.h"
#include "volshade.h"

#define Q30_ONE (1 << 30)

/* Worst error over six periods either side of 0 and at the ends of int32.
 * The bound, 8 LSB of Q30 (7.5e-9), is the design budget the table bounds are
 * derived from: an entry is a product of three cosines, so 3 * 8 * 2^-30
 * stays below 2^-25, far under the 2^-15 half-LSB of a Q1.14 entry. */
static void test_cos_accuracy(void **state)
{
    (void)state;
    tu_worst w;
    tu_worst_init(&w, "|vsh_cos_q30(k) - 2^30 cos(k pi/512)|");
    double sum2 = 0.0;
    long n = 0, not_nearest = 0;
    for (int32_t k = -6 * 1024; k <= 6 * 1024; k++) {
        double ref = or_cos_q30(k);
        int32_t c = vsh_cos_q30(k);
        double e = fabs((double)c - ref);
        tu_worst_add(&w, e, "k=%d got %d ref %.3f", k, c, ref);
        sum2 += e * e;
        n++;
        if (e > 0.5) not_nearest++;
    }
    static const int32_t extremes[] = {INT32_MIN, INT32_MIN + 1, INT32_MIN + 256, INT32_MAX, INT32_MAX - 1,
                                       INT32_MAX - 255, 1 << 30, -(1 << 30), 1000000007, -1000000007};
    for (unsigned i = 0; i < sizeof extremes / sizeof extremes[0]; i++) {
        int32_t k = extremes[i];
        double ref = or_cos_q30(k);
        int32_t c = vsh_cos_q30(k);
        double e = fabs((double)c - ref);
        tu_worst_add(&w, e, "k=%d got %d ref %.3f", k, c, ref);
    }
    tu_worst_print(&w, "LSB Q30");
    printf("  rms error %.4f LSB; %ld of %ld not the nearest integer\n", sqrt(sum2 / (double)n), not_nearest, n);
    assert_true(w.worst <= 8.0);
}

/* Exact identities (the header promises them bit for bit). */
static void test_cos_symmetries(void **state)
{
    (void)state;
    assert_int_equal(vsh_cos_q30(0), Q30_ONE);
    assert_int_equal(vsh_cos_q30(256), 0);
    assert_int_equal(vsh_cos_q30(512), -Q30_ONE);
    assert_int_equal(vsh_cos_q30(768), 0);
    assert_int_equal(vsh_cos_q30(1024), Q30_ONE);
    assert_int_equal(vsh_cos_q30(-256), 0);
    assert_int_equal(vsh_cos_q30(INT32_MIN), Q30_ONE); /* INT32_MIN = -2^31 is a multiple of 1024 */
    assert_int_equal(vsh_cos_q30(INT32_MAX), vsh_cos_q30(1023));
    tu_tally t;
    tu_tally_init(&t, "cos: even, 1024-periodic, cos(512-k) = -cos(k), |c|<=2^30");
    for (int32_t k = -5000; k <= 5000; k++) {
        int32_t c = vsh_cos_q30(k);
        TU_CHECK(&t, vsh_cos_q30(-k) == c, "even: k=%d %d vs %d", k, c, vsh_cos_q30(-k));
        TU_CHECK(&t, vsh_cos_q30(k + 1024) == c, "period: k=%d %d vs %d", k, c, vsh_cos_q30(k + 1024));
        TU_CHECK(&t, vsh_cos_q30(k - 1024) == c, "period: k=%d", k);
        TU_CHECK(&t, vsh_cos_q30(512 - k) == -c, "odd about 256: k=%d %d vs %d", k, c, vsh_cos_q30(512 - k));
        TU_CHECK(&t, c <= Q30_ONE && c >= -Q30_ONE, "range: k=%d %d", k, c);
    }
    /* periodicity far out: k and k + m 1024 for large m, without overflow */
    for (int32_t k = 0; k < 1024; k++) {
        int32_t c = vsh_cos_q30(k);
        TU_CHECK(&t, vsh_cos_q30(k + 2096128 * 1024) == c, "far period: k=%d", k);
        TU_CHECK(&t, vsh_cos_q30(k - 2097151 * 1024) == c, "far period negative: k=%d", k);
    }
    tu_tally_done(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cos_accuracy),
        cmocka_unit_test(test_cos_symmetries),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
