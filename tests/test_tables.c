/* test_tables.c - the N.L tables: entries vs double, sizes and errors, layout equivalence, accuracy, ROM, light moves. */
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "support/oracle.h"
#include "volshade.h"
#include "volshade/rom.h"

static const vsh_layout layouts[3] = {VSH_LAYOUT_PAPER768, VSH_LAYOUT_PAPER128, VSH_LAYOUT_QUARTER};
static const vsh_kernel table_kernels[3] = {VSH_KERNEL_PAPER768, VSH_KERNEL_PAPER128, VSH_KERNEL_QUARTER};

/* Window (in Q1.14 LSB) around a .5 tie inside which an entry computed from
 * the integer cosine may round to the other neighbour.  An entry is the
 * product of three cosines (cos(ku) cos(du) cos(du)), each off by at most E
 * Q30 LSB (E measured by fx_cos_q30_worst), so the exact product of the
 * integer values is off by at most 3 E 2^-30 (first order, every factor <= 1);
 * allow two intermediate roundings to Q30 (2 * 2^-31).  In Q14 LSB that is
 * (3 E + 1) 2^-16.  Outside this window the entry must be the exact round. */
static double tie_window(void)
{
    return (3.0 * fx_cos_q30_worst() + 1.0) * ldexp(1.0, -16);
}

static void test_entry_vs_double(void **state)
{
    (void)state;
    double win = tie_window();
    printf("  integer cosine worst error %.4f LSB Q30 -> tie window %.3g LSB Q14\n", fx_cos_q30_worst(), win);
    tu_tally t;
    tu_tally_init(&t, "vsh_table_entry(k,d) == round(2^14 cos(ku) cos^2(du))");
    tu_worst w;
    tu_worst_init(&w, "|entry - 2^14 cos(ku)cos^2(du)|");
    long differ = 0, differ_outside_1e6 = 0;
    double closest = INFINITY, farthest_differing = 0.0;
    for (int32_t k = -512; k < 1024; k++) {
        for (int32_t d = -256; d < 512; d++) {
            double ref = or_entry(k, d);
            int32_t e = vsh_table_entry(k, d);
            int32_t r = or_round(ref);
            double tie = or_tie_distance(ref);
            if (tie < closest) closest = tie;
            tu_worst_add(&w, fabs((double)e - ref), "k=%d d=%d got %d ref %.6f", k, d, e, ref);
            TU_CHECK(&t, abs(e - r) <= 1, "k=%d d=%d got %d round %d (ref %.9f)", k, d, e, r, ref);
            TU_CHECK(&t, e >= -16384 && e <= 16384, "k=%d d=%d out of Q1.14 range %d", k, d, e);
            if (e != r) {
                differ++;
                if (tie > farthest_differing) farthest_differing = tie;
                if (tie >= 1e-6) differ_outside_1e6++;
                TU_CHECK(&t, tie < win, "k=%d d=%d got %d, exact round %d, %.3g LSB from the tie (window %.3g)",
                         k, d, e, r, tie, win);
            }
        }
    }
    tu_worst_print(&w, "LSB Q14");
    printf("  entries differing from the exact round: %ld of %d (farthest from a tie %.3g LSB; %ld beyond 1e-6)\n",
           differ, 1536 * 768, farthest_differing, differ_outside_1e6);
    printf("  closest double value to a .5 tie: %.3g LSB\n", closest);
    tu_tally_done(&t);
    assert_true(w.worst <= 0.5 + win);
}

/* "for any integer k and d (both periodic)": bit-exact periodicity and the
 * symmetries the folded layouts rely on, including at the ends of int32. */
static void test_entry_periodic(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "entry: periodic in k (512) and d (256), even in both");
    for (int32_t k = -600; k < 600; k++) {
        for (int32_t d = -300; d < 300; d++) {
            int32_t e = vsh_table_entry(k, d);
            TU_CHECK(&t, vsh_table_entry(k + 512, d) == e, "k=%d d=%d period k", k, d);
            TU_CHECK(&t, vsh_table_entry(k, d + 256) == e, "k=%d d=%d period d", k, d);
            TU_CHECK(&t, vsh_table_entry(-k, d) == e, "k=%d d=%d even k", k, d);
            TU_CHECK(&t, vsh_table_entry(k, -d) == e, "k=%d d=%d even d", k, d);
            TU_CHECK(&t, vsh_table_entry(256 - k, d) == -e, "k=%d d=%d odd about pi/2", k, d);
        }
    }
    for (int32_t d = 0; d < 256; d++) {
        /* INT32_MIN is a multiple of 512 and of 256 */
        TU_CHECK(&t, vsh_table_entry(INT32_MIN, d) == vsh_table_entry(0, d), "k=INT32_MIN d=%d", d);
        TU_CHECK(&t, vsh_table_entry(d, INT32_MIN) == vsh_table_entry(d, 0), "k=%d d=INT32_MIN", d);
        TU_CHECK(&t, vsh_table_entry(INT32_MAX, d) == vsh_table_entry(511, d), "k=INT32_MAX d=%d", d);
        TU_CHECK(&t, vsh_table_entry(d, INT32_MAX) == vsh_table_entry(d, 255), "k=%d d=INT32_MAX", d);
    }
    tu_tally_done(&t);
    assert_int_equal(vsh_table_entry(0, 0), 16384);
    assert_int_equal(vsh_table_entry(256, 0), -16384);
    assert_int_equal(vsh_table_entry(128, 0), 0);
    assert_int_equal(vsh_table_entry(0, 128), 0);
    assert_int_equal(vsh_table_entry(0, 64), 8192); /* cos^2(pi/4) = 1/2 exactly */
}

