/* test_kernels.c - every shading kernel against a double oracle: N.L, level, RGBA, padding rows, multiplication counts. */
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "support/oracle.h"
#include "volshade.h"
#include "volshade/host.h"
#include "vsh_instrument/mulcount.h"

#define NLB VSH_OPT_NL_BITS
/* A level differing by one from the exact nearest moves a channel by at most 255 / 2^NLB, rounded:
 * one 8-bit step at NLB = 8 (and 9), four at 6. */
static const double channel_step = (double)(256u >> NLB) > 1.0 ? (double)(256u >> NLB) : 1.0;
#define NV 65536u

static const vsh_material mats[] = {
    {0, 32768, 255, 128, 1, 10},
    {32768, 0, 255, 7, 0, 200},
    {16384, 16384, 255, 255, 255, 255},
    {20000, 20000, 255, 37, 200, 1},
    {9000, 20000, 17, 250, 99, 128},
};
#define NM 5u /* table rows 8: rows 5..7 are padding */

static const vsh_layout layouts[3] = {VSH_LAYOUT_PAPER768, VSH_LAYOUT_PAPER128, VSH_LAYOUT_QUARTER};
#define NK 6
static const char *knames[NK] = {"paper768", "paper128", "quarter", "lut/paper768", "lut/paper128", "lut/quarter"};

typedef void (*kernel_fn)(const vsh_shader *, const uint32_t *, uint32_t *, size_t);
static const kernel_fn direct[NK] = {vsh_kernel_paper768, vsh_kernel_paper128, vsh_kernel_quarter,
                                     vsh_kernel_lut, vsh_kernel_lut, vsh_kernel_lut};
static const kernel_fn counted[NK] = {vsh_kernel_paper768_counted, vsh_kernel_paper128_counted,
                                      vsh_kernel_quarter_counted, vsh_kernel_lut_counted, vsh_kernel_lut_counted,
                                      vsh_kernel_lut_counted};

static struct {
    vsh_q14 *tab[3];
    size_t tbytes[3];
    vsh_q14 *lut[3];
    uint32_t *mt;
    size_t mbytes;
    double bound; /* N.L bound of the table kernels, LSB Q1.14 */
} g;

static int setup(void **state)
{
    (void)state;
    for (unsigned i = 0; i < 3; i++) {
        g.tab[i] = fx_tables(layouts[i], &g.tbytes[i]);
        g.lut[i] = tu_alloc(VSH_LUT_BYTES);
    }
    g.mt = fx_material_table(mats, NM, &g.mbytes);
    /* As in test_tables.c: F and G each within 1/2 LSB + the tie window
     * (3 E + 1) 2^-16 of exact, E the integer cosine's worst error; clamp and
     * sides (max(0, x), |x|) are 1-Lipschitz and the exact value is inside. */
    g.bound = 1.0 + 2.0 * (3.0 * fx_cos_q30_worst() + 1.0) * ldexp(1.0, -16);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    for (unsigned i = 0; i < 3; i++) {
        free(g.tab[i]);
        free(g.lut[i]);
    }
    free(g.mt);
    return 0;
}

static void make_shaders(vsh_shader sh[NK], vsh_sides sides)
{
    static const vsh_kernel tk[3] = {VSH_KERNEL_PAPER768, VSH_KERNEL_PAPER128, VSH_KERNEL_QUARTER};
    for (unsigned i = 0; i < 3; i++) {
        fx_shader(&sh[i], tk[i], layouts[i], g.tab[i], g.tbytes[i], NULL, g.mt, g.mbytes, NM, sides);
        fx_shader(&sh[3 + i], VSH_KERNEL_LUT, layouts[i], g.tab[i], g.tbytes[i], g.lut[i], g.mt, g.mbytes, NM, sides);
    }
}

static uint32_t expected_word(const vsh_material *m, uint32_t level)
{
    return vsh_rgba_pack(or_channel_level(m->ka, m->kd, level, NLB, m->r), or_channel_level(m->ka, m->kd, level, NLB, m->g),
                         or_channel_level(m->ka, m->kd, level, NLB, m->b), m->a);
}

