/* test_zero_code.c - VSH_OPT_ZERO_CODE: normal code 0 reserved for the zero gradient, the level table's 0 entry.
 *
 * Runs under both values of the option; each check states what it expects
 * under each.  Under 1: no gradient is encoded with code 0 (a direction that
 * rounds to it gets the nearer of theta 1 and 255, the +z axis theta 1), both
 * encoders alike; the LUT kernel's level table holds level 0 at code 0, so the
 * tuned level-table loop (no mask) shades a zero-gradient word with ambient
 * light only, the value vsh_material_shade_level gives at level 0, and every
 * word the encoder can write as the reference loop does.  Under 0: +z is code
 * 0 and the same shading holds through the mask.
 */
#include "support/fixture.h"
#include "support/testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "volshade.h"
#include "volshade/host.h"

#define PI 3.14159265358979323846

/* The nearest theta code of azimuth atan2(y, x) in double, and how far the
 * azimuth is from a half-way point between two codes (in codes). */
static uint32_t nearest_theta(double x, double y, double *to_tie)
{
    double a = atan2(y, x) * 128.0 / PI; /* in codes, (-128, 128] */
    double r = floor(a + 0.5);
    *to_tie = fabs(fabs(a - r) - 0.5);
    return (uint32_t)((int32_t)r & 255);
}

/* One gradient through both encoders: asserts what the option says about code 0. */
static void check_gradient(const int32_t gr[3], unsigned *remapped, unsigned *zero_codes)
{
    uint32_t m, p, t, mf, pf, tf, tie_t;
    double tie;
    assert_int_equal(vsh_encode_gradient(gr, 0u, &m, &p, &t), VSH_OK);
    assert_int_equal(vsh_encode_gradient_float(gr, 0u, &mf, &pf, &tf), VSH_OK);
    assert_true(m >= 1u);
    if (p != 0u)
        return;
    tie_t = nearest_theta((double)gr[0], (double)gr[1], &tie);
    if (gr[0] == 0 && gr[1] == 0) { /* the +z axis: no azimuth */
        assert_int_equal(t, VSH_OPT_ZERO_CODE ? 1u : 0u);
        assert_int_equal(tf, t);
        *remapped += VSH_OPT_ZERO_CODE ? 1u : 0u;
        *zero_codes += VSH_OPT_ZERO_CODE ? 0u : 1u;
        return;
    }
    if (tie < 1e-6)
        return; /* on a half-way azimuth: either neighbour is right */
    if (tie_t == 0u) {
        if (VSH_OPT_ZERO_CODE) {
            uint32_t want = gr[1] >= 0 ? 1u : 255u; /* the side the azimuth lies on */
            if (t != want || tf != want)
                fail_msg("g (%d, %d, %d): theta %u (float %u), want %u: code 0 is reserved", (int)gr[0], (int)gr[1],
                         (int)gr[2], (unsigned)t, (unsigned)tf, (unsigned)want);
            ++*remapped;
        } else {
            assert_int_equal(t, 0u);
            assert_int_equal(tf, 0u);
            ++*zero_codes;
        }
    } else if (t != tie_t || tf != tie_t) {
        fail_msg("g (%d, %d, %d): theta %u (float %u), nearest %u", (int)gr[0], (int)gr[1], (int)gr[2], (unsigned)t,
                 (unsigned)tf, (unsigned)tie_t);
    }
    if (VSH_OPT_ZERO_CODE)
        assert_false(p == 0u && t == 0u);
}

/* The phi-0 cap (polar angle below pi/256, rho / gz < 0.01227) at two scales
 * of gz, on a grid that crosses theta 0 and its neighbours. */