static void test_sizes_and_names(void **state)
{
    (void)state;
    assert_int_equal(VSH_PAPER768_BYTES, 786432u);
    assert_int_equal(VSH_PAPER128_BYTES, 131584u);
    assert_int_equal(VSH_QUARTER_BYTES, 33282u);
    assert_int_equal(fx_tables_size(VSH_LAYOUT_PAPER768), 786432u);
    assert_int_equal(fx_tables_size(VSH_LAYOUT_PAPER128), 131584u);
    assert_int_equal(fx_tables_size(VSH_LAYOUT_QUARTER), 33282u);
    FX_SIZE_FAILS(VSH_ERR_LAYOUT, vsh_tables_size, (vsh_layout)0);
    FX_SIZE_FAILS(VSH_ERR_LAYOUT, vsh_tables_size, (vsh_layout)4);
    FX_SIZE_FAILS(VSH_ERR_LAYOUT, vsh_tables_size, (vsh_layout)-1);
    assert_string_equal(vsh_layout_name(VSH_LAYOUT_PAPER768), "paper768");
    assert_string_equal(vsh_layout_name(VSH_LAYOUT_PAPER128), "paper128");
    assert_string_equal(vsh_layout_name(VSH_LAYOUT_QUARTER), "quarter");
    assert_null(vsh_layout_name((vsh_layout)0));
    assert_null(vsh_layout_name((vsh_layout)4));
}

static void test_build_errors(void **state)
{
    (void)state;
    size_t big = VSH_PAPER768_BYTES + 16u;
    vsh_q14 *buf = tu_alloc(big);
    for (unsigned i = 0; i < 3; i++) {
        vsh_layout l = layouts[i];
        size_t n = fx_tables_size(l);
        assert_int_equal(vsh_tables_build(l, NULL, n), VSH_ERR_NULL);
        assert_int_equal(vsh_tables_build(l, buf, n - 1u), VSH_ERR_SIZE);
        assert_int_equal(vsh_tables_build(l, buf, n - 2u), VSH_ERR_SIZE);
        assert_int_equal(vsh_tables_build(l, buf, 0), VSH_ERR_SIZE);
        assert_int_equal(vsh_tables_build(l, (vsh_q14 *)tu_offset(buf, 1), n + 8u), VSH_ERR_ALIGN);
        assert_int_equal(vsh_tables_build(l, buf, n), VSH_OK);
        assert_int_equal(vsh_tables_build(l, buf, big), VSH_OK);
    }
    assert_int_equal(vsh_tables_build((vsh_layout)0, buf, big), VSH_ERR_LAYOUT);
    assert_int_equal(vsh_tables_build((vsh_layout)4, buf, big), VSH_ERR_LAYOUT);
    free(buf);
}

/* The build writes its own bytes and no more: a guard after the table is untouched. */
static void test_build_guard(void **state)
{
    (void)state;
    for (unsigned i = 0; i < 3; i++) {
        size_t n = fx_tables_size(layouts[i]);
        unsigned char *raw = tu_alloc(n + 64u);
        memset(raw, 0xA5, n + 64u);
        assert_int_equal(vsh_tables_build(layouts[i], (vsh_q14 *)(void *)raw, n), VSH_OK);
        for (size_t j = n; j < n + 64u; j++) assert_int_equal(raw[j], 0xA5);
        free(raw);
    }
}

/* tables.h's description of each layout, entry by entry against vsh_table_entry:
 * paper768 F[k+256][d] = E(k,d) then G[k+256][d] = E(k,d+128), k in [-256,512);
 * paper128 T[k][d] = E(k,d), k in [0,256]; quarter Q[k][d] = E(k,d), k,d in [0,128]. */
