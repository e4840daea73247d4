/* test_material.c - materials and the material table (paper eq. 3) against exact double arithmetic. */
#include "support/fixture.h"
#include "support/testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/oracle.h"
#include "volshade.h"

#define NLB VSH_OPT_NL_BITS
/* The row stride the option documents, written out here rather than taken
 * from the header's VSH_MATERIAL_ROW_WORDS, so a wrong macro fails. */
#define STRIDE (VSH_OPT_MATERIAL_STRIDE_POW2 ? 2u << NLB : (1u << NLB) + 1u)

static const vsh_material fixed_materials[] = {
    {0, 32768, 255, 128, 1, 10},       /* Ka = 0, Kd = 1 */
    {32768, 0, 255, 7, 0, 200},        /* Ka = 1, Kd = 0 */
    {0, 0, 255, 255, 255, 77},         /* black whatever the light */
    {16384, 16384, 255, 255, 255, 255}, /* Ka + Kd = 1 exactly */
    {20000, 20000, 255, 37, 200, 1},   /* Ka + Kd > 1: clamps */
    {32768, 32768, 90, 180, 255, 0},   /* both at the maximum */
    {12345, 6789, 17, 250, 99, 128},
    {1, 1, 255, 255, 255, 255},        /* smallest non-zero coefficients */
    {32767, 1, 1, 2, 3, 4},
};
#define N_FIXED (sizeof fixed_materials / sizeof fixed_materials[0])

static void random_material(tu_rng *r, vsh_material *m)
{
    m->ka = (vsh_uq15)tu_below(r, 32769);
    m->kd = (vsh_uq15)tu_below(r, 32769);
    m->r = (uint8_t)tu_below(r, 256);
    m->g = (uint8_t)tu_below(r, 256);
    m->b = (uint8_t)tu_below(r, 256);
    m->a = (uint8_t)tu_below(r, 256);
}

static uint32_t expected_word(const vsh_material *m, uint32_t level)
{
    return vsh_rgba_pack(or_channel_level(m->ka, m->kd, level, NLB, m->r), or_channel_level(m->ka, m->kd, level, NLB, m->g),
                         or_channel_level(m->ka, m->kd, level, NLB, m->b), m->a);
}

/* Exact integer arithmetic: equality with the double formula at every level. */
static void test_shade_level_exact(void **state)
{
    (void)state;
    assert_int_equal(VSH_NL_LEVELS, (1u << NLB) + 1u);
    tu_tally t;
    tu_tally_init(&t, "shade_level == round(min(1, Ka + Kd level/2^bits) colour)");
    tu_rng r;
    tu_seed(&r, 0x6D6174u);
    for (unsigned i = 0; i < N_FIXED + 2000u; i++) {
        vsh_material m;
        if (i < N_FIXED) m = fixed_materials[i];
        else random_material(&r, &m);
        for (uint32_t level = 0; level < VSH_NL_LEVELS; level++) {
            uint32_t got = vsh_material_shade_level(&m, level);
            uint32_t want = expected_word(&m, level);
            TU_CHECK(&t, got == want, "ka=%u kd=%u rgba=(%u,%u,%u,%u) level %u: got 0x%08x want 0x%08x", m.ka, m.kd,
                     m.r, m.g, m.b, m.a, level, got, want);
        }
    }
    tu_tally_done(&t);
    /* the named edge cases, spelled out */
    assert_int_equal(vsh_material_shade_level(&fixed_materials[3], VSH_NL_LEVELS - 1u), 0xFFFFFFFFu);
    assert_int_equal(vsh_material_shade_level(&fixed_materials[3], 0), vsh_rgba_pack(128, 128, 128, 255));
    assert_int_equal(vsh_material_shade_level(&fixed_materials[0], 0), vsh_rgba_pack(0, 0, 0, 10));
    assert_int_equal(vsh_material_shade_level(&fixed_materials[0], VSH_NL_LEVELS - 1u), vsh_rgba_pack(255, 128, 1, 10));
    assert_int_equal(vsh_material_shade_level(&fixed_materials[2], VSH_NL_LEVELS - 1u), vsh_rgba_pack(0, 0, 0, 77));
    for (uint32_t level = 0; level < VSH_NL_LEVELS; level++) {
        assert_int_equal(vsh_material_shade_level(&fixed_materials[1], level), vsh_rgba_pack(255, 7, 0, 200));
        assert_int_equal(vsh_material_shade_level(&fixed_materials[5], level), vsh_rgba_pack(90, 180, 255, 0));
    }
}

static uint32_t next_pow2(uint32_t n)
{
    uint32_t p = 1;
    while (p < n) p <<= 1;
    return p;
}