static void test_encoder_reserves_code_zero(void **state)
{
    static const int32_t zs[] = {1 << 25, 1 << 25, 100000, 4000, 81};
    static const int32_t steps[] = {4111, 37, 9, 1, 1};
    unsigned remapped = 0, zero_codes = 0, n = 0;
    size_t zi;
    uint32_t m, p, t;
    const int32_t zero[3] = {0, 0, 0};
    (void)state;
    assert_int_equal(vsh_encode_gradient(zero, 0u, &m, &p, &t), VSH_OK);
    assert_true(m == 0u && p == 0u && t == 0u); /* the zero gradient's word is the same under both values */
    for (zi = 0; zi < sizeof zs / sizeof zs[0]; ++zi) {
        int32_t x, y;
        const int32_t lim = steps[zi] * 100 < zs[zi] / 82 ? steps[zi] * 100 : zs[zi] / 82;
        for (x = -lim; x <= lim; x += steps[zi])
            for (y = -lim; y <= lim; y += steps[zi]) {
                const int32_t gr[3] = {x, y, zs[zi]};
                check_gradient(gr, &remapped, &zero_codes);
                ++n;
            }
    }
    printf("   %u gradients in the phi-0 cap: %u moved off code 0, %u coded 0 (VSH_OPT_ZERO_CODE %d)\n", n,
           remapped, zero_codes, VSH_OPT_ZERO_CODE);
    /* the scan reached the code: under 1 every such direction moved, under 0 they kept it */
    assert_true(VSH_OPT_ZERO_CODE ? remapped > 100u && zero_codes == 0u : zero_codes > 100u && remapped == 0u);
}

static const vsh_material mats[] = {
    {3277, 29491, 255, 255, 255, 255}, {0, 32768, 230, 160, 120, 128}, {32768, 0, 40, 90, 250, 200},
};
#define NM 3u
#define ROWS 4u

/* Every code with a gradient and the zero gradient of every material byte,
 * lights at and beside the +z pole (where code 0's own N.L is near 1), both
 * sides: the level table's loop against the reference and against
 * vsh_material_shade_level at level 0 for the zero gradient. */
static void test_level_table_zero_entry(void **state)
{
    static const uint32_t lights[][2] = {{0, 0}, {0, 1}, {0, 255}, {1, 128}, {128, 0}, {255, 0}};
    const uint32_t nv = 65535u + 256u;
    size_t tb, mb, l;
    vsh_q14 *tables = fx_tables(VSH_LAYOUT_QUARTER, &tb);
    uint32_t *mt = fx_material_table(mats, NM, &mb);
    vsh_q14 *lut = tu_alloc(VSH_LUT_BYTES);
    uint16_t *levels = tu_alloc(VSH_LUT_LEVELS_BYTES);
    uint32_t *in = tu_alloc(nv * 4u), *ref = tu_alloc(nv * 4u), *out = tu_alloc(nv * 4u);
    uint32_t i, mat;
    int sd;
    (void)state;
    for (i = 1; i < 65536u; ++i)
        in[i - 1u] = ((i * 11u) & 255u) << 24 | (1u + i % 255u) << 16 | i;
    for (mat = 0; mat < 256u; ++mat)
        in[65535u + mat] = mat << 24; /* the zero gradient as the encoder writes it */
    for (sd = 0; sd < 2; ++sd)
        for (l = 0; l < sizeof lights / sizeof lights[0]; ++l) {
            vsh_shader sh;
            fx_shader(&sh, VSH_KERNEL_LUT, VSH_LAYOUT_QUARTER, tables, tb, lut, mt, mb, NM,
                      sd ? VSH_TWO_SIDED : VSH_ONE_SIDED);
            assert_int_equal(vsh_shader_attach_lut_levels(&sh, levels, VSH_LUT_LEVELS_BYTES), VSH_OK);
            assert_int_equal(vsh_shader_set_light(&sh, fx_light(lights[l][0], lights[l][1])), VSH_OK);
            if (VSH_OPT_ZERO_CODE) {
                assert_int_equal(levels[0], 0u);
            } else { /* code 0 is +z: its entry is +z's own level */
                const int32_t v = sd ? abs((int)lut[0]) : (lut[0] < 0 ? 0 : lut[0]);
                const uint32_t level = ((uint32_t)v + (1u << (13 - VSH_OPT_NL_BITS))) >> (14 - VSH_OPT_NL_BITS);
                assert_int_equal(levels[0], level << 2);
            }
            vsh_kernel_lut_ref(&sh, in, ref, nv);
            memset(out, 0, nv * 4u);
            vsh_kernel_lut(&sh, in, out, nv);
            for (i = 0; i < nv; ++i)
                if (out[i] != ref[i])
                    fail_msg("light (%u, %u) %s-sided, word 0x%08x: reference 0x%08x, level table 0x%08x",
                             (unsigned)lights[l][0], (unsigned)lights[l][1], sd ? "two" : "one", (unsigned)in[i],
                             (unsigned)ref[i], (unsigned)out[i]);
            for (mat = 0; mat < 256u; ++mat) {
                const uint32_t row = mat & (ROWS - 1u);
                const uint32_t want = row < NM ? vsh_material_shade_level(&mats[row], 0u) : 0u;
                if (out[65535u + mat] != want)
                    fail_msg("zero gradient, material %u, light (%u, %u): 0x%08x, ambient only is 0x%08x",
                             (unsigned)mat, (unsigned)lights[l][0], (unsigned)lights[l][1],
                             (unsigned)out[65535u + mat], (unsigned)want);
            }
        }
    free(in);
    free(ref);
    free(out);
    free(levels);
    free(lut);
    free(mt);
    free(tables);
}