static void test_layout_contents(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "layout contents as tables.h describes them");
    vsh_q14 *p768 = fx_tables(VSH_LAYOUT_PAPER768, NULL);
    for (int32_t k = -256; k < 512; k++) {
        for (int32_t d = 0; d < 256; d++) {
            size_t row = (size_t)(k + 256) * 256u + (size_t)d;
            TU_CHECK(&t, p768[row] == vsh_table_entry(k, d), "paper768 F k=%d d=%d: %d vs %d", k, d, p768[row],
                     vsh_table_entry(k, d));
            TU_CHECK(&t, p768[768u * 256u + row] == vsh_table_entry(k, d + 128), "paper768 G k=%d d=%d: %d vs %d",
                     k, d, p768[768u * 256u + row], vsh_table_entry(k, d + 128));
        }
    }
    free(p768);
    vsh_q14 *p128 = fx_tables(VSH_LAYOUT_PAPER128, NULL);
    for (int32_t k = 0; k <= 256; k++)
        for (int32_t d = 0; d < 256; d++)
            TU_CHECK(&t, p128[(size_t)k * 256u + (size_t)d] == vsh_table_entry(k, d), "paper128 k=%d d=%d", k, d);
    free(p128);
    vsh_q14 *q = fx_tables(VSH_LAYOUT_QUARTER, NULL);
    for (int32_t k = 0; k <= 128; k++)
        for (int32_t d = 0; d <= 128; d++)
            TU_CHECK(&t, q[(size_t)k * 129u + (size_t)d] == vsh_table_entry(k, d), "quarter k=%d d=%d", k, d);
    free(q);
    tu_tally_done(&t);
}

/* Every layout, and the LUT built from every layout, gives the same N.L bits
 * for every normal code under every test light; and that N.L is within the
 * derived bound of the double N.L of the code directions. */
#define N_SHADERS 6
static void test_layout_equivalence_and_accuracy(void **state)
{
    (void)state;
    vsh_material m = {8192, 24576, 200, 100, 50, 255};
    size_t mbytes;
    uint32_t *mt = fx_material_table(&m, 1, &mbytes);
    vsh_q14 *tab[3];
    size_t tbytes[3];
    for (unsigned i = 0; i < 3; i++) tab[i] = fx_tables(layouts[i], &tbytes[i]);
    vsh_q14 *lut[3];
    vsh_shader sh[N_SHADERS];
    const char *names[N_SHADERS] = {"paper768", "paper128", "quarter", "lut/paper768", "lut/paper128", "lut/quarter"};
    fx_shader(&sh[0], VSH_KERNEL_PAPER768, VSH_LAYOUT_PAPER768, tab[0], tbytes[0], NULL, mt, mbytes, 1, VSH_ONE_SIDED);
    fx_shader(&sh[1], VSH_KERNEL_PAPER128, VSH_LAYOUT_PAPER128, tab[1], tbytes[1], NULL, mt, mbytes, 1, VSH_ONE_SIDED);
    fx_shader(&sh[2], VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, tab[2], tbytes[2], NULL, mt, mbytes, 1, VSH_ONE_SIDED);
    for (unsigned i = 0; i < 3; i++) {
        lut[i] = tu_alloc(VSH_LUT_BYTES);
        fx_shader(&sh[3 + i], VSH_KERNEL_LUT, layouts[i], tab[i], tbytes[i], lut[i], mt, mbytes, 1, VSH_ONE_SIDED);
    }
    vsh_light lights[80];
    unsigned nl = fx_lights(lights, 80, 36, 0x6C69676874u);
    assert_true(nl >= 64);

    /* Bound: F and G are each within 1/2 LSB + the tie window w of their exact
     * values (test_entry_vs_double), so F + G is within 1 + 2w of the exact
     * N.L; the clamp to [-1, 1] cannot increase the error (the exact N.L is
     * inside). */
    double bound = 1.0 + 2.0 * tie_window();
    const double *dirs = or_dir_table();
    tu_tally eq, acc;
    tu_tally_init(&eq, "all layouts and LUTs: identical N.L bits");
    tu_tally_init(&acc, "N.L vs double N.L of the code directions");
    tu_worst w;
    tu_worst_init(&w, "|N.L - 2^14 N.L(double)|");
    double sum2 = 0.0;
    unsigned long long n = 0;
    for (unsigned li = 0; li < nl; li++) {
        for (unsigned s = 0; s < N_SHADERS; s++) assert_int_equal(vsh_shader_set_light(&sh[s], lights[li]), VSH_OK);
        const double *ld = &dirs[((uint32_t)lights[li].phi << 8 | lights[li].theta) * 3u];
        for (uint32_t c = 0; c < 65536u; c++) {
            vsh_q14 ref = vsh_shader_code_nl(&sh[0], c);
            for (unsigned s = 1; s < N_SHADERS; s++) {
                vsh_q14 v = vsh_shader_code_nl(&sh[s], c);
                TU_CHECK(&eq, v == ref, "%s light(%u,%u) code(%u,%u): %d vs paper768 %d", names[s], lights[li].phi,
                         lights[li].theta, c >> 8, c & 0xFFu, v, ref);
            }
            double exact = 16384.0 * or_dot3(&dirs[c * 3u], ld);
            double e = fabs((double)ref - exact);
            sum2 += e * e;
            n++;
            tu_worst_add(&w, e, "light(%u,%u) code(%u,%u) got %d exact %.4f", lights[li].phi, lights[li].theta,
                         c >> 8, c & 0xFFu, ref, exact);
            TU_CHECK(&acc, e <= bound, "light(%u,%u) code(%u,%u) got %d exact %.4f", lights[li].phi,
                     lights[li].theta, c >> 8, c & 0xFFu, ref, exact);
        }
    }
    printf("  %u lights x 65536 codes x %d shaders\n", nl, N_SHADERS);
    tu_worst_print(&w, "LSB Q1.14");
    printf("  rms %.4f LSB; derived bound %.6f LSB\n", sqrt(sum2 / (double)n), bound);
    tu_tally_done(&eq);
    tu_tally_done(&acc);
    for (unsigned i = 0; i < 3; i++) {
        free(tab[i]);
        free(lut[i]);
    }
    free(mt);
}