/* Rows are the next power of two; rows past the last material are 0; the
 * build writes nothing past its size. */
static void test_table_rows_and_padding(void **state)
{
    (void)state;
    {
        static const uint32_t bad[] = {0, 257, 100000, UINT32_MAX};
        uint32_t rows;
        for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
            rows = 0xC0DEu;
            assert_int_equal(vsh_material_table_rows(bad[i], &rows), VSH_ERR_RANGE);
            assert_int_equal(rows, 0xC0DEu); /* nothing written */
        }
        assert_int_equal(vsh_material_table_rows(1, NULL), VSH_ERR_NULL);
    }
    FX_SIZE_FAILS(VSH_ERR_RANGE, vsh_material_table_size, 0);
    FX_SIZE_FAILS(VSH_ERR_RANGE, vsh_material_table_size, 257);
    tu_rng r;
    tu_seed(&r, 0x726F7773u);
    static vsh_material mats[256];
    for (unsigned i = 0; i < 256; i++) {
        if (i < N_FIXED) mats[i] = fixed_materials[i];
        else random_material(&r, &mats[i]);
    }
    tu_tally t;
    tu_tally_init(&t, "material table: rows, entries, padding, guard");
    for (uint32_t n = 1; n <= 256u; n++) {
        uint32_t rows = 0;
        const vsh_status rs = vsh_material_table_rows(n, &rows);
        TU_CHECK(&t, rs == VSH_OK && rows == next_pow2(n), "rows(%u) = %u (status %d)", n, rows, (int)rs);
        size_t sz = fx_material_table_size(n);
        TU_CHECK(&t, sz == (size_t)next_pow2(n) * STRIDE * 4u, "size(%u) = %zu", n, sz);
        if (n > 12 && n % 17 != 0 && n != 128 && n != 129 && n != 255 && n != 256) continue;
        size_t words = sz / 4u;
        uint32_t *tab = tu_alloc(sz + 64u);
        for (size_t j = 0; j < words + 16u; j++) tab[j] = 0xDEADBEEFu;
        assert_int_equal(vsh_material_table_build(mats, n, tab, sz), VSH_OK);
        for (uint32_t row = 0; row < rows; row++) {
            for (uint32_t level = 0; level < STRIDE; level++) { /* past the top level: the padding, 0 */
                uint32_t got = tab[row * STRIDE + level];
                uint32_t want = row < n && level < VSH_NL_LEVELS ? expected_word(&mats[row], level) : 0u;
                TU_CHECK(&t, got == want, "n=%u row %u level %u: 0x%08x want 0x%08x", n, row, level, got, want);
            }
        }
        for (size_t j = words; j < words + 16u; j++) TU_CHECK(&t, tab[j] == 0xDEADBEEFu, "n=%u guard %zu", n, j);
        free(tab);
    }
    tu_tally_done(&t);
}

/* Every table kernel, tuned and reference, LUT with and without its level
 * table: a voxel of material m at code c shades to material m's word at the
 * level of the shader's own N.L of c, vsh_material_shade_level computed
 * independently of the table - so a row offset other than m * STRIDE fails. */