static double apply_sides(double nl, vsh_sides s)
{
    if (s == VSH_TWO_SIDED) nl = fabs(nl);
    else if (nl < 0.0) nl = 0.0;
    return nl > 1.0 ? 1.0 : nl;
}

/* Distance (LSB Q1.14) from x to the nearest level boundary 2^(14-bits) (k + 1/2). */
static double level_boundary_distance(double x)
{
    double step = ldexp(1.0, 14 - NLB);
    double f = x / step - 0.5;
    return fabs(f - nearbyint(f)) * step;
}

static unsigned ch(uint32_t w, int c)
{
    return (w >> (8 * c)) & 0xFFu;
}

/* The paper's kernels and the LUT on every normal code, one- and two-sided,
 * 44 lights: N.L within the derived bound; the level (N.L + 2^(13-bits)) >>
 * (14-bits) equal to the exact nearest level except where the exact N.L is
 * within that bound of a level boundary; RGBA exactly the material formula
 * at the kernel's level, so each channel within one of the oracle's; zero
 * gradients ambient only; the direct and counted kernels identical. */
static void test_table_kernels(void **state)
{
    (void)state;
    uint32_t *vox = tu_alloc(NV * 4u), *out = tu_alloc(NV * 4u), *out2 = tu_alloc(NV * 4u);
    vsh_q14 *nl = tu_alloc(NV * 2u);
    double *ref = tu_alloc(NV * sizeof *ref);
    for (uint32_t i = 0; i < NV; i++) {
        uint32_t mag = (i % 97u == 0) ? 0u : 1u + (i * 13u) % 255u;
        vox[i] = vsh_voxel_pack(i % NM, mag, i >> 8, i & 0xFFu);
    }
    vsh_light lights[64];
    unsigned nlights = fx_lights(lights, 64, 8, 0x6B65726Eu);
    const double *dirs = or_dir_table();
    tu_tally t;
    tu_tally_init(&t, "table kernels vs double oracle (N.L, level, RGBA)");
    tu_worst wn, wc;
    tu_worst_init(&wn, "|N.L - 2^14 N.L(oracle)| after sides");
    tu_worst_init(&wc, "|channel - oracle channel|");
    long level_diff = 0, checks = 0;
    unsigned long long muls = 0;
    for (int sides = 0; sides < 2; sides++) {
        vsh_shader sh[NK];
        make_shaders(sh, (vsh_sides)sides);
        for (unsigned li = 0; li < nlights; li++) {
            const double *ld = &dirs[((uint32_t)lights[li].phi << 8 | lights[li].theta) * 3u];
            for (uint32_t i = 0; i < NV; i++)
                ref[i] = vsh_voxel_magnitude(vox[i]) == 0 ? 0.0 : apply_sides(or_dot3(&dirs[i * 3u], ld), (vsh_sides)sides);
            for (unsigned k = 0; k < NK; k++) {
                assert_int_equal(vsh_shader_set_light(&sh[k], lights[li]), VSH_OK);
                assert_int_equal(vsh_shade(&sh[k], vox, out, NV), VSH_OK);
                assert_int_equal(vsh_shade_nl(&sh[k], vox, nl, NV), VSH_OK);
                for (uint32_t i = 0; i < NV; i++) {
                    const vsh_material *m = &mats[i % NM];
                    double exact = 16384.0 * ref[i];
                    double e = fabs((double)nl[i] - exact);
                    checks++;
                    tu_worst_add(&wn, e, "%s %s light(%u,%u) code(%u,%u) nl %d exact %.4f", knames[k],
                                 sides ? "two" : "one", lights[li].phi, lights[li].theta, i >> 8, i & 0xFFu, nl[i], exact);
                    TU_CHECK(&t, e <= g.bound && nl[i] >= 0 && nl[i] <= 16384,
                             "%s %s light(%u,%u) code(%u,%u) mag %u: nl %d exact %.4f", knames[k], sides ? "two" : "one",
                             lights[li].phi, lights[li].theta, i >> 8, i & 0xFFu, vsh_voxel_magnitude(vox[i]), nl[i], exact);
                    if (vsh_voxel_magnitude(vox[i]) == 0) TU_CHECK(&t, nl[i] == 0, "zero gradient nl %d", nl[i]);
                    else {
                        int32_t c = vsh_shader_code_nl(&sh[k], i);
                        int32_t s = sides ? (c < 0 ? -c : c) : (c < 0 ? 0 : c);
                        TU_CHECK(&t, nl[i] == s, "%s code_nl %d vs shade_nl %d", knames[k], c, nl[i]);
                    }
                    uint32_t level = ((uint32_t)nl[i] + (1u << (13 - NLB))) >> (14 - NLB);
                    uint32_t lo = or_level(ref[i], NLB);
                    if (level != lo) {
                        level_diff++;
                        TU_CHECK(&t, (level > lo ? level - lo : lo - level) == 1 &&
                                         level_boundary_distance(exact) <= g.bound,
                                 "%s light(%u,%u) code %u: level %u, exact level %u (N.L %.4f LSB)", knames[k],
                                 lights[li].phi, lights[li].theta, i, level, lo, exact);
                    }
                    uint32_t want = expected_word(m, level);
                    TU_CHECK(&t, out[i] == want, "%s light(%u,%u) voxel 0x%08x: rgba 0x%08x, want 0x%08x (level %u)",
                             knames[k], lights[li].phi, lights[li].theta, vox[i], out[i], want, level);
                    uint32_t wo = expected_word(m, lo);
                    for (int cc = 0; cc < 3; cc++) {
                        double d = fabs((double)ch(out[i], cc) - (double)ch(wo, cc));
                        tu_worst_add(&wc, d, "%s voxel 0x%08x channel %d", knames[k], vox[i], cc);
                        TU_CHECK(&t, d <= channel_step, "%s voxel 0x%08x channel %d: %u vs oracle %u", knames[k], vox[i], cc,
                                 ch(out[i], cc), ch(wo, cc));
                    }
                    TU_CHECK(&t, vsh_rgba_a(out[i]) == m->a, "alpha %u want %u", vsh_rgba_a(out[i]), m->a);
                }
                if (li % 4 == 0) {
                    memset(out2, 0x5A, NV * 4u);
                    direct[k](&sh[k], vox, out2, NV);
                    TU_CHECK(&t, memcmp(out, out2, NV * 4u) == 0, "%s: direct kernel differs from vsh_shade", knames[k]);
                    memset(out2, 0x5A, NV * 4u);
                    unsigned long long before = vsh_mul_count;
                    counted[k](&sh[k], vox, out2, NV);
                    muls += vsh_mul_count - before;
                    TU_CHECK(&t, vsh_mul_count == before, "%s_counted: %llu multiplications for %u voxels", knames[k],
                             vsh_mul_count - before, NV);
                    TU_CHECK(&t, memcmp(out, out2, NV * 4u) == 0, "%s: counted kernel differs", knames[k]);
                }
            }
        }
    }
    printf("  %u lights x 2 sides x %d kernels x %u voxels = %ld\n", nlights, NK, NV, checks);
    tu_worst_print(&wn, "LSB Q1.14");
    printf("  derived N.L bound %.6f LSB; level differs from the exact nearest level %ld times (%.4f%%)\n", g.bound,
           level_diff, 100.0 * (double)level_diff / (double)checks);
    tu_worst_print(&wc, "levels of 8 bits");
    printf("  multiplications counted in table/LUT kernels: %llu\n", muls);
    tu_tally_done(&t);
    free(vox);
    free(out);
    free(out2);
    free(nl);
    free(ref);
}