static void test_rom_tables(void **state)
{
    (void)state;
    for (unsigned i = 0; i < 3; i++) {
        size_t n;
        vsh_q14 *built = fx_tables(layouts[i], &n);
        const vsh_q14 *rom = vsh_rom_tables(layouts[i]);
        assert_non_null(rom);
        size_t first = n;
        for (size_t j = 0; j < n / 2u; j++)
            if (rom[j] != built[j]) {
                first = j;
                break;
            }
        if (first != n) printf("  %s: ROM differs first at entry %zu: %d vs %d\n", vsh_layout_name(layouts[i]), first,
                               rom[first], built[first]);
        assert_int_equal(memcmp(rom, built, n), 0);
        free(built);
    }
    assert_null(vsh_rom_tables((vsh_layout)0));
    assert_null(vsh_rom_tables((vsh_layout)4));
}

/* The light only moves index offsets: table memory stays bit for bit the same
 * through many light moves and shading passes, for every kernel. */
static void test_light_move_leaves_tables(void **state)
{
    (void)state;
    vsh_material m = {4096, 28672, 255, 255, 255, 255};
    size_t mbytes;
    uint32_t *mt = fx_material_table(&m, 1, &mbytes);
    uint32_t *mt_copy = tu_alloc(mbytes);
    memcpy(mt_copy, mt, mbytes);
    uint32_t vox[512], out[512];
    for (uint32_t i = 0; i < 512u; i++) vox[i] = vsh_voxel_pack(0, 1u + (i & 0x7Fu), (i * 37u) & 0xFFu, (i * 101u) & 0xFFu);
    tu_rng r;
    tu_seed(&r, 99);
    for (unsigned i = 0; i < 3; i++) {
        for (int use_lut = 0; use_lut < 2; use_lut++) {
            size_t n;
            vsh_q14 *tab = fx_tables(layouts[i], &n);
            vsh_q14 *copy = tu_alloc(n);
            memcpy(copy, tab, n);
            vsh_q14 *lut = use_lut ? tu_alloc(VSH_LUT_BYTES) : NULL;
            vsh_shader sh;
            fx_shader(&sh, use_lut ? VSH_KERNEL_LUT : table_kernels[i], layouts[i], tab, n, lut, mt, mbytes, 1,
                      VSH_TWO_SIDED);
            for (int k = 0; k < (use_lut ? 100 : 2000); k++) {
                assert_int_equal(vsh_shader_set_light(&sh, fx_light(tu_below(&r, 256), tu_below(&r, 256))), VSH_OK);
                if (k % 10 == 0) assert_int_equal(vsh_shade(&sh, vox, out, 512), VSH_OK);
            }
            assert_ptr_equal(sh.tables, tab);
            assert_int_equal(memcmp(copy, tab, n), 0);
            assert_int_equal(memcmp(mt_copy, mt, mbytes), 0);
            free(tab);
            free(copy);
            free(lut);
        }
    }
    free(mt);
    free(mt_copy);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_entry_vs_double),
        cmocka_unit_test(test_entry_periodic),
        cmocka_unit_test(test_sizes_and_names),
        cmocka_unit_test(test_build_errors),
        cmocka_unit_test(test_build_guard),
        cmocka_unit_test(test_layout_contents),
        cmocka_unit_test(test_layout_equivalence_and_accuracy),
        cmocka_unit_test(test_rom_tables),
        cmocka_unit_test(test_light_move_leaves_tables),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