static void test_kernels_read_row_at_stride(void **state)
{
    (void)state;
    typedef void (*kfn)(const vsh_shader *, const uint32_t *, uint32_t *, size_t);
    static const struct { vsh_kernel kernel; vsh_layout layout; kfn tuned, ref; int levels; } ks[] = {
        {VSH_KERNEL_PAPER768, VSH_LAYOUT_PAPER768, vsh_kernel_paper768, vsh_kernel_paper768_ref, 0},
        {VSH_KERNEL_PAPER128, VSH_LAYOUT_PAPER128, vsh_kernel_paper128, vsh_kernel_paper128_ref, 0},
        {VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, vsh_kernel_quarter, vsh_kernel_quarter_ref, 0},
        {VSH_KERNEL_LUT, VSH_LAYOUT_QUARTER, vsh_kernel_lut, vsh_kernel_lut_ref, 0},
        {VSH_KERNEL_LUT, VSH_LAYOUT_QUARTER, vsh_kernel_lut, vsh_kernel_lut_ref, 1},
    };
    enum { NV = 2048 };
    const uint32_t nm = 6u, rows = 8u;
    size_t mb;
    uint32_t *mt = fx_material_table(fixed_materials, nm, &mb);
    vsh_q14 *lut = tu_alloc(VSH_LUT_BYTES);
    uint16_t *levels = tu_alloc(VSH_LUT_LEVELS_BYTES);
    uint32_t *in = tu_alloc(NV * 4u), *out = tu_alloc(NV * 4u);
    tu_tally t;
    tu_tally_init(&t, "kernels read material m's row at m * stride");
    assert_int_equal(mb, (size_t)rows * STRIDE * 4u);
    assert_int_equal(VSH_MATERIAL_ROW_WORDS, STRIDE);
    for (uint32_t i = 0; i < NV; ++i) /* every material byte, codes spread over the sphere, never code 0 */
        in[i] = (i & 255u) << 24 | (1u + i % 200u) << 16 | (((i * 40503u) & 0xFFFFu) | 1u);
    for (size_t k = 0; k < sizeof ks / sizeof ks[0]; ++k) {
        size_t tb;
        vsh_q14 *tables = fx_tables(ks[k].layout, &tb);
        for (int sd = 0; sd < 2; ++sd) {
            vsh_shader sh;
            fx_shader(&sh, ks[k].kernel, ks[k].layout, tables, tb, ks[k].kernel == VSH_KERNEL_LUT ? lut : NULL, mt, mb, nm,
                      sd ? VSH_TWO_SIDED : VSH_ONE_SIDED);
            if (ks[k].levels)
                assert_int_equal(vsh_shader_attach_lut_levels(&sh, levels, VSH_LUT_LEVELS_BYTES), VSH_OK);
            assert_int_equal(vsh_shader_set_light(&sh, fx_light(60, 200)), VSH_OK);
            for (int which = 0; which < 2; ++which) {
                (which ? ks[k].ref : ks[k].tuned)(&sh, in, out, NV);
                for (uint32_t i = 0; i < NV; ++i) {
                    int32_t nl = vsh_shader_code_nl(&sh, in[i] & 0xFFFFu);
                    uint32_t row = (in[i] >> 24) & (rows - 1u), level, want;
                    nl = sd ? (nl < 0 ? -nl : nl) : (nl < 0 ? 0 : nl);
                    level = ((uint32_t)nl + (1u << (13 - NLB))) >> (14 - NLB);
                    want = row < nm ? vsh_material_shade_level(&fixed_materials[row], level) : 0u;
                    TU_CHECK(&t, out[i] == want, "kernel %zu%s %s-sided voxel 0x%08x: 0x%08x want 0x%08x", k,
                             which ? " ref" : "", sd ? "two" : "one", in[i], out[i], want);
                }
            }
        }
        free(tables);
    }
    free(in);
    free(out);
    free(levels);
    free(lut);
    free(mt);
    tu_tally_done(&t);
}

static void test_table_errors(void **state)
{
    (void)state;
    vsh_material m[3] = {fixed_materials[0], fixed_materials[1], fixed_materials[2]};
    size_t sz = fx_material_table_size(3);
    uint32_t *tab = tu_alloc(sz + 16u);
    assert_int_equal(vsh_material_table_build(m, 3, tab, sz), VSH_OK);
    assert_int_equal(vsh_material_table_build(NULL, 3, tab, sz), VSH_ERR_NULL);
    assert_int_equal(vsh_material_table_build(m, 3, NULL, sz), VSH_ERR_NULL);
    assert_int_equal(vsh_material_table_build(m, 0, tab, sz), VSH_ERR_RANGE);
    assert_int_equal(vsh_material_table_build(m, 257, tab, sz), VSH_ERR_RANGE);
    assert_int_equal(vsh_material_table_build(m, 3, tab, sz - 1u), VSH_ERR_SIZE);
    assert_int_equal(vsh_material_table_build(m, 3, tab, sz - 4u), VSH_ERR_SIZE);
    assert_int_equal(vsh_material_table_build(m, 3, tab, 0), VSH_ERR_SIZE);
    assert_int_equal(vsh_material_table_build(m, 3, (uint32_t *)tu_offset(tab, 2), sz + 8u), VSH_ERR_ALIGN);
    assert_int_equal(vsh_material_table_build(m, 3, (uint32_t *)tu_offset(tab, 1), sz + 8u), VSH_ERR_ALIGN);
    m[1].ka = 32769;
    assert_int_equal(vsh_material_table_build(m, 3, tab, sz), VSH_ERR_RANGE);
    m[1].ka = 32768;
    m[2].kd = 65535;
    assert_int_equal(vsh_material_table_build(m, 3, tab, sz), VSH_ERR_RANGE);
    m[2].kd = 32768;
    assert_int_equal(vsh_material_table_build(m, 3, tab, sz), VSH_OK);
    /* a bad coefficient beyond n is not read */
    m[2].ka = 40000;
    assert_int_equal(vsh_material_table_build(m, 2, tab, sz), VSH_OK);
    free(tab);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_shade_level_exact),
        cmocka_unit_test(test_table_rows_and_padding),
        cmocka_unit_test(test_kernels_read_row_at_stride),
        cmocka_unit_test(test_table_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