/* The material index is masked, never checked: rows past the last material
 * read 0 (transparent black), indices past the table alias by the mask. */
static void test_material_padding(void **state)
{
    (void)state;
    tu_tally t;
    tu_tally_init(&t, "material index beyond n: padding row 0 / mask");
    uint32_t vox[256 * 4], out[256 * 4];
    for (uint32_t i = 0; i < 256u * 4u; i++) vox[i] = vsh_voxel_pack(i & 0xFFu, 1u + (i >> 8) * 60u, (i * 7u) & 0xFFu, i >> 2);
    static const uint32_t ns[] = {1, 5, 8, 9, 256};
    vsh_material many[256];
    for (unsigned i = 0; i < 256; i++) many[i] = mats[i % NM];
    for (unsigned ni = 0; ni < 5; ni++) {
        uint32_t n = ns[ni], rows = 0;
        assert_int_equal(vsh_material_table_rows(n, &rows), VSH_OK);
        size_t mb;
        uint32_t *mt = fx_material_table(many, n, &mb);
        for (unsigned k = 0; k < NK; k++) {
            vsh_shader sh;
            vsh_kernel kern = k < 3 ? (vsh_kernel)(VSH_KERNEL_PAPER768 + k) : VSH_KERNEL_LUT;
            fx_shader(&sh, kern, layouts[k % 3], g.tab[k % 3], g.tbytes[k % 3], k < 3 ? NULL : g.lut[k % 3], mt, mb, n,
                      VSH_ONE_SIDED);
            assert_int_equal(vsh_shader_set_light(&sh, fx_light(100, 200)), VSH_OK);
            assert_int_equal(vsh_shade(&sh, vox, out, 256u * 4u), VSH_OK);
            vsh_q14 nl[256 * 4];
            assert_int_equal(vsh_shade_nl(&sh, vox, nl, 256u * 4u), VSH_OK);
            for (uint32_t i = 0; i < 256u * 4u; i++) {
                uint32_t row = vsh_voxel_material(vox[i]) & (rows - 1u);
                uint32_t level = ((uint32_t)nl[i] + (1u << (13 - NLB))) >> (14 - NLB);
                uint32_t want = row < n ? expected_word(&many[row], level) : 0u;
                TU_CHECK(&t, out[i] == want, "%s n=%u material %u: 0x%08x want 0x%08x", knames[k], n,
                         vsh_voxel_material(vox[i]), out[i], want);
            }
        }
        free(mt);
    }
    tu_tally_done(&t);
}

