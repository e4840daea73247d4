/* test_errors.c - every public entry point's argument checks: the documented negative status, and status names. */
#include "support/testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "volshade.h"
#include "volshade/host.h"
#include "vsh_instrument/mulcount.h"
#include "volshade/rom.h"

static void test_status_names(void **state)
{
    (void)state;
    static const struct {
        vsh_status s;
        const char *name;
    } all[] = {
        {VSH_OK, "VSH_OK"},
        {VSH_ERR_NULL, "VSH_ERR_NULL"},
        {VSH_ERR_RANGE, "VSH_ERR_RANGE"},
        {VSH_ERR_SIZE, "VSH_ERR_SIZE"},
        {VSH_ERR_ALIGN, "VSH_ERR_ALIGN"},
        {VSH_ERR_LAYOUT, "VSH_ERR_LAYOUT"},
        {VSH_ERR_OVERFLOW, "VSH_ERR_OVERFLOW"},
        {VSH_ERR_ZERO, "VSH_ERR_ZERO"},
    };
    for (unsigned i = 0; i < sizeof all / sizeof all[0]; i++) {
        const char *n = vsh_status_name(all[i].s);
        assert_non_null(n);
        assert_string_equal(n, all[i].name);
        if (all[i].s != VSH_OK) assert_true(all[i].s < 0);
    }
    /* an unknown value: not documented, reported only */
    const char *u = vsh_status_name((vsh_status)-99);
    printf("  vsh_status_name(-99) = %s\n", u ? u : "(null)");
}