/* Gradients at and beside +z, encoded and shaded with a light at +z: lit (not
 * ambient), and the same bits through the level table as the reference. */
static void test_near_pole_gradients_are_lit(void **state)
{
    /* each in the phi-0 cap at azimuth within half a theta code of 0 */
    static const int32_t grads[][3] = {{0, 0, 1},   {0, 0, 1 << 25},        {1, 0, 1 << 25},       {3, 0, 1000},
                                       {400, -1, 100000}, {1000, 10, 1 << 25}, {1000, -10, 1 << 25}};
    const size_t n = sizeof grads / sizeof grads[0];
    size_t tb, mb, i;
    vsh_q14 *tables = fx_tables(VSH_LAYOUT_QUARTER, &tb);
    uint32_t *mt = fx_material_table(mats, NM, &mb);
    vsh_q14 *lut = tu_alloc(VSH_LUT_BYTES);
    uint16_t *levels = tu_alloc(VSH_LUT_LEVELS_BYTES);
    uint32_t in[8], ref[8], out[8];
    vsh_shader sh;
    (void)state;
    for (i = 0; i < n; ++i) {
        uint32_t m, p, t;
        assert_int_equal(vsh_encode_gradient(grads[i], 0u, &m, &p, &t), VSH_OK);
        assert_int_equal(p, 0u);
        assert_int_equal(t, VSH_OPT_ZERO_CODE ? (grads[i][1] >= 0 ? 1u : 255u) : 0u);
        in[i] = vsh_voxel_pack(1u, m, p, t); /* Ka 0, Kd 1: ambient is black */
    }
    fx_shader(&sh, VSH_KERNEL_LUT, VSH_LAYOUT_QUARTER, tables, tb, lut, mt, mb, NM, VSH_ONE_SIDED);
    assert_int_equal(vsh_shader_attach_lut_levels(&sh, levels, VSH_LUT_LEVELS_BYTES), VSH_OK);
    assert_int_equal(vsh_shader_set_light(&sh, fx_light(0, 0)), VSH_OK);
    vsh_kernel_lut_ref(&sh, in, ref, n);
    vsh_kernel_lut(&sh, in, out, n);
    for (i = 0; i < n; ++i) {
        assert_int_equal(out[i], ref[i]);
        /* N.L near 1: the top levels of material 1, far from its ambient black */
        assert_true(vsh_rgba_r(out[i]) >= 228u);
        assert_true(out[i] != vsh_material_shade_level(&mats[1], 0u));
    }
    free(levels);
    free(lut);
    free(mt);
    free(tables);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_encoder_reserves_code_zero),
        cmocka_unit_test(test_level_table_zero_entry),
        cmocka_unit_test(test_near_pole_gradients_are_lit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