/* ---- traditional fixed point ------------------------------------------------ */

static double q15_round(double v)
{
    return floor(v * 32767.0 + 0.5);
}

/* trad_fixed on Q15 normals (the 65,536 code directions rounded, and zero
 * normals).  Oracle: the double dot of the Q15 normal (raw / 2^15) with the
 * light's exact code direction.  Bound on N.L, in Q1.14 LSB:
 *   light rounding   sum |n_k| |l_k - 2^14 L_k| (the kernel's Q1.14 light);
 *   Q1.29 -> Q15     1/2 Q15 LSB = 0.25;
 *   Q15 -> Q1.14     an odd Q15 value halves to x.5: 0.5;
 * sides and clamp are 1-Lipschitz.  RGB: c = Ka col + KdC N.L with KdC =
 * round(Kd col) in Q8 (off by <= 2^-9) and N.L off by the first two terms
 * above, so the channel before rounding is within
 * d = 2^-9 + Kd col (light + 0.25) 2^-14 of the exact value; the channel
 * may differ from the exact round only where the exact value is within d of
 * a .5 tie, and then by one. */
static void test_trad_fixed(void **state)
{
    (void)state;
    vsh_trad_voxel *tv = tu_alloc(NV * sizeof *tv);
    const double *dirs = or_dir_table();
    for (uint32_t i = 0; i < NV; i++) {
        for (int a = 0; a < 3; a++) tv[i].n[a] = (vsh_q15)q15_round(dirs[i * 3u + a]);
        if (i % 101u == 0) tv[i].n[0] = tv[i].n[1] = tv[i].n[2] = 0;
        tv[i].material = (uint8_t)(i % 8u); /* 5, 6, 7: padding rows */
        tv[i].magnitude = (uint8_t)(i & 0xFFu);
    }
    size_t tb = fx_trad_materials_size(NM);
    assert_true(tb >= 8u * sizeof(vsh_trad_material));
    vsh_trad_material *tm = tu_alloc(tb);
    assert_int_equal(vsh_trad_materials_build(mats, NM, tm, tb), VSH_OK);
    uint32_t *out = tu_alloc(NV * 4u), *out2 = tu_alloc(NV * 4u);
    vsh_q14 *nl = tu_alloc(NV * 2u);
    vsh_light lights[64];
    unsigned nlights = fx_lights(lights, 64, 8, 0x74726164u);
    tu_tally t;
    tu_tally_init(&t, "trad_fixed vs double oracle");
    tu_worst wn, wr;
    tu_worst_init(&wn, "|N.L - 2^14 N.L(oracle)|");
    tu_worst_init(&wr, "N.L error / per-voxel bound");
    long ch_diff = 0;
    for (int sides = 0; sides < 2; sides++) {
        for (unsigned li = 0; li < nlights; li++) {
            vsh_trad_shader ts;
            assert_int_equal(vsh_trad_shader_init(&ts, &lights[li], (vsh_sides)sides, tm, tb, NM), VSH_OK);
            int16_t lq[3];
            assert_int_equal(vsh_light_vector_q14(&lights[li], lq), VSH_OK);
            TU_CHECK(&t, ts.l[0] == lq[0] && ts.l[1] == lq[1] && ts.l[2] == lq[2], "shader light != light_vector_q14");
            const double *L = &dirs[((uint32_t)lights[li].phi << 8 | lights[li].theta) * 3u];
            double dl[3];
            for (int a = 0; a < 3; a++) dl[a] = fabs((double)lq[a] - 16384.0 * L[a]);
            assert_int_equal(vsh_shade_trad_fixed(&ts, tv, out, NV), VSH_OK);
            assert_int_equal(vsh_shade_nl_trad_fixed(&ts, tv, nl, NV), VSH_OK);
            for (uint32_t i = 0; i < NV; i++) {
                double n[3] = {tv[i].n[0] / 32768.0, tv[i].n[1] / 32768.0, tv[i].n[2] / 32768.0};
                double ref = apply_sides(or_dot3(n, L), (vsh_sides)sides);
                double light_err = fabs(n[0]) * dl[0] + fabs(n[1]) * dl[1] + fabs(n[2]) * dl[2];
                double bound = light_err + 0.25 + 0.5;
                double e = fabs((double)nl[i] - 16384.0 * ref);
                tu_worst_add(&wn, e, "%s light(%u,%u) n=(%d,%d,%d) nl %d exact %.4f", sides ? "two" : "one",
                             lights[li].phi, lights[li].theta, tv[i].n[0], tv[i].n[1], tv[i].n[2], nl[i], 16384.0 * ref);
                tu_worst_add(&wr, e / bound, "light(%u,%u) voxel %u", lights[li].phi, lights[li].theta, i);
                TU_CHECK(&t, e <= bound, "%s light(%u,%u) n=(%d,%d,%d): nl %d exact %.4f bound %.3f",
                         sides ? "two" : "one", lights[li].phi, lights[li].theta, tv[i].n[0], tv[i].n[1], tv[i].n[2],
                         nl[i], 16384.0 * ref, bound);
                if (tv[i].material >= NM) {
                    TU_CHECK(&t, out[i] == 0, "padding material %u: 0x%08x", tv[i].material, out[i]);
                    continue;
                }
                const vsh_material *m = &mats[tv[i].material];
                const uint32_t col[3] = {m->r, m->g, m->b};
                for (int c = 0; c < 3; c++) {
                    double cr = or_channel_real(m->ka, m->kd, ref, col[c]);
                    double d = ldexp(1.0, -9) + (double)m->kd / 32768.0 * col[c] * (light_err + 0.25) * ldexp(1.0, -14);
                    unsigned want = (unsigned)floor(cr + 0.5), got = ch(out[i], c);
                    if (got != want) {
                        ch_diff++;
                        TU_CHECK(&t, (got > want ? got - want : want - got) == 1 && or_tie_distance(cr) <= d,
                                 "light(%u,%u) voxel %u channel %d: %u, exact %.5f (tie window %.3g)", lights[li].phi,
                                 lights[li].theta, i, c, got, cr, d);
                    }
                }
                TU_CHECK(&t, vsh_rgba_a(out[i]) == m->a, "alpha");
            }
            if (li % 8 == 0) {
                unsigned long long before = vsh_mul_count;
                memset(out2, 0x5A, NV * 4u);
                assert_int_equal(vsh_shade_trad_fixed_counted(&ts, tv, out2, NV), VSH_OK);
                unsigned long long used = vsh_mul_count - before;
                TU_CHECK(&t, used == 6ull * NV, "trad_fixed_counted: %llu multiplications for %u voxels (%.3f each)",
                         used, NV, (double)used / NV);
                TU_CHECK(&t, memcmp(out, out2, NV * 4u) == 0, "trad_fixed counted output differs");
                if (li == 0 && sides == 0) printf("  trad_fixed: %.3f multiplications per voxel\n", (double)used / NV);
            }
        }
    }
    tu_worst_print(&wn, "LSB Q1.14");
    tu_worst_print(&wr, "");
    printf("  channels differing from the exact round: %ld (all within their tie window)\n", ch_diff);
    tu_tally_done(&t);
    free(tv);
    free(tm);
    free(out);
    free(out2);
    free(nl);
}