static void test_tables_and_light_errors(void **state)
{
    (void)state;
    vsh_q14 *buf = tu_alloc(VSH_PAPER768_BYTES + 8u);
    assert_int_equal(vsh_tables_build(VSH_LAYOUT_QUARTER, NULL, VSH_QUARTER_BYTES), VSH_ERR_NULL);
    assert_int_equal(vsh_tables_build((vsh_layout)9, buf, VSH_PAPER768_BYTES), VSH_ERR_LAYOUT);
    assert_int_equal(vsh_tables_build(VSH_LAYOUT_QUARTER, buf, VSH_QUARTER_BYTES - 1u), VSH_ERR_SIZE);
    assert_int_equal(vsh_tables_build(VSH_LAYOUT_QUARTER, (vsh_q14 *)tu_offset(buf, 1), VSH_QUARTER_BYTES), VSH_ERR_ALIGN);
    FX_SIZE_FAILS(VSH_ERR_LAYOUT, vsh_tables_size, (vsh_layout)9);
    assert_null(vsh_layout_name((vsh_layout)9));
    assert_null(vsh_rom_tables((vsh_layout)9));
    free(buf);
    vsh_light l;
    int16_t v[3];
    assert_int_equal(vsh_light_from_codes(0, 0, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_light_from_codes(256, 0, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_from_codes(0, 256, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_from_vector(0, 0, 1, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_light_from_vector(0, 0, 0, &l), VSH_ERR_ZERO);
    assert_int_equal(vsh_light_from_vector((1 << 24) + 1, 0, 0, &l), VSH_ERR_RANGE);
    assert_int_equal(vsh_light_vector_q14(NULL, v), VSH_ERR_NULL);
    assert_int_equal(vsh_light_vector_q14(&l, NULL), VSH_ERR_NULL);
}

static void test_material_errors(void **state)
{
    (void)state;
    vsh_material m[2] = {{1, 2, 3, 4, 5, 6}, {7, 8, 9, 10, 11, 12}};
    size_t sz = fx_material_table_size(2);
    uint32_t *t = tu_alloc(sz + 8u);
    assert_int_equal(vsh_material_table_build(NULL, 2, t, sz), VSH_ERR_NULL);
    assert_int_equal(vsh_material_table_build(m, 2, NULL, sz), VSH_ERR_NULL);
    assert_int_equal(vsh_material_table_build(m, 0, t, sz), VSH_ERR_RANGE);
    assert_int_equal(vsh_material_table_build(m, 257, t, sz), VSH_ERR_RANGE);
    m[0].kd = 32769;
    assert_int_equal(vsh_material_table_build(m, 2, t, sz), VSH_ERR_RANGE);
    m[0].kd = 2;
    assert_int_equal(vsh_material_table_build(m, 2, t, sz - 1u), VSH_ERR_SIZE);
    assert_int_equal(vsh_material_table_build(m, 2, (uint32_t *)tu_offset(t, 2), sz + 4u), VSH_ERR_ALIGN);
    {
        uint32_t rows = 0xA5A5u;
        assert_int_equal(vsh_material_table_rows(0, &rows), VSH_ERR_RANGE);
        assert_int_equal(rows, 0xA5A5u);
    }
    FX_SIZE_FAILS(VSH_ERR_RANGE, vsh_material_table_size, 300);
    free(t);
}

static void test_normalize_errors(void **state)
{
    (void)state;
    static uint16_t data[4 * 3 * 2];
    static uint8_t map[256];
    uint32_t out[64];
    vsh_volume v = {data, VSH_SCALAR_U16, 4, 3, 2};
    vsh_normalize_params p = {map, 8, {256, 512, 768}, 4};
    size_t c;
    int32_t g[3] = {1, 2, 3};
    uint32_t a, b, d;
    uint16_t w[3] = {256, 256, 256};
    assert_int_equal(fx_classify_map_length(VSH_SCALAR_U16, 8), 256);
    FX_SIZE_FAILS(VSH_ERR_RANGE, vsh_classify_map_length, VSH_SCALAR_U16, 17);
    FX_SIZE_FAILS(VSH_ERR_RANGE, vsh_classify_map_length, (vsh_scalar)7, 0);
    /* vsh_volume_voxels */
    assert_int_equal(vsh_volume_voxels(NULL, &c), VSH_ERR_NULL);
    assert_int_equal(vsh_volume_voxels(&v, NULL), VSH_ERR_NULL);
    v.ny = 0;
    assert_int_equal(vsh_volume_voxels(&v, &c), VSH_ERR_RANGE);
    v.ny = 3;
    /* vsh_gradient: arguments not documented beyond the type: any negative status */
    assert_true(vsh_gradient(NULL, w, 0, 0, 0, g) < 0);
    assert_true(vsh_gradient(&v, NULL, 0, 0, 0, g) < 0);
    assert_true(vsh_gradient(&v, w, 0, 0, 0, NULL) < 0);
    assert_true(vsh_gradient(&v, w, 4, 0, 0, g) < 0);
    assert_true(vsh_gradient(&v, w, 0, 0, 2, g) < 0);
    w[1] = 0;
    assert_true(vsh_gradient(&v, w, 0, 0, 0, g) < 0);
    w[1] = VSH_WEIGHT_MAX + 1u;
    assert_true(vsh_gradient(&v, w, 0, 0, 0, g) < 0);
    w[1] = VSH_WEIGHT_MAX;
    assert_int_equal(vsh_gradient(&v, w, 3, 2, 1, g), VSH_OK);
    /* encoders */
    assert_int_equal(vsh_encode_gradient(NULL, 0, &a, &b, &d), VSH_ERR_NULL);
    assert_int_equal(vsh_encode_gradient(g, 25, &a, &b, &d), VSH_ERR_RANGE);
    g[1] = -(1 << 25) - 1;
    assert_int_equal(vsh_encode_gradient(g, 0, &a, &b, &d), VSH_ERR_RANGE);
    assert_true(vsh_encode_gradient_float(g, 0, &a, &b, &d) < 0);
    g[1] = 2;
    assert_true(vsh_encode_gradient_float(g, 0, NULL, &b, &d) < 0);
    assert_true(vsh_encode_gradient_float(g, 25, &a, &b, &d) < 0);
    /* vsh_normalize / _slab */
    const size_t n = 24;
    assert_int_equal(vsh_normalize(&v, &p, out, n), VSH_OK);
    assert_int_equal(vsh_normalize(NULL, &p, out, n), VSH_ERR_NULL);
    assert_int_equal(vsh_normalize(&v, NULL, out, n), VSH_ERR_NULL);
    assert_int_equal(vsh_normalize(&v, &p, NULL, n), VSH_ERR_NULL);
    v.data = NULL;
    assert_int_equal(vsh_normalize(&v, &p, out, n), VSH_ERR_NULL);
    v.data = data;
    p.classify = NULL;
    assert_int_equal(vsh_normalize(&v, &p, out, n), VSH_ERR_NULL);
    p.classify = map;
    assert_int_equal(vsh_normalize(&v, &p, out, n - 1u), VSH_ERR_SIZE);
    p.classify_shift = 17;
    assert_int_equal(vsh_normalize(&v, &p, out, n), VSH_ERR_RANGE);
    p.classify_shift = 8;
    p.weight_q8[2] = 0;
    assert_int_equal(vsh_normalize(&v, &p, out, n), VSH_ERR_RANGE);
    p.weight_q8[2] = VSH_WEIGHT_MAX + 1u;
    assert_int_equal(vsh_normalize(&v, &p, out, n), VSH_ERR_RANGE);
    p.weight_q8[2] = 3u * VSH_WEIGHT_ONE;
    p.mag_shift = 25;
    assert_int_equal(vsh_normalize(&v, &p, out, n), VSH_ERR_RANGE);
    p.mag_shift = 4;
    v.type = (vsh_scalar)0;
    assert_int_equal(vsh_normalize(&v, &p, out, n), VSH_ERR_RANGE);
    v.type = VSH_SCALAR_U16;
    v.nx = 0;
    assert_int_equal(vsh_normalize(&v, &p, out, n), VSH_ERR_RANGE);
    v.nx = 4;
    assert_int_equal(vsh_normalize_slab(&v, &p, 1, 2, out, 12), VSH_OK);
    assert_int_equal(vsh_normalize_slab(&v, &p, 1, 2, out, 11), VSH_ERR_SIZE);
    assert_int_equal(vsh_normalize_slab(&v, &p, 2, 1, out, n), VSH_ERR_RANGE);
    assert_int_equal(vsh_normalize_slab(&v, &p, 0, 3, out, 36), VSH_ERR_RANGE);
    assert_int_equal(vsh_normalize_slab(NULL, &p, 0, 1, out, n), VSH_ERR_NULL);
    assert_int_equal(vsh_normalize_slab(&v, &p, 0, 1, NULL, n), VSH_ERR_NULL);
    v.nx = v.ny = v.nz = 0xFFFFFFFFu;
    assert_int_equal(vsh_normalize(&v, &p, out, n), VSH_ERR_OVERFLOW);
    v.nx = 4;
    v.ny = 3;
    v.nz = 2;
    /* host float paths: undocumented codes, any negative */
    vsh_float_voxel fv[24];
    vsh_trad_voxel tv[24];
    assert_true(vsh_normalize_float(NULL, &p, out, n) < 0);
    assert_true(vsh_normalize_float(&v, &p, out, n - 1u) < 0);
    assert_true(vsh_trad_voxels_float(&v, NULL, fv, n) < 0);
    assert_true(vsh_trad_voxels_float(&v, &p, NULL, n) < 0);
    assert_true(vsh_trad_voxels_float(&v, &p, fv, n - 1u) < 0);
    assert_true(vsh_trad_voxels_q15(NULL, &p, tv, n) < 0);
    assert_true(vsh_trad_voxels_q15(&v, &p, tv, n - 1u) < 0);
    assert_int_equal(vsh_trad_voxels_q15(&v, &p, tv, n), VSH_OK);
}

static void config(vsh_shader_config *c, vsh_kernel k, vsh_layout l, const vsh_q14 *t, vsh_q14 *lut,
                   const uint32_t *mt, size_t mb)
{
    c->kernel = k;
    c->layout = l;
    c->tables = t;
    c->table_bytes = fx_tables_size(l);
    c->lut = lut;
    c->lut_bytes = lut ? VSH_LUT_BYTES : 0;
    c->materials = mt;
    c->material_bytes = mb;
    c->n_materials = 3;
    c->sides = VSH_ONE_SIDED;
}

static void test_shader_errors(void **state)
{
    (void)state;
    vsh_material m[3] = {{1, 2, 3, 4, 5, 6}, {7, 8, 9, 10, 11, 12}, {0, 32768, 255, 255, 255, 255}};
    size_t mb;
    uint32_t *mt = fx_material_table(m, 3, &mb);
    uint32_t *mt_raw = tu_alloc(mb + 8u);
    memcpy(mt_raw, mt, mb);
    vsh_q14 *t768 = fx_tables(VSH_LAYOUT_PAPER768, NULL);
    vsh_q14 *tq = fx_tables(VSH_LAYOUT_QUARTER, NULL);
    vsh_q14 *tq_raw = tu_alloc(VSH_QUARTER_BYTES + 8u);
    memcpy(tq_raw, tq, VSH_QUARTER_BYTES);
    vsh_q14 *lut = tu_alloc(VSH_LUT_BYTES + 8u);
    vsh_shader sh;
    vsh_shader_config c;

    config(&c, VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, tq, NULL, mt, mb);
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_OK);
    assert_int_equal(vsh_shader_code_nl(&sh, 0x1234u), 0); /* light not set */
    uint32_t vox[4] = {vsh_voxel_pack(0, 1, 2, 3), 0, 0, 0}, out[4];
    vsh_q14 nl[4];
    assert_int_equal(vsh_shade(&sh, vox, out, 4), VSH_ERR_NULL);    /* light not set */
    assert_int_equal(vsh_shade_nl(&sh, vox, nl, 4), VSH_ERR_NULL);  /* light not set */
    assert_int_equal(vsh_shader_init(NULL, &c), VSH_ERR_NULL);
    assert_int_equal(vsh_shader_init(&sh, NULL), VSH_ERR_NULL);
    c.tables = NULL;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_NULL);
    c.tables = tq;
    c.materials = NULL;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_NULL);
    c.materials = mt;
    c.kernel = (vsh_kernel)0;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_RANGE);
    c.kernel = (vsh_kernel)5;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_RANGE);
    c.kernel = VSH_KERNEL_QUARTER;
    c.sides = (vsh_sides)2;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_RANGE);
    c.sides = VSH_TWO_SIDED;
    c.n_materials = 0;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_RANGE);
    c.n_materials = 257;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_RANGE);
    c.n_materials = 5; /* needs 8 rows; the buffer has 4 */
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_SIZE);
    c.n_materials = 3;
    c.material_bytes = mb - 4u;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_SIZE);
    c.material_bytes = mb;
    c.table_bytes = VSH_QUARTER_BYTES - 2u;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_SIZE);
    c.table_bytes = VSH_QUARTER_BYTES;
    c.tables = (const vsh_q14 *)tu_offset(tq_raw, 1);
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_ALIGN);
    c.tables = tq;
    c.materials = (const uint32_t *)tu_offset(mt_raw, 2);
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_ALIGN);
    c.materials = mt;
    c.layout = VSH_LAYOUT_PAPER768; /* quarter kernel, paper768 tables */
    c.tables = t768;
    c.table_bytes = VSH_PAPER768_BYTES;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_LAYOUT);
    c.kernel = VSH_KERNEL_PAPER128;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_LAYOUT);
    c.kernel = VSH_KERNEL_PAPER768;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_OK);

    /* LUT kernel: any layout, a LUT buffer */
    config(&c, VSH_KERNEL_LUT, VSH_LAYOUT_QUARTER, tq, lut, mt, mb);
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_OK);
    c.lut = NULL;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_NULL);
    c.lut = lut;
    c.lut_bytes = VSH_LUT_BYTES - 2u;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_SIZE);
    c.lut_bytes = VSH_LUT_BYTES;
    c.lut = (vsh_q14 *)tu_offset(lut, 1);
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_ALIGN);
    c.lut = lut;
    c.layout = (vsh_layout)0;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_LAYOUT);
    c.layout = (vsh_layout)4;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_ERR_LAYOUT);
    c.layout = VSH_LAYOUT_QUARTER;
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_OK);

    vsh_light l = fx_light(10, 20);
    assert_int_equal(vsh_shader_set_light(NULL, l), VSH_ERR_NULL);
    assert_int_equal(vsh_shader_set_light(&sh, l), VSH_OK);
    assert_int_equal(vsh_shade(NULL, vox, out, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade(&sh, NULL, out, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade(&sh, vox, NULL, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade(&sh, vox, out, 4), VSH_OK);
    {
        /* A shader tampered with after init (issue 21): RANGE, and nothing written. */
        vsh_shader bad = sh;
        uint32_t untouched[4] = {7, 7, 7, 7};
        bad.kernel = (vsh_kernel)77;
        assert_int_equal(vsh_shade(&bad, vox, untouched, 4), VSH_ERR_RANGE);
        bad = sh;
        bad.material_mask = 0x12345u;
        assert_int_equal(vsh_shade(&bad, vox, untouched, 4), VSH_ERR_RANGE);
        bad = sh;
        bad.material_mask = 0xFFFFu; /* 2^16 - 1: beyond the largest material table */
        assert_int_equal(vsh_shade(&bad, vox, untouched, 4), VSH_ERR_RANGE);
        bad = sh;
        bad.layout = (vsh_layout)99; /* no kernel's layout */
        assert_int_equal(vsh_shade(&bad, vox, untouched, 4), VSH_ERR_RANGE);
        bad = sh;
        bad.sides = (vsh_sides)9;
        assert_int_equal(vsh_shade(&bad, vox, untouched, 4), VSH_ERR_RANGE);
        for (int i = 0; i < 4; ++i)
            assert_int_equal(untouched[i], 7);
    }
    assert_int_equal(vsh_shade_nl(NULL, vox, nl, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade_nl(&sh, NULL, nl, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade_nl(&sh, vox, NULL, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade_nl(&sh, vox, nl, 4), VSH_OK);
    free(mt);
    free(mt_raw);
    free(t768);
    free(tq);
    free(tq_raw);
    free(lut);
}

static void test_trad_errors(void **state)
{
    (void)state;
    vsh_material m[3] = {{1, 2, 3, 4, 5, 6}, {7, 8, 9, 10, 11, 12}, {0, 32768, 255, 255, 255, 255}};
    vsh_light l = fx_light(40, 50);
    /* fixed */
    FX_SIZE_FAILS(VSH_ERR_RANGE, vsh_trad_materials_size, 0);
    FX_SIZE_FAILS(VSH_ERR_RANGE, vsh_trad_materials_size, 257);
    size_t tb = fx_trad_materials_size(3);
    assert_true(tb >= 4u * sizeof(vsh_trad_material));
    vsh_trad_material *tm = tu_alloc(tb + 8u);
    assert_true(vsh_trad_materials_build(NULL, 3, tm, tb) < 0);
    assert_true(vsh_trad_materials_build(m, 3, NULL, tb) < 0);
    assert_true(vsh_trad_materials_build(m, 0, tm, tb) < 0);
    assert_true(vsh_trad_materials_build(m, 3, tm, tb - 1u) < 0);
    m[2].ka = 40000;
    assert_true(vsh_trad_materials_build(m, 3, tm, tb) < 0);
    m[2].ka = 0;
    assert_int_equal(vsh_trad_materials_build(m, 3, tm, tb), VSH_OK);
    vsh_trad_shader ts;
    assert_int_equal(vsh_trad_shader_init(NULL, &l, VSH_ONE_SIDED, tm, tb, 3), VSH_ERR_NULL);
    assert_int_equal(vsh_trad_shader_init(&ts, NULL, VSH_ONE_SIDED, tm, tb, 3), VSH_ERR_NULL);
    assert_int_equal(vsh_trad_shader_init(&ts, &l, VSH_ONE_SIDED, NULL, tb, 3), VSH_ERR_NULL);
    assert_int_equal(vsh_trad_shader_init(&ts, &l, (vsh_sides)2, tm, tb, 3), VSH_ERR_RANGE);
    assert_int_equal(vsh_trad_shader_init(&ts, &l, VSH_ONE_SIDED, tm, tb, 0), VSH_ERR_RANGE);
    assert_int_equal(vsh_trad_shader_init(&ts, &l, VSH_ONE_SIDED, tm, tb, 257), VSH_ERR_RANGE);
    assert_int_equal(vsh_trad_shader_init(&ts, &l, VSH_ONE_SIDED, tm, tb - 1u, 3), VSH_ERR_SIZE);
    assert_int_equal(vsh_trad_shader_init(&ts, &l, VSH_ONE_SIDED, tm, tb, 5), VSH_ERR_SIZE);
    assert_int_equal(vsh_trad_shader_init(&ts, &l, VSH_ONE_SIDED, (const vsh_trad_material *)tu_offset(tm, 2), tb, 3),
                     VSH_ERR_ALIGN);
    assert_int_equal(vsh_trad_shader_init(&ts, &l, VSH_TWO_SIDED, tm, tb, 3), VSH_OK);
    vsh_trad_voxel tv[2] = {{{1000, 2000, 3000}, 1, 1}, {{0, 0, 0}, 2, 0}};
    uint32_t out[2];
    vsh_q14 nl[2];
    assert_true(vsh_shade_trad_fixed(NULL, tv, out, 2) < 0);
    assert_true(vsh_shade_trad_fixed(&ts, NULL, out, 2) < 0);
    assert_true(vsh_shade_trad_fixed(&ts, tv, NULL, 2) < 0);
    assert_true(vsh_shade_nl_trad_fixed(NULL, tv, nl, 2) < 0);
    assert_true(vsh_shade_nl_trad_fixed(&ts, tv, NULL, 2) < 0);
    assert_true(vsh_shade_trad_fixed_counted(NULL, tv, out, 2) < 0);
    assert_true(vsh_shade_trad_fixed_counted(&ts, tv, NULL, 2) < 0);
    assert_int_equal(vsh_shade_trad_fixed(&ts, tv, out, 2), VSH_OK);
    /* float */
    size_t fb = fx_trad_float_materials_size(3);
    assert_true(fb >= 4u * sizeof(vsh_trad_float_material));
    vsh_trad_float_material *fm = tu_alloc(fb + 8u);
    assert_true(vsh_trad_float_materials_build(NULL, 3, fm, fb) < 0);
    assert_true(vsh_trad_float_materials_build(m, 3, NULL, fb) < 0);
    assert_true(vsh_trad_float_materials_build(m, 0, fm, fb) < 0);
    assert_true(vsh_trad_float_materials_build(m, 3, fm, fb - 1u) < 0);
    assert_int_equal(vsh_trad_float_materials_build(m, 3, fm, fb), VSH_OK);
    vsh_trad_float_shader fs;
    assert_true(vsh_trad_float_shader_init(NULL, &l, VSH_ONE_SIDED, fm, fb, 3) < 0);
    assert_true(vsh_trad_float_shader_init(&fs, NULL, VSH_ONE_SIDED, fm, fb, 3) < 0);
    assert_true(vsh_trad_float_shader_init(&fs, &l, VSH_ONE_SIDED, NULL, fb, 3) < 0);
    assert_true(vsh_trad_float_shader_init(&fs, &l, (vsh_sides)2, fm, fb, 3) < 0);
    assert_true(vsh_trad_float_shader_init(&fs, &l, VSH_ONE_SIDED, fm, fb, 0) < 0);
    assert_true(vsh_trad_float_shader_init(&fs, &l, VSH_ONE_SIDED, fm, fb - 1u, 3) < 0);
    assert_int_equal(vsh_trad_float_shader_init(&fs, &l, VSH_ONE_SIDED, fm, fb, 3), VSH_OK);
    vsh_float_voxel fv[2] = {{{0.6f, 0.0f, 0.8f}, 1, 1}, {{0.0f, 0.0f, 0.0f}, 2, 0}};
    float fnl[2];
    assert_true(vsh_shade_trad_float(NULL, fv, out, 2) < 0);
    assert_true(vsh_shade_trad_float(&fs, NULL, out, 2) < 0);
    assert_true(vsh_shade_trad_float(&fs, fv, NULL, 2) < 0);
    assert_true(vsh_shade_nl_trad_float(NULL, fv, fnl, 2) < 0);
    assert_true(vsh_shade_nl_trad_float(&fs, fv, NULL, 2) < 0);
    assert_true(vsh_shade_trad_float_counted(NULL, fv, out, 2) < 0);
    assert_int_equal(vsh_shade_trad_float(&fs, fv, out, 2), VSH_OK);
    free(tm);
    free(fm);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_status_names),
        cmocka_unit_test(test_tables_and_light_errors),
        cmocka_unit_test(test_material_errors),
        cmocka_unit_test(test_normalize_errors),
        cmocka_unit_test(test_shader_errors),
        cmocka_unit_test(test_trad_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