/* trad_float on float normals (the code directions and zero normals); oracle
 * the double dot of the same float normal with the exact light.  Float error
 * of N.L: the light rounded to float (sum |n_k||L_k| 2^-24 <= 2^-24 by
 * Cauchy-Schwarz), three products (2^-24 relative each, sum <= 2^-24) and two
 * additions (2^-24 relative each of a partial sum <= 1): 4 2^-24; 5 2^-24
 * covers |n| a hair above 1.  Channel: KaC = Ka col and KdC = Kd col are
 * exact in float (<= 24 significant bits); KdC N.L carries KdC 5 2^-24 from
 * N.L and col 2^-24 from its rounding, the sum col 2 2^-24 from its own, so
 * before rounding a channel is within d = col (5 Kd + 3) 2^-24 of exact and
 * may differ from the exact round only within d of a .5 tie, and then by one. */
static void test_trad_float(void **state)
{
    (void)state;
    vsh_float_voxel *fv = tu_alloc(NV * sizeof *fv);
    const double *dirs = or_dir_table();
    for (uint32_t i = 0; i < NV; i++) {
        for (int a = 0; a < 3; a++) fv[i].n[a] = (float)dirs[i * 3u + a];
        if (i % 101u == 0) fv[i].n[0] = fv[i].n[1] = fv[i].n[2] = 0.0f;
        fv[i].material = (uint8_t)(i % 8u);
        fv[i].magnitude = (uint8_t)(i & 0xFFu);
    }
    size_t fb = fx_trad_float_materials_size(NM);
    assert_true(fb >= 8u * sizeof(vsh_trad_float_material));
    vsh_trad_float_material *fm = tu_alloc(fb);
    assert_int_equal(vsh_trad_float_materials_build(mats, NM, fm, fb), VSH_OK);
    uint32_t *out = tu_alloc(NV * 4u), *out2 = tu_alloc(NV * 4u);
    float *nl = tu_alloc(NV * sizeof *nl);
    vsh_light lights[64];
    unsigned nlights = fx_lights(lights, 64, 8, 0x666C74u);
    tu_tally t;
    tu_tally_init(&t, "trad_float vs double oracle");
    tu_worst wn;
    tu_worst_init(&wn, "|N.L - N.L(oracle)|");
    const double nb = 5.0 * ldexp(1.0, -24);
    long ch_diff = 0;
    for (int sides = 0; sides < 2; sides++) {
        for (unsigned li = 0; li < nlights; li++) {
            vsh_trad_float_shader ts;
            assert_int_equal(vsh_trad_float_shader_init(&ts, &lights[li], (vsh_sides)sides, fm, fb, NM), VSH_OK);
            const double *L = &dirs[((uint32_t)lights[li].phi << 8 | lights[li].theta) * 3u];
            for (int a = 0; a < 3; a++)
                TU_CHECK(&t, fabs((double)ts.l[a] - L[a]) <= ldexp(1.0, -24), "float light axis %d: %.9g vs %.12g", a,
                         (double)ts.l[a], L[a]);
            assert_int_equal(vsh_shade_trad_float(&ts, fv, out, NV), VSH_OK);
            assert_int_equal(vsh_shade_nl_trad_float(&ts, fv, nl, NV), VSH_OK);
            for (uint32_t i = 0; i < NV; i++) {
                double n[3] = {fv[i].n[0], fv[i].n[1], fv[i].n[2]};
                double ref = apply_sides(or_dot3(n, L), (vsh_sides)sides);
                double e = fabs((double)nl[i] - ref);
                tu_worst_add(&wn, e, "light(%u,%u) voxel %u nl %.9g exact %.12g", lights[li].phi, lights[li].theta, i,
                             (double)nl[i], ref);
                TU_CHECK(&t, e <= nb, "%s light(%u,%u) voxel %u: nl %.9g exact %.12g", sides ? "two" : "one",
                         lights[li].phi, lights[li].theta, i, (double)nl[i], ref);
                if (fv[i].material >= NM) {
                    TU_CHECK(&t, out[i] == 0, "padding material %u: 0x%08x", fv[i].material, out[i]);
                    continue;
                }
                const vsh_material *m = &mats[fv[i].material];
                const uint32_t col[3] = {m->r, m->g, m->b};
                for (int c = 0; c < 3; c++) {
                    double cr = or_channel_real(m->ka, m->kd, ref, col[c]);
                    double d = (double)col[c] * ((double)m->kd / 32768.0 * 5.0 + 3.0) * ldexp(1.0, -24);
                    unsigned want = (unsigned)floor(cr + 0.5), got = ch(out[i], c);
                    if (got != want) {
                        ch_diff++;
                        TU_CHECK(&t, (got > want ? got - want : want - got) == 1 && or_tie_distance(cr) <= d,
                                 "light(%u,%u) voxel %u channel %d: %u, exact %.7f (window %.3g)", lights[li].phi,
                                 lights[li].theta, i, c, got, cr, d);
                    }
                }
                TU_CHECK(&t, vsh_rgba_a(out[i]) == m->a, "alpha");
            }
            if (li % 8 == 0) {
                unsigned long long before = vsh_mul_count;
                memset(out2, 0x5A, NV * 4u);
                assert_int_equal(vsh_shade_trad_float_counted(&ts, fv, out2, NV), VSH_OK);
                unsigned long long used = vsh_mul_count - before;
                TU_CHECK(&t, used == 6ull * NV, "trad_float_counted: %llu multiplications for %u voxels (%.3f each)",
                         used, NV, (double)used / NV);
                TU_CHECK(&t, memcmp(out, out2, NV * 4u) == 0, "trad_float counted output differs");
                if (li == 0 && sides == 0) printf("  trad_float: %.3f multiplications per voxel\n", (double)used / NV);
            }
        }
    }
    tu_worst_print(&wn, "");
    printf("  channels differing from the exact round: %ld (all within their tie window)\n", ch_diff);
    tu_tally_done(&t);
    free(fv);
    free(fm);
    free(out);
    free(out2);
    free(nl);
}

/* Shading stops at n: a guard after the output stays untouched, n = 0 writes nothing. */
static void test_output_guard(void **state)
{
    (void)state;
    vsh_shader sh[NK];
    make_shaders(sh, VSH_TWO_SIDED);
    uint32_t vox[37], out[37 + 8];
    for (uint32_t i = 0; i < 37u; i++) vox[i] = vsh_voxel_pack(i % NM, 9, i * 7u, i * 5u);
    for (unsigned k = 0; k < NK; k++) {
        assert_int_equal(vsh_shader_set_light(&sh[k], fx_light(3, 250)), VSH_OK);
        for (int j = 0; j < 45; j++) out[j] = 0xA5A5A5A5u;
        assert_int_equal(vsh_shade(&sh[k], vox, out, 37), VSH_OK);
        for (int j = 37; j < 45; j++) assert_int_equal(out[j], 0xA5A5A5A5u);
        assert_int_equal(vsh_shade(&sh[k], vox, out + 40, 0), VSH_OK);
        for (int j = 37; j < 45; j++) assert_int_equal(out[j], 0xA5A5A5A5u);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_kernels),
        cmocka_unit_test(test_material_padding),
        cmocka_unit_test(test_trad_fixed),
        cmocka_unit_test(test_trad_float),
        cmocka_unit_test(test_output_guard),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
