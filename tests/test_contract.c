/* test_contract.c - the API's contract: every public function, each kind of bad argument -> its status, outputs untouched.
 *
 * tools/check-contract.sh fails the build when a function declared in
 * a header of include/volshade/ is not called here (the unchecked vsh_kernel_* fast
 * path excepted; the instrumented builds' entry points are not public API and are
 * checked in tests/test_tracemem.c).  Every output of
 * a failing call is filled with a canary byte first and must still hold it
 * afterwards: an error writes nothing.  Functions that cannot fail are
 * called with the edge inputs their header names (unknown enum values, out
 * of range levels, NULL where documented) and checked for the stated result.
 */
#include "support/testutil.h"

#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "volshade.h"
#include "volshade/host.h"
#include "volshade/octa.h"

#define CANARY 0xA5u

static void fill(void *p, size_t n) { memset(p, (int)CANARY, n); }

static int intact(const void *p, size_t n)
{
    const unsigned char *b = p;
    size_t i;
    for (i = 0; i < n; ++i)
        if (b[i] != CANARY)
            return 0;
    return 1;
}

/* Fill the output, make the call, check the status and that the output still holds the canary. */
#define BAD(expected, out, bytes, call)                 \
    do {                                                \
        fill((out), (bytes));                           \
        assert_int_equal((call), (expected));           \
        assert_true(intact((out), (bytes)));            \
    } while (0)

/* ---- a small scalar volume and its parameters ------------------------------------------ */

#define NX 5u
#define NY 4u
#define NZ 3u
#define NV (NX * NY * NZ)

static uint16_t samples[NV + 2];
static uint8_t classify[256];

static vsh_volume good_volume(void)
{
    vsh_volume v;
    size_t i;
    for (i = 0; i < NV; ++i)
        samples[i] = (uint16_t)(i * 997u);
    v.data = samples;
    v.type = VSH_SCALAR_U16;
    v.nx = NX;
    v.ny = NY;
    v.nz = NZ;
    return v;
}

static vsh_normalize_params good_params(void)
{
    vsh_normalize_params p;
    size_t i;
    for (i = 0; i < sizeof classify; ++i)
        classify[i] = (uint8_t)(i & 3u);
    p.classify = classify;
    p.classify_shift = 8;
    p.weight_q8[0] = p.weight_q8[1] = p.weight_q8[2] = VSH_WEIGHT_ONE;
    p.mag_shift = 4;
    return p;
}

/* ---- types.h, tables.h, rom.h, budget.h ------------------------------------------------- */

static void test_status_and_tables(void **state)
{
    vsh_q14 *buf = tu_alloc(VSH_QUARTER_BYTES + 8u);
    size_t n;
    (void)state;
    assert_string_equal(vsh_status_name(VSH_ERR_ZERO), "VSH_ERR_ZERO");
    assert_string_equal(vsh_status_name((vsh_status)-42), "VSH_ERR_UNKNOWN");
    BAD(VSH_ERR_NULL, &n, sizeof n, vsh_tables_size(VSH_LAYOUT_QUARTER, NULL));
    BAD(VSH_ERR_LAYOUT, &n, sizeof n, vsh_tables_size((vsh_layout)0, &n));
    BAD(VSH_ERR_LAYOUT, &n, sizeof n, vsh_tables_size((vsh_layout)4, &n));
    assert_int_equal(vsh_tables_size(VSH_LAYOUT_QUARTER, &n), VSH_OK);
    assert_int_equal(n, VSH_QUARTER_BYTES);
    assert_null(vsh_layout_name((vsh_layout)0));
    assert_string_equal(vsh_layout_name(VSH_LAYOUT_PAPER128), "paper128");
    BAD(VSH_ERR_NULL, buf, VSH_QUARTER_BYTES, vsh_tables_build(VSH_LAYOUT_QUARTER, NULL, VSH_QUARTER_BYTES));
    BAD(VSH_ERR_LAYOUT, buf, VSH_QUARTER_BYTES, vsh_tables_build((vsh_layout)0, buf, VSH_QUARTER_BYTES));
    BAD(VSH_ERR_LAYOUT, buf, VSH_QUARTER_BYTES, vsh_tables_build((vsh_layout)77, buf, VSH_QUARTER_BYTES));
    BAD(VSH_ERR_SIZE, buf, VSH_QUARTER_BYTES, vsh_tables_build(VSH_LAYOUT_QUARTER, buf, VSH_QUARTER_BYTES - 1u));
    BAD(VSH_ERR_SIZE, buf, VSH_QUARTER_BYTES, vsh_tables_build(VSH_LAYOUT_QUARTER, buf, 0));
    BAD(VSH_ERR_ALIGN, buf, VSH_QUARTER_BYTES + 8u,
        vsh_tables_build(VSH_LAYOUT_QUARTER, (vsh_q14 *)tu_offset(buf, 1), VSH_QUARTER_BYTES));
    assert_int_equal(vsh_tables_build(VSH_LAYOUT_QUARTER, buf, VSH_QUARTER_BYTES), VSH_OK);
    /* total functions: any integer, periodic */
    assert_int_equal(vsh_table_entry(INT32_MIN, INT32_MIN), vsh_table_entry(0, 0));
    assert_int_equal(vsh_table_entry(512, 256), vsh_table_entry(0, 0));
    assert_int_equal(vsh_cos_q30(0), 1 << 30);
    assert_int_equal(vsh_cos_q30(INT32_MIN), vsh_cos_q30(0)); /* -2^31 is a multiple of 1024 */
    assert_int_equal(vsh_cos_q30(256), 0);
    assert_null(vsh_rom_tables((vsh_layout)0));
    assert_null(vsh_rom_tables((vsh_layout)99));
    assert_int_equal(vsh_tables_size(vsh_budget_layout(), &n), VSH_OK);
    assert_true(vsh_budget_bytes() >= n);
    free(buf);
}

/* ---- light.h ---------------------------------------------------------------------------- */

static void test_light(void **state)
{
    vsh_light l, good = fx_light(10, 20);
    int16_t v[3];
    (void)state;
    assert_int_equal(vsh_light_from_codes(0, 0, NULL), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, &l, sizeof l, vsh_light_from_codes(256, 0, &l));
    BAD(VSH_ERR_RANGE, &l, sizeof l, vsh_light_from_codes(0, 256, &l));
    BAD(VSH_ERR_RANGE, &l, sizeof l, vsh_light_from_codes(UINT32_MAX, UINT32_MAX, &l));
    assert_int_equal(vsh_light_from_vector(1, 2, 3, NULL), VSH_ERR_NULL);
    BAD(VSH_ERR_ZERO, &l, sizeof l, vsh_light_from_vector(0, 0, 0, &l));
    BAD(VSH_ERR_RANGE, &l, sizeof l, vsh_light_from_vector((1 << 24) + 1, 0, 0, &l));
    BAD(VSH_ERR_RANGE, &l, sizeof l, vsh_light_from_vector(0, -(1 << 24) - 1, 0, &l));
    BAD(VSH_ERR_RANGE, &l, sizeof l, vsh_light_from_vector(0, 0, INT32_MIN, &l));
    assert_int_equal(vsh_light_from_vector(1 << 24, -(1 << 24), 1 << 24, &l), VSH_OK);
    BAD(VSH_ERR_NULL, v, sizeof v, vsh_light_vector_q14(NULL, v));
    assert_int_equal(vsh_light_vector_q14(&good, NULL), VSH_ERR_NULL);
}

/* ---- material.h, trad.h ----------------------------------------------------------------- */

static void test_materials(void **state)
{
    vsh_material m[2] = {{3277, 29491, 240, 230, 210, 255}, {0, 32768, 1, 2, 3, 4}};
    const size_t sz = fx_material_table_size(2);
    uint32_t *t = tu_alloc(sz + 8u);
    size_t n;
    (void)state;
    BAD(VSH_ERR_NULL, &n, sizeof n, vsh_material_table_size(2, NULL));
    {
        uint32_t rows = 0;
        BAD(VSH_ERR_NULL, &rows, sizeof rows, vsh_material_table_rows(3, NULL));
        BAD(VSH_ERR_RANGE, &rows, sizeof rows, vsh_material_table_rows(0, &rows));
        BAD(VSH_ERR_RANGE, &rows, sizeof rows, vsh_material_table_rows(257, &rows));
        BAD(VSH_ERR_RANGE, &rows, sizeof rows, vsh_material_table_rows(UINT32_MAX, &rows));
        assert_int_equal(vsh_material_table_rows(3, &rows), VSH_OK);
        assert_int_equal(rows, 4);
        assert_int_equal(vsh_material_table_rows(256, &rows), VSH_OK);
        assert_int_equal(rows, 256);
    }
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_material_table_size(0, &n));
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_material_table_size(UINT32_MAX, &n));
    BAD(VSH_ERR_NULL, t, sz, vsh_material_table_build(NULL, 2, t, sz));
    assert_int_equal(vsh_material_table_build(m, 2, NULL, sz), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, t, sz, vsh_material_table_build(m, 0, t, sz));
    BAD(VSH_ERR_RANGE, t, sz, vsh_material_table_build(m, 257, t, sz));
    m[1].kd = 32769;
    BAD(VSH_ERR_RANGE, t, sz, vsh_material_table_build(m, 2, t, sz));
    m[1].kd = 32768;
    m[0].ka = 40000;
    BAD(VSH_ERR_RANGE, t, sz, vsh_material_table_build(m, 2, t, sz));
    m[0].ka = 3277;
    BAD(VSH_ERR_SIZE, t, sz, vsh_material_table_build(m, 2, t, sz - 1u));
    BAD(VSH_ERR_ALIGN, t, sz + 8u, vsh_material_table_build(m, 2, (uint32_t *)tu_offset(t, 2), sz + 4u));
    assert_int_equal(vsh_material_table_build(m, 2, t, sz), VSH_OK);
    /* cannot fail: NULL is transparent black, a level past the last is the last */
    assert_int_equal(vsh_material_shade_level(NULL, 0), 0u);
    assert_int_equal(vsh_material_shade_level(&m[0], UINT32_MAX), vsh_material_shade_level(&m[0], VSH_NL_LEVELS - 1u));
    assert_int_equal(vsh_material_shade_level(&m[0], VSH_NL_LEVELS - 1u), t[VSH_NL_LEVELS - 1u]);
    free(t);
}

static void test_trad(void **state)
{
    const vsh_material m[1] = {{3277, 29491, 240, 230, 210, 255}};
    const size_t sz = fx_trad_materials_size(1);
    size_t n;
    vsh_trad_material *tm = tu_alloc(sz + 8u);
    vsh_trad_shader sh;
    vsh_light l = fx_light(64, 0);
    vsh_trad_voxel vox[4];
    uint32_t rgba[4];
    vsh_q14 nl[5];
    (void)state;
    memset(vox, 0, sizeof vox);
    BAD(VSH_ERR_NULL, &n, sizeof n, vsh_trad_materials_size(1, NULL));
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_trad_materials_size(0, &n));
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_trad_materials_size(300, &n));
    BAD(VSH_ERR_NULL, tm, sz, vsh_trad_materials_build(NULL, 1, tm, sz));
    assert_int_equal(vsh_trad_materials_build(m, 1, NULL, sz), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, tm, sz, vsh_trad_materials_build(m, 0, tm, sz));
    BAD(VSH_ERR_RANGE, tm, sz, vsh_trad_materials_build(m, 257, tm, sz));
    BAD(VSH_ERR_SIZE, tm, sz, vsh_trad_materials_build(m, 1, tm, sz - 1u));
    BAD(VSH_ERR_ALIGN, tm, sz + 8u, vsh_trad_materials_build(m, 1, (vsh_trad_material *)tu_offset(tm, 2), sz));
    assert_int_equal(vsh_trad_materials_build(m, 1, tm, sz), VSH_OK);

    assert_int_equal(vsh_trad_shader_init(NULL, &l, VSH_ONE_SIDED, tm, sz, 1), VSH_ERR_NULL);
    BAD(VSH_ERR_NULL, &sh, sizeof sh, vsh_trad_shader_init(&sh, NULL, VSH_ONE_SIDED, tm, sz, 1));
    BAD(VSH_ERR_NULL, &sh, sizeof sh, vsh_trad_shader_init(&sh, &l, VSH_ONE_SIDED, NULL, sz, 1));
    BAD(VSH_ERR_RANGE, &sh, sizeof sh, vsh_trad_shader_init(&sh, &l, (vsh_sides)2, tm, sz, 1));
    BAD(VSH_ERR_RANGE, &sh, sizeof sh, vsh_trad_shader_init(&sh, &l, VSH_ONE_SIDED, tm, sz, 0));
    BAD(VSH_ERR_SIZE, &sh, sizeof sh, vsh_trad_shader_init(&sh, &l, VSH_ONE_SIDED, tm, sz - 1u, 1));
    BAD(VSH_ERR_ALIGN, &sh, sizeof sh,
        vsh_trad_shader_init(&sh, &l, VSH_ONE_SIDED, (const vsh_trad_material *)tu_offset(tm, 2), sz, 1));
    assert_int_equal(vsh_trad_shader_init(&sh, &l, VSH_ONE_SIDED, tm, sz, 1), VSH_OK);

    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_shade_trad_fixed(NULL, vox, rgba, 4));
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_shade_trad_fixed(&sh, NULL, rgba, 4));
    assert_int_equal(vsh_shade_trad_fixed(&sh, vox, NULL, 4), VSH_ERR_NULL);
    BAD(VSH_ERR_NULL, nl, sizeof nl, vsh_shade_nl_trad_fixed(NULL, vox, nl, 4));
    BAD(VSH_ERR_NULL, nl, sizeof nl, vsh_shade_nl_trad_fixed(&sh, NULL, nl, 4));
    assert_int_equal(vsh_shade_nl_trad_fixed(&sh, vox, NULL, 4), VSH_ERR_NULL);
    BAD(VSH_ERR_ALIGN, nl, sizeof nl, vsh_shade_nl_trad_fixed(&sh, vox, (vsh_q14 *)tu_offset(nl, 1), 4));
    BAD(VSH_ERR_ALIGN, nl, sizeof nl,
        vsh_shade_nl_trad_fixed(&sh, (const vsh_trad_voxel *)tu_offset(vox, 1), nl, 3));
    assert_int_equal(vsh_shade_trad_fixed(&sh, vox, rgba, 4), VSH_OK);
    free(tm);
}

/* ---- normalize.h ------------------------------------------------------------------------ */

static void test_normalize(void **state)
{
    vsh_volume v = good_volume(), bad;
    vsh_normalize_params p = good_params(), bp;
    uint32_t out[NV + 1];
    int32_t g[3];
    const int32_t gbig[3] = {(1 << 25) + 1, 0, 0}, gok[3] = {3, -4, 5};
    uint32_t mag, phi, theta;
    size_t count;
    (void)state;

    BAD(VSH_ERR_NULL, &count, sizeof count, vsh_classify_map_length(VSH_SCALAR_U8, 0, NULL));
    BAD(VSH_ERR_RANGE, &count, sizeof count, vsh_classify_map_length((vsh_scalar)0, 0, &count));
    BAD(VSH_ERR_RANGE, &count, sizeof count, vsh_classify_map_length(VSH_SCALAR_U8, 9, &count));
    assert_int_equal(vsh_classify_map_length(VSH_SCALAR_S16, 16, &count), VSH_OK);
    assert_int_equal(count, 1);
    assert_int_equal(vsh_classify_map_length(VSH_SCALAR_U16, 8, &count), VSH_OK);
    assert_int_equal(count, 256);

    assert_int_equal(vsh_volume_voxels(NULL, &count), VSH_ERR_NULL);
    assert_int_equal(vsh_volume_voxels(&v, NULL), VSH_ERR_NULL);
    bad = v; bad.nx = 0;
    BAD(VSH_ERR_RANGE, &count, sizeof count, vsh_volume_voxels(&bad, &count));
    bad = v; bad.type = (vsh_scalar)9;
    BAD(VSH_ERR_RANGE, &count, sizeof count, vsh_volume_voxels(&bad, &count));
    bad = v; bad.nx = bad.ny = bad.nz = UINT32_MAX;
    if (sizeof(size_t) <= 8u)
        BAD(VSH_ERR_OVERFLOW, &count, sizeof count, vsh_volume_voxels(&bad, &count));
    assert_int_equal(vsh_volume_voxels(&v, &count), VSH_OK);
    assert_int_equal(count, NV);

    {
        const int32_t big[3] = {1 << 30, 0, 0}, ok[3] = {-300, 5, 1 << 20};
        int32_t enc[3];
        uint32_t shift = 7u;
        BAD(VSH_ERR_NULL, enc, sizeof enc, vsh_gradient_encoder_input(NULL, 0, enc, &shift));
        BAD(VSH_ERR_NULL, &shift, sizeof shift, vsh_gradient_encoder_input(ok, 0, NULL, &shift));
        BAD(VSH_ERR_NULL, enc, sizeof enc, vsh_gradient_encoder_input(ok, 0, enc, NULL));
        BAD(VSH_ERR_RANGE, enc, sizeof enc, vsh_gradient_encoder_input(ok, 25, enc, &shift));
        BAD(VSH_ERR_RANGE, enc, sizeof enc, vsh_gradient_encoder_input(big, 0, enc, &shift));
        assert_int_equal(vsh_gradient_encoder_input(ok, 4, enc, &shift), VSH_OK);
        assert_true(shift <= 24u);
    }
    BAD(VSH_ERR_NULL, g, sizeof g, vsh_gradient(NULL, p.weight_q8, 0, 0, 0, g));
    BAD(VSH_ERR_NULL, g, sizeof g, vsh_gradient(&v, NULL, 0, 0, 0, g));
    assert_int_equal(vsh_gradient(&v, p.weight_q8, 0, 0, 0, NULL), VSH_ERR_NULL);
    bad = v; bad.data = NULL;
    BAD(VSH_ERR_NULL, g, sizeof g, vsh_gradient(&bad, p.weight_q8, 0, 0, 0, g));
    BAD(VSH_ERR_RANGE, g, sizeof g, vsh_gradient(&v, p.weight_q8, NX, 0, 0, g));
    BAD(VSH_ERR_RANGE, g, sizeof g, vsh_gradient(&v, p.weight_q8, 0, NY, 0, g));
    BAD(VSH_ERR_RANGE, g, sizeof g, vsh_gradient(&v, p.weight_q8, 0, 0, NZ, g));
    bp = p; bp.weight_q8[1] = 0;
    BAD(VSH_ERR_RANGE, g, sizeof g, vsh_gradient(&v, bp.weight_q8, 0, 0, 0, g));
    bp = p; bp.weight_q8[2] = VSH_WEIGHT_MAX + 1u;
    BAD(VSH_ERR_RANGE, g, sizeof g, vsh_gradient(&v, bp.weight_q8, 0, 0, 0, g));
    bad = v; bad.nz = 0;
    BAD(VSH_ERR_RANGE, g, sizeof g, vsh_gradient(&bad, p.weight_q8, 0, 0, 0, g));
    bad = v; bad.data = tu_offset(samples, 1);
    BAD(VSH_ERR_ALIGN, g, sizeof g, vsh_gradient(&bad, p.weight_q8, 0, 0, 0, g));
    assert_int_equal(vsh_gradient(&v, p.weight_q8, 1, 1, 1, g), VSH_OK);

    BAD(VSH_ERR_NULL, &mag, sizeof mag, vsh_encode_gradient(NULL, 0, &mag, &phi, &theta));
    BAD(VSH_ERR_NULL, &mag, sizeof mag, vsh_encode_gradient(gok, 0, &mag, NULL, &theta));
    BAD(VSH_ERR_NULL, &mag, sizeof mag, vsh_encode_gradient(gok, 0, &mag, &phi, NULL));
    assert_int_equal(vsh_encode_gradient(gok, 0, NULL, &phi, &theta), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, &mag, sizeof mag, vsh_encode_gradient(gok, VSH_MAG_SHIFT_MAX + 1u, &mag, &phi, &theta));
    BAD(VSH_ERR_RANGE, &mag, sizeof mag, vsh_encode_gradient(gbig, 0, &mag, &phi, &theta));
    BAD(VSH_ERR_NULL, &mag, sizeof mag, vsh_encode_gradient_float(NULL, 0, &mag, &phi, &theta));
    BAD(VSH_ERR_RANGE, &mag, sizeof mag, vsh_encode_gradient_float(gok, VSH_MAG_SHIFT_MAX + 1u, &mag, &phi, &theta));
    BAD(VSH_ERR_RANGE, &mag, sizeof mag, vsh_encode_gradient_float(gbig, 0, &mag, &phi, &theta));
    assert_int_equal(vsh_encode_gradient_float(gok, 0, &mag, &phi, &theta), VSH_OK);
    BAD(VSH_ERR_NULL, &mag, sizeof mag, vsh_octa_encode_gradient(NULL, 0, &mag, &phi));
    BAD(VSH_ERR_NULL, &mag, sizeof mag, vsh_octa_encode_gradient(gok, 0, &mag, NULL));
    assert_int_equal(vsh_octa_encode_gradient(gok, 0, NULL, &phi), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, &mag, sizeof mag, vsh_octa_encode_gradient(gok, VSH_MAG_SHIFT_MAX + 1u, &mag, &phi));
    BAD(VSH_ERR_RANGE, &mag, sizeof mag, vsh_octa_encode_gradient(gbig, 0, &mag, &phi));
    assert_int_equal(vsh_octa_encode_gradient(gok, 0, &mag, &phi), VSH_OK);
    {   /* cannot fail: any code, high bits ignored */
        int32_t n1[3], n2[3];
        vsh_octa_decode_q14(0xFFFF0000u | VSH_OCTA_POLE_CODE, n1);
        vsh_octa_decode_q14(VSH_OCTA_POLE_CODE, n2);
        assert_memory_equal(n1, n2, sizeof n1);
        assert_int_equal(n2[2], VSH_Q14_ONE);
    }

    /* vsh_normalize_slab: each argument wrong in turn */
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_normalize_slab(NULL, &p, 0, 1, out, NV));
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_normalize_slab(&v, NULL, 0, 1, out, NV));
    assert_int_equal(vsh_normalize_slab(&v, &p, 0, 1, NULL, NV), VSH_ERR_NULL);
    bad = v; bad.data = NULL;
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_normalize_slab(&bad, &p, 0, 1, out, NV));
    bp = p; bp.classify = NULL;
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_normalize_slab(&v, &bp, 0, 1, out, NV));
    bad = v; bad.ny = 0;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_slab(&bad, &p, 0, 1, out, NV));
    bad = v; bad.type = (vsh_scalar)0;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_slab(&bad, &p, 0, 1, out, NV));
    bp = p; bp.classify_shift = 17;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_slab(&v, &bp, 0, 1, out, NV));
    bp = p; bp.weight_q8[0] = 0;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_slab(&v, &bp, 0, 1, out, NV));
    bp = p; bp.mag_shift = VSH_MAG_SHIFT_MAX + 1u;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_slab(&v, &bp, 0, 1, out, NV));
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_slab(&v, &p, 1, 1, out, NV));
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_slab(&v, &p, 2, 1, out, NV));
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_slab(&v, &p, 0, NZ + 1u, out, NV));
    bad = v; bad.nx = bad.ny = bad.nz = UINT32_MAX;
    if (sizeof(size_t) <= 8u)
        BAD(VSH_ERR_OVERFLOW, out, sizeof out, vsh_normalize_slab(&bad, &p, 0, 1, out, NV));
    BAD(VSH_ERR_SIZE, out, sizeof out, vsh_normalize_slab(&v, &p, 1, 3, out, 2u * NX * NY - 1u));
    BAD(VSH_ERR_ALIGN, out, sizeof out, vsh_normalize_slab(&v, &p, 0, 1, (uint32_t *)tu_offset(out, 2), NV));
    bad = v; bad.data = tu_offset(samples, 1);
    BAD(VSH_ERR_ALIGN, out, sizeof out, vsh_normalize_slab(&bad, &p, 0, 1, out, NV));
    {   /* out overlapping the samples it reads */
        uint32_t *both = tu_alloc(NV * 4u + 64u);
        vsh_volume in_place = v;
        memcpy(both, samples, NV * 2u);
        in_place.data = both;
        assert_int_equal(vsh_normalize_slab(&in_place, &p, 0, 1, both, NV), VSH_ERR_RANGE);
        assert_int_equal(vsh_normalize_slab(&in_place, &p, 0, 1, both + NV / 2u - 1u, NV), VSH_ERR_RANGE);
        assert_int_equal(vsh_normalize_slab(&in_place, &p, 0, 1, both + NV / 2u, NV), VSH_OK); /* just past */
        free(both);
    }
    assert_int_equal(vsh_normalize_slab(&v, &p, 1, 3, out, 2u * NX * NY), VSH_OK);
    /* the octahedral normalization shares the walk and its checks */
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_octa_normalize_slab(NULL, &p, 0, 1, out, NV));
    assert_int_equal(vsh_octa_normalize_slab(&v, &p, 0, 1, NULL, NV), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_octa_normalize_slab(&v, &p, 2, 2, out, NV));
    bp = p; bp.mag_shift = 25;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_octa_normalize_slab(&v, &bp, 0, 1, out, NV));
    BAD(VSH_ERR_SIZE, out, sizeof out, vsh_octa_normalize_slab(&v, &p, 0, 2, out, 2u * NX * NY - 1u));
    BAD(VSH_ERR_ALIGN, out, sizeof out, vsh_octa_normalize_slab(&v, &p, 0, 1, (uint32_t *)tu_offset(out, 2), NV));
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_octa_normalize(&v, NULL, out, NV));
    BAD(VSH_ERR_SIZE, out, sizeof out, vsh_octa_normalize(&v, &p, out, NV - 1u));
    bad = v; bad.nz = 0;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_octa_normalize(&bad, &p, out, NV));
    assert_int_equal(vsh_octa_normalize(&v, &p, out, NV), VSH_OK);

    /* vsh_normalize and the host's float variants share the checks */
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_normalize(NULL, &p, out, NV));
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_normalize(&v, NULL, out, NV));
    assert_int_equal(vsh_normalize(&v, &p, NULL, NV), VSH_ERR_NULL);
    bad = v; bad.nz = 0;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize(&bad, &p, out, NV));
    BAD(VSH_ERR_SIZE, out, sizeof out, vsh_normalize(&v, &p, out, NV - 1u));
    BAD(VSH_ERR_ALIGN, out, sizeof out, vsh_normalize(&v, &p, (uint32_t *)tu_offset(out, 1), NV));
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_normalize_float(NULL, &p, out, NV));
    BAD(VSH_ERR_SIZE, out, sizeof out, vsh_normalize_float(&v, &p, out, NV - 1u));
    bp = p; bp.weight_q8[2] = VSH_WEIGHT_MAX + 1u;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_float(&v, &bp, out, NV));
    assert_int_equal(vsh_normalize(&v, &p, out, NV), VSH_OK);
    assert_int_equal(vsh_normalize_float(&v, &p, out, NV), VSH_OK);
    /* the filtered entry points: the same checks, and RANGE for an unknown filter */
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_normalize_filtered(NULL, &p, VSH_GRADIENT_SOBEL, out, NV));
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_normalize_filtered(&v, NULL, VSH_GRADIENT_SOBEL, out, NV));
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_filtered(&v, &p, (vsh_gradient_filter)2, out, NV));
    BAD(VSH_ERR_SIZE, out, sizeof out, vsh_normalize_filtered(&v, &p, VSH_GRADIENT_SOBEL, out, NV - 1u));
    assert_int_equal(vsh_normalize_filtered(&v, &p, VSH_GRADIENT_SOBEL, out, NV), VSH_OK);
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_normalize_slab_filtered(&v, NULL, VSH_GRADIENT_SOBEL, 0, 1, out, NV));
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_normalize_slab_filtered(&v, &p, (vsh_gradient_filter)7, 0, 1, out, NV));
    assert_int_equal(vsh_normalize_slab_filtered(&v, &p, VSH_GRADIENT_SOBEL, 0, 1, out, NV), VSH_OK);
    BAD(VSH_ERR_NULL, g, sizeof g, vsh_gradient_filtered(NULL, p.weight_q8, VSH_GRADIENT_SOBEL, 0, 0, 0, g));
    BAD(VSH_ERR_RANGE, g, sizeof g, vsh_gradient_filtered(&v, p.weight_q8, (vsh_gradient_filter)2, 0, 0, 0, g));
    BAD(VSH_ERR_RANGE, g, sizeof g, vsh_gradient_filtered(&v, p.weight_q8, VSH_GRADIENT_SOBEL, NX, 0, 0, g));
    assert_int_equal(vsh_gradient_filtered(&v, p.weight_q8, VSH_GRADIENT_SOBEL, 1, 1, 1, g), VSH_OK);
    {
        vsh_float_voxel *fv = tu_alloc(NV * sizeof *fv);
        vsh_trad_voxel *qv = tu_alloc(NV * sizeof *qv);
        BAD(VSH_ERR_NULL, fv, NV * sizeof *fv, vsh_trad_voxels_float(NULL, &p, fv, NV));
        assert_int_equal(vsh_trad_voxels_float(&v, &p, NULL, NV), VSH_ERR_NULL);
        BAD(VSH_ERR_SIZE, fv, NV * sizeof *fv, vsh_trad_voxels_float(&v, &p, fv, NV - 1u));
        BAD(VSH_ERR_RANGE, fv, NV * sizeof *fv, vsh_trad_voxels_float(&v, &bp, fv, NV));
        BAD(VSH_ERR_NULL, qv, NV * sizeof *qv, vsh_trad_voxels_q15(&v, NULL, qv, NV));
        assert_int_equal(vsh_trad_voxels_q15(&v, &p, NULL, NV), VSH_ERR_NULL);
        BAD(VSH_ERR_SIZE, qv, NV * sizeof *qv, vsh_trad_voxels_q15(&v, &p, qv, 0));
        BAD(VSH_ERR_RANGE, qv, NV * sizeof *qv, vsh_trad_voxels_q15(&v, &bp, qv, NV));
        assert_int_equal(vsh_trad_voxels_float(&v, &p, fv, NV), VSH_OK);
        assert_int_equal(vsh_trad_voxels_q15(&v, &p, qv, NV), VSH_OK);
        free(fv);
        free(qv);
    }
}

/* ---- host.h: trad_float ----------------------------------------------------------------- */

static void test_trad_float(void **state)
{
    const vsh_material m[1] = {{3277, 29491, 240, 230, 210, 255}};
    const size_t sz = fx_trad_float_materials_size(1);
    size_t n;
    vsh_trad_float_material *tm = tu_alloc(sz);
    vsh_trad_float_shader sh;
    vsh_light l = fx_light(64, 0);
    vsh_float_voxel vox[4];
    uint32_t rgba[4];
    float nl[4];
    (void)state;
    memset(vox, 0, sizeof vox);
    BAD(VSH_ERR_NULL, &n, sizeof n, vsh_trad_float_materials_size(1, NULL));
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_trad_float_materials_size(0, &n));
    BAD(VSH_ERR_NULL, tm, sz, vsh_trad_float_materials_build(NULL, 1, tm, sz));
    assert_int_equal(vsh_trad_float_materials_build(m, 1, NULL, sz), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, tm, sz, vsh_trad_float_materials_build(m, 0, tm, sz));
    BAD(VSH_ERR_SIZE, tm, sz, vsh_trad_float_materials_build(m, 1, tm, sz - 1u));
    assert_int_equal(vsh_trad_float_materials_build(m, 1, tm, sz), VSH_OK);
    assert_int_equal(vsh_trad_float_shader_init(NULL, &l, VSH_ONE_SIDED, tm, sz, 1), VSH_ERR_NULL);
    BAD(VSH_ERR_NULL, &sh, sizeof sh, vsh_trad_float_shader_init(&sh, NULL, VSH_ONE_SIDED, tm, sz, 1));
    BAD(VSH_ERR_NULL, &sh, sizeof sh, vsh_trad_float_shader_init(&sh, &l, VSH_ONE_SIDED, NULL, sz, 1));
    BAD(VSH_ERR_RANGE, &sh, sizeof sh, vsh_trad_float_shader_init(&sh, &l, (vsh_sides)5, tm, sz, 1));
    BAD(VSH_ERR_RANGE, &sh, sizeof sh, vsh_trad_float_shader_init(&sh, &l, VSH_ONE_SIDED, tm, sz, 0));
    BAD(VSH_ERR_SIZE, &sh, sizeof sh, vsh_trad_float_shader_init(&sh, &l, VSH_ONE_SIDED, tm, sz - 1u, 1));
    assert_int_equal(vsh_trad_float_shader_init(&sh, &l, VSH_ONE_SIDED, tm, sz, 1), VSH_OK);
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_shade_trad_float(NULL, vox, rgba, 4));
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_shade_trad_float(&sh, NULL, rgba, 4));
    assert_int_equal(vsh_shade_trad_float(&sh, vox, NULL, 4), VSH_ERR_NULL);
    BAD(VSH_ERR_NULL, nl, sizeof nl, vsh_shade_nl_trad_float(NULL, vox, nl, 4));
    BAD(VSH_ERR_NULL, nl, sizeof nl, vsh_shade_nl_trad_float(&sh, NULL, nl, 4));
    assert_int_equal(vsh_shade_nl_trad_float(&sh, vox, NULL, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade_trad_float(&sh, vox, rgba, 4), VSH_OK);
    free(tm);
}

/* ---- shade.h (shader.c; its checks belong to the kernel owner) -------------------------- */

static void test_shader(void **state)
{
    size_t tb, mb;
    vsh_q14 *tables = fx_tables(VSH_LAYOUT_QUARTER, &tb);
    const vsh_material mat[1] = {{3277, 29491, 240, 230, 210, 255}};
    uint32_t *materials = fx_material_table(mat, 1, &mb);
    vsh_q14 *lut = tu_alloc(VSH_LUT_BYTES + 8u);
    vsh_shader_config c, bc;
    vsh_shader sh, unlit;
    uint32_t vox[4] = {0x00010203u, 0x00ff4080u, 0, 0x01020304u}, rgba[4];
    vsh_q14 nl[4];
    (void)state;
    memset(&c, 0, sizeof c);
    c.kernel = VSH_KERNEL_QUARTER;
    c.layout = VSH_LAYOUT_QUARTER;
    c.tables = tables;
    c.table_bytes = tb;
    c.materials = materials;
    c.material_bytes = mb;
    c.n_materials = 1;
    c.sides = VSH_ONE_SIDED;
    assert_int_equal(vsh_shader_init(NULL, &c), VSH_ERR_NULL);
    BAD(VSH_ERR_NULL, &sh, sizeof sh, vsh_shader_init(&sh, NULL));
    bc = c; bc.tables = NULL;
    BAD(VSH_ERR_NULL, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.materials = NULL;
    BAD(VSH_ERR_NULL, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.kernel = (vsh_kernel)0;
    BAD(VSH_ERR_RANGE, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.kernel = (vsh_kernel)5;
    BAD(VSH_ERR_RANGE, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.sides = (vsh_sides)2;
    BAD(VSH_ERR_RANGE, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.n_materials = 0;
    BAD(VSH_ERR_RANGE, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.layout = (vsh_layout)0;
    BAD(VSH_ERR_LAYOUT, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.layout = VSH_LAYOUT_PAPER128;
    BAD(VSH_ERR_LAYOUT, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.table_bytes = tb - 1u;
    BAD(VSH_ERR_SIZE, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.material_bytes = mb - 1u;
    BAD(VSH_ERR_SIZE, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.tables = (const vsh_q14 *)tu_offset(tables, 1);
    BAD(VSH_ERR_ALIGN, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.materials = (const uint32_t *)tu_offset(materials, 2);
    BAD(VSH_ERR_ALIGN, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc = c; bc.kernel = VSH_KERNEL_LUT;
    BAD(VSH_ERR_NULL, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc.lut = lut; bc.lut_bytes = VSH_LUT_BYTES - 1u;
    BAD(VSH_ERR_SIZE, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    bc.lut = (vsh_q14 *)tu_offset(lut, 1); bc.lut_bytes = VSH_LUT_BYTES;
    BAD(VSH_ERR_ALIGN, &sh, sizeof sh, vsh_shader_init(&sh, &bc));
    assert_int_equal(vsh_shader_init(&unlit, &c), VSH_OK);
    assert_int_equal(vsh_shader_init(&sh, &c), VSH_OK);
    assert_int_equal(vsh_shader_set_light(NULL, fx_light(1, 2)), VSH_ERR_NULL);
    assert_int_equal(vsh_shader_set_light(&sh, fx_light(1, 2)), VSH_OK);

    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_shade(NULL, vox, rgba, 4));
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_shade(&sh, NULL, rgba, 4));
    assert_int_equal(vsh_shade(&sh, vox, NULL, 4), VSH_ERR_NULL);
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_shade(&unlit, vox, rgba, 4)); /* light not set */
    BAD(VSH_ERR_NULL, nl, sizeof nl, vsh_shade_nl(NULL, vox, nl, 4));
    BAD(VSH_ERR_NULL, nl, sizeof nl, vsh_shade_nl(&sh, NULL, nl, 4));
    assert_int_equal(vsh_shade_nl(&sh, vox, NULL, 4), VSH_ERR_NULL);
    BAD(VSH_ERR_NULL, nl, sizeof nl, vsh_shade_nl(&unlit, vox, nl, 4));
    {   /* misaligned and overlapping spans */
        uint32_t *buf = tu_alloc(8u * sizeof(uint32_t) + 8u);
        memcpy(buf, vox, sizeof vox);
        BAD(VSH_ERR_ALIGN, rgba, sizeof rgba, vsh_shade(&sh, (const uint32_t *)tu_offset(buf, 2), rgba, 2));
        assert_int_equal(vsh_shade(&sh, vox, (uint32_t *)tu_offset(buf, 2), 2), VSH_ERR_ALIGN);
        BAD(VSH_ERR_ALIGN, nl, sizeof nl, vsh_shade_nl(&sh, (const uint32_t *)tu_offset(buf, 1), nl, 2));
        assert_int_equal(vsh_shade_nl(&sh, vox, (vsh_q14 *)tu_offset(buf, 1), 2), VSH_ERR_ALIGN);
        assert_int_equal(vsh_shade(&sh, buf, buf + 3, 4), VSH_ERR_RANGE);
        assert_int_equal(vsh_shade(&sh, buf + 3, buf, 4), VSH_ERR_RANGE);
        assert_int_equal(vsh_shade_nl(&sh, buf, (vsh_q14 *)(void *)(buf + 1), 4), VSH_ERR_RANGE);
        assert_int_equal(vsh_shade(&sh, buf, buf + 4, 4), VSH_OK); /* adjacent is fine */
        assert_int_equal(vsh_shade(&sh, buf, buf, 0), VSH_OK);     /* nothing to shade */
        free(buf);
    }
    /* cannot fail: NULL or an unlit shader give 0, a code's high bits are ignored */
    assert_int_equal(vsh_shader_code_nl(NULL, 5), 0);
    assert_int_equal(vsh_shader_code_nl(&unlit, 5), 0);
    assert_int_equal(vsh_shader_code_nl(&sh, 0xFFFF0000u | 0x4080u), vsh_shader_code_nl(&sh, 0x4080u));
    assert_int_equal(vsh_shade(&sh, vox, rgba, 4), VSH_OK);

    {   /* the LUT kernel's level table, and the octahedral LUT (octa.h) */
        uint16_t *levels = tu_alloc(VSH_LUT_LEVELS_BYTES + 8u);
        vsh_shader lsh;
        bc = c; bc.kernel = VSH_KERNEL_LUT; bc.lut = lut; bc.lut_bytes = VSH_LUT_BYTES;
        assert_int_equal(vsh_shader_init(&lsh, &bc), VSH_OK);
        BAD(VSH_ERR_NULL, levels, VSH_LUT_LEVELS_BYTES, vsh_shader_attach_lut_levels(NULL, levels, VSH_LUT_LEVELS_BYTES));
        BAD(VSH_ERR_RANGE, levels, VSH_LUT_LEVELS_BYTES, vsh_shader_attach_lut_levels(&sh, levels, VSH_LUT_LEVELS_BYTES));
        BAD(VSH_ERR_SIZE, levels, VSH_LUT_LEVELS_BYTES,
            vsh_shader_attach_lut_levels(&lsh, levels, VSH_LUT_LEVELS_BYTES - 1u));
        BAD(VSH_ERR_ALIGN, levels, VSH_LUT_LEVELS_BYTES + 8u,
            vsh_shader_attach_lut_levels(&lsh, (uint16_t *)tu_offset(levels, 1), VSH_LUT_LEVELS_BYTES));
        assert_int_equal(vsh_shader_attach_lut_levels(&lsh, NULL, 0), VSH_OK); /* detach */
        assert_int_equal(vsh_octa_shader_set_light(NULL, fx_light(1, 2)), VSH_ERR_NULL);
        fill(lut, VSH_LUT_BYTES);
        assert_int_equal(vsh_octa_shader_set_light(&sh, fx_light(1, 2)), VSH_ERR_LAYOUT);
        assert_true(intact(lut, VSH_LUT_BYTES));
        assert_int_equal(vsh_octa_shader_set_light(&lsh, fx_light(1, 2)), VSH_OK);
        BAD(VSH_ERR_NULL, lut, VSH_LUT_BYTES, vsh_octa_lut_build(NULL, lut, VSH_LUT_BYTES));
        assert_int_equal(vsh_octa_lut_build(&sh.light, NULL, VSH_LUT_BYTES), VSH_ERR_NULL);
        BAD(VSH_ERR_SIZE, lut, VSH_LUT_BYTES, vsh_octa_lut_build(&sh.light, lut, VSH_LUT_BYTES - 1u));
        BAD(VSH_ERR_ALIGN, lut, VSH_LUT_BYTES + 8u, vsh_octa_lut_build(&sh.light, (vsh_q14 *)tu_offset(lut, 1), VSH_LUT_BYTES));
        assert_int_equal(vsh_octa_lut_build(&sh.light, lut, VSH_LUT_BYTES), VSH_OK);
        free(levels);
    }
    free(tables);
    free(materials);
    free(lut);
}

/* ---- nvol.h ----------------------------------------------------------------------------- */

static void test_nvol(void **state)
{
    uint32_t words[6] = {1, 2, 3, 4, 5, 6}, out[6], out_g[8];
    uint8_t header[VSH_NVOL_HEADER_BYTES], bytes[24], h2[VSH_NVOL_HEADER_BYTES], guarded[4 + 24 + 4];
    vsh_nvol_info info, bad_info;
    (void)state;
    assert_int_equal(vsh_fnv1a_words(VSH_FNV_OFFSET, NULL, 0), VSH_FNV_OFFSET);
    assert_int_not_equal(vsh_fnv1a_words(VSH_FNV_OFFSET, words, 1), VSH_FNV_OFFSET);

    BAD(VSH_ERR_NULL, header, sizeof header, vsh_nvol_make_header(1, 2, 3, 0, NULL, 6, header));
    assert_int_equal(vsh_nvol_make_header(1, 2, 3, 0, words, 6, NULL), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, header, sizeof header, vsh_nvol_make_header(1, 2, 3, 2, words, 6, header));
    BAD(VSH_ERR_RANGE, header, sizeof header, vsh_nvol_make_header(0, 2, 3, 0, words, 6, header));
    {
        const uint16_t spacing[3] = {256, 256, 512}, zero[3] = {256, 0, 256};
        BAD(VSH_ERR_NULL, header, sizeof header, vsh_nvol_make_header_spaced(1, 2, 3, 0, NULL, words, 6, header));
        BAD(VSH_ERR_RANGE, header, sizeof header, vsh_nvol_make_header_spaced(1, 2, 3, 0, zero, words, 6, header));
        BAD(VSH_ERR_RANGE, header, sizeof header, vsh_nvol_make_header_spaced(0, 2, 3, 0, spacing, words, 6, header));
        BAD(VSH_ERR_NULL, header, sizeof header, vsh_nvol_make_header_spaced(1, 2, 3, 0, spacing, NULL, 6, header));
        BAD(VSH_ERR_SIZE, header, sizeof header, vsh_nvol_make_header_spaced(1, 2, 3, 0, spacing, words, 5, header));
        assert_int_equal(vsh_nvol_make_header_spaced(1, 2, 3, 0, spacing, words, 6, header), VSH_OK);
    }
    if (sizeof(size_t) <= 8u)
        BAD(VSH_ERR_OVERFLOW, header, sizeof header,
            vsh_nvol_make_header(UINT32_MAX, UINT32_MAX, UINT32_MAX, 0, words, 6, header));
    /* fewer words than nx ny nz: SIZE, the checksum never reads past them */
    BAD(VSH_ERR_SIZE, header, sizeof header, vsh_nvol_make_header(1, 2, 3, VSH_NVOL_LITTLE_ENDIAN, words, 5, header));
    BAD(VSH_ERR_SIZE, header, sizeof header, vsh_nvol_make_header(1, 2, 3, VSH_NVOL_LITTLE_ENDIAN, words, 0, header));
    assert_int_equal(vsh_nvol_make_header(1, 2, 3, VSH_NVOL_LITTLE_ENDIAN, words, 6, header), VSH_OK);

    BAD(VSH_ERR_NULL, bytes, sizeof bytes, vsh_nvol_encode(0, NULL, 6, bytes, sizeof bytes));
    assert_int_equal(vsh_nvol_encode(0, words, 6, NULL, sizeof bytes), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, bytes, sizeof bytes, vsh_nvol_encode(2, words, 6, bytes, sizeof bytes));
    /* a short buffer, 4 guard bytes each side: SIZE, and not one byte written */
    BAD(VSH_ERR_SIZE, guarded, sizeof guarded, vsh_nvol_encode(0, words, 6, guarded + 4, 23));
    BAD(VSH_ERR_SIZE, guarded, sizeof guarded, vsh_nvol_encode(0, words, 1, guarded + 4, 0));
    fill(guarded, sizeof guarded); /* the exact size writes 24 bytes, the guards stay */
    assert_int_equal(vsh_nvol_encode(0, words, 6, guarded + 4, 24), VSH_OK);
    assert_true(intact(guarded, 4) && intact(guarded + 28, 4) && !intact(guarded + 4, 4));
    BAD(VSH_OK, guarded, sizeof guarded, vsh_nvol_encode(0, words, 0, guarded + 4, 0)); /* nothing to write */
    assert_int_equal(vsh_nvol_encode(VSH_NVOL_LITTLE_ENDIAN, words, 6, bytes, sizeof bytes), VSH_OK);

    assert_int_equal(vsh_nvol_parse_header(NULL, 56, &info), VSH_ERR_NULL);
    assert_int_equal(vsh_nvol_parse_header(header, 56, NULL), VSH_ERR_NULL);
    BAD(VSH_ERR_SIZE, &info, sizeof info, vsh_nvol_parse_header(header, 31, &info));
    BAD(VSH_ERR_SIZE, &info, sizeof info, vsh_nvol_parse_header(header, 55, &info));
    BAD(VSH_ERR_SIZE, &info, sizeof info, vsh_nvol_parse_header(header, 57, &info));
    memcpy(h2, header, sizeof h2); h2[0] = 'X';
    BAD(VSH_ERR_RANGE, &info, sizeof info, vsh_nvol_parse_header(h2, 56, &info));
    memcpy(h2, header, sizeof h2); h2[7] = 2; /* version */
    BAD(VSH_ERR_RANGE, &info, sizeof info, vsh_nvol_parse_header(h2, 56, &info));
    memcpy(h2, header, sizeof h2); h2[8] = 2; /* order */
    BAD(VSH_ERR_RANGE, &info, sizeof info, vsh_nvol_parse_header(h2, 56, &info));
    memcpy(h2, header, sizeof h2); h2[9] = 0; /* format */
    BAD(VSH_ERR_RANGE, &info, sizeof info, vsh_nvol_parse_header(h2, 56, &info));
    memcpy(h2, header, sizeof h2); h2[31] = 1; /* reserved */
    BAD(VSH_ERR_RANGE, &info, sizeof info, vsh_nvol_parse_header(h2, 56, &info));
    memcpy(h2, header, sizeof h2); h2[15] = 0; /* nx = 0 */
    BAD(VSH_ERR_RANGE, &info, sizeof info, vsh_nvol_parse_header(h2, 56, &info));
    memcpy(h2, header, sizeof h2);
    memset(h2 + 12, 0xFF, 12); /* 2^32 - 1 cubed */
    if (sizeof(size_t) <= 8u)
        BAD(VSH_ERR_OVERFLOW, &info, sizeof info, vsh_nvol_parse_header(h2, 56, &info));
    assert_int_equal(vsh_nvol_parse_header(header, 56, &info), VSH_OK);

    BAD(VSH_ERR_NULL, out, sizeof out, vsh_nvol_decode(NULL, bytes, sizeof bytes, 0, 6, out, sizeof out));
    BAD(VSH_ERR_NULL, out, sizeof out, vsh_nvol_decode(&info, NULL, sizeof bytes, 0, 6, out, sizeof out));
    assert_int_equal(vsh_nvol_decode(&info, bytes, sizeof bytes, 0, 6, NULL, sizeof out), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_nvol_decode(&info, bytes, sizeof bytes, 1, 6, out, sizeof out));
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_nvol_decode(&info, bytes, sizeof bytes, 7, 0, out, sizeof out));
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_nvol_decode(&info, bytes, sizeof bytes, 2, SIZE_MAX, out, sizeof out));
    /* the payload holds fewer bytes than the words asked for: SIZE (word 5 needs 24 bytes) */
    BAD(VSH_ERR_SIZE, out, sizeof out, vsh_nvol_decode(&info, bytes, 23, 0, 6, out, sizeof out));
    BAD(VSH_ERR_SIZE, out, sizeof out, vsh_nvol_decode(&info, bytes, 23, 5, 1, out, sizeof out));
    BAD(VSH_ERR_SIZE, out, sizeof out, vsh_nvol_decode(&info, bytes, 0, 0, 1, out, sizeof out));
    /* a short output, a guard word each side: SIZE, nothing written */
    BAD(VSH_ERR_SIZE, out_g, sizeof out_g, vsh_nvol_decode(&info, bytes, sizeof bytes, 0, 6, out_g + 1, 23));
    BAD(VSH_ERR_SIZE, out_g, sizeof out_g, vsh_nvol_decode(&info, bytes, sizeof bytes, 5, 1, out_g + 1, 3));
    fill(out_g, sizeof out_g); /* the exact sizes: the first 3 words of a 12-byte payload prefix */
    assert_int_equal(vsh_nvol_decode(&info, bytes, 12, 0, 3, out_g + 1, 12), VSH_OK);
    assert_true(intact(out_g, 4) && intact(out_g + 4, 16));
    assert_int_equal(out_g[1], words[0]);
    assert_int_equal(out_g[3], words[2]);
    BAD(VSH_OK, out_g, sizeof out_g, vsh_nvol_decode(&info, bytes, 0, 0, 0, out_g + 1, 0)); /* nothing to read */
    bad_info = info;
    bad_info.voxels = 3;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_nvol_decode(&bad_info, bytes, sizeof bytes, 0, 4, out, sizeof out));
    /* Tampered infos (issue 21): a byte order of 0xFFFFFFFF, and a voxel count that would let
       4 * first wrap past the buffer. */
    bad_info = info;
    bad_info.byte_order = 0xFFFFFFFFu;
    BAD(VSH_ERR_RANGE, out, sizeof out, vsh_nvol_decode(&bad_info, bytes, sizeof bytes, 0, 6, out, sizeof out));
    bad_info = info;
    bad_info.voxels = SIZE_MAX;
    BAD(VSH_ERR_RANGE, out, sizeof out,
        vsh_nvol_decode(&bad_info, bytes, sizeof bytes, SIZE_MAX - 1u, 1, out, sizeof out));
    if (sizeof(size_t) <= 8u)
        BAD(VSH_ERR_OVERFLOW, h2, sizeof h2, vsh_nvol_encode(0, words, SIZE_MAX / 2u, h2, sizeof h2));
    assert_int_equal(vsh_nvol_decode(&info, bytes, sizeof bytes, 0, 6, out, sizeof out), VSH_OK);
    assert_memory_equal(out, words, sizeof words);
}

/* ---- plan.h ----------------------------------------------------------------------------- */

typedef struct plan_fixture {
    vsh_q14 *tables;
    size_t tb;
    vsh_scene_light lights[2];
    vsh_scene_material mats[2];
    vsh_scene scene;
} plan_fixture;

static void plan_setup(plan_fixture *f)
{
    int c;
    memset(f, 0, sizeof *f);
    f->tables = fx_tables(VSH_LAYOUT_QUARTER, &f->tb);
    f->lights[0].dir[0] = 1; f->lights[0].dir[1] = 2; f->lights[0].dir[2] = 3;
    f->lights[1].dir[0] = -3; f->lights[1].dir[1] = 1; f->lights[1].dir[2] = 2;
    for (c = 0; c < 3; ++c)
        f->lights[0].colour[c] = f->lights[1].colour[c] = VSH_UQ15_ONE;
    f->lights[0].intensity = f->lights[1].intensity = 20000;
    f->mats[0].ka = 3277; f->mats[0].kd = 29491; f->mats[0].ks = 8000; f->mats[0].shininess = 20;
    f->mats[0].r = 200; f->mats[0].g = 180; f->mats[0].b = 160; f->mats[0].a = 255;
    f->mats[0].mag_lo = 2; f->mats[0].mag_hi = 30;
    f->mats[1] = f->mats[0];
    f->scene.layout = VSH_LAYOUT_QUARTER;
    f->scene.tables = f->tables;
    f->scene.table_bytes = f->tb;
    f->scene.lights = f->lights;
    f->scene.n_lights = 2;
    f->scene.materials = f->mats;
    f->scene.n_materials = 2;
    f->scene.view[0] = 0; f->scene.view[1] = 0; f->scene.view[2] = -1;
    f->scene.ambient = VSH_UQ15_ONE;
    f->scene.sides = VSH_ONE_SIDED;
    f->scene.effects = VSH_EFFECTS_ALL;
    f->scene.depth_front = VSH_UQ15_ONE;
    f->scene.depth_back = 16000;
}

/* One bad scene: plan and workspace must both keep the canary. */
static void bad_scene(vsh_status expected, const vsh_scene *s, void *ws, size_t bytes)
{
    vsh_plan plan;
    size_t need;
    BAD(expected, &need, sizeof need, vsh_plan_workspace_size(s, &need));
    fill(&plan, sizeof plan);
    fill(ws, bytes);
    assert_int_equal(vsh_plan_build(&plan, s, ws, bytes), expected);
    assert_true(intact(&plan, sizeof plan));
    assert_true(intact(ws, bytes));
}

static void test_plan(void **state)
{
    plan_fixture f;
    vsh_scene s;
    vsh_scene_light bl[2];
    vsh_scene_material bm[2];
    vsh_plan plan;
    size_t need, bytes;
    uint32_t *ws;
    uint32_t vox[4] = {0x00010203u, 0x01ff4080u, 0, 0x01200304u}, rgba[4];
    (void)state;
    plan_setup(&f);
    BAD(VSH_ERR_NULL, &need, sizeof need, vsh_plan_workspace_size(&f.scene, NULL));
    assert_int_equal(vsh_plan_workspace_size(&f.scene, &need), VSH_OK);
    assert_true(need > 0u);
    bytes = need + 64u;
    ws = tu_alloc(bytes);

    bad_scene(VSH_ERR_NULL, NULL, ws, bytes);
    s = f.scene; s.tables = NULL; bad_scene(VSH_ERR_NULL, &s, ws, bytes);
    s = f.scene; s.materials = NULL; bad_scene(VSH_ERR_NULL, &s, ws, bytes);
    s = f.scene; s.lights = NULL; bad_scene(VSH_ERR_NULL, &s, ws, bytes);
    s = f.scene; s.layout = (vsh_layout)0; bad_scene(VSH_ERR_LAYOUT, &s, ws, bytes);
    s = f.scene; s.table_bytes = f.tb - 1u; bad_scene(VSH_ERR_SIZE, &s, ws, bytes);
    s = f.scene; s.tables = (const vsh_q14 *)tu_offset(f.tables, 1); bad_scene(VSH_ERR_ALIGN, &s, ws, bytes);
    s = f.scene; s.n_materials = 0; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    s = f.scene; s.n_materials = 257; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    s = f.scene; s.n_lights = VSH_PLAN_MAX_LIGHTS + 1u; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    s = f.scene; s.sides = (vsh_sides)3; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    s = f.scene; s.ambient = VSH_UQ15_ONE + 1u; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    s = f.scene; s.depth_back = VSH_UQ15_ONE + 1u; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    s = f.scene; s.effects = 0x10u; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    memcpy(bm, f.mats, sizeof bm); s = f.scene; s.materials = bm;
    bm[1].kd = VSH_UQ15_ONE + 1u; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    bm[1] = f.mats[1]; bm[1].shininess = 0; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    bm[1] = f.mats[1]; bm[1].mag_lo = 40; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    memcpy(bl, f.lights, sizeof bl); s = f.scene; s.lights = bl;
    bl[1].dir[0] = (1 << 24) + 1; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    bl[1] = f.lights[1]; bl[1].colour[2] = VSH_UQ15_ONE + 1u; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    bl[1] = f.lights[1]; bl[1].dir[0] = bl[1].dir[1] = bl[1].dir[2] = 0; bad_scene(VSH_ERR_ZERO, &s, ws, bytes);
    s = f.scene; s.view[2] = 0; bad_scene(VSH_ERR_ZERO, &s, ws, bytes);
    s = f.scene; s.view[2] = INT32_MIN; bad_scene(VSH_ERR_RANGE, &s, ws, bytes);
    {   /* a half vector of zero: the light straight towards the view direction (from the eye's back) */
        memcpy(bl, f.lights, sizeof bl); s = f.scene; s.lights = bl; s.n_lights = 1;
        /* codes (255, 128): the mirror of V's codes (0, 0) through the origin, so L + V = 0 exactly */
        bl[0].dir[0] = -1; bl[0].dir[1] = 0; bl[0].dir[2] = -(1 << 24);
        fill(&plan, sizeof plan);
        fill(ws, bytes);
        assert_int_equal(vsh_plan_build(&plan, &s, ws, bytes), VSH_ERR_ZERO);
        assert_true(intact(&plan, sizeof plan));
        assert_true(intact(ws, bytes));
    }
    /* the plan's own arguments */
    assert_int_equal(vsh_plan_build(NULL, &f.scene, ws, bytes), VSH_ERR_NULL);
    BAD(VSH_ERR_NULL, &plan, sizeof plan, vsh_plan_build(&plan, &f.scene, NULL, bytes));
    fill(ws, bytes);
    BAD(VSH_ERR_SIZE, &plan, sizeof plan, vsh_plan_build(&plan, &f.scene, ws, need - 1u));
    assert_true(intact(ws, bytes));
    BAD(VSH_ERR_ALIGN, &plan, sizeof plan, vsh_plan_build(&plan, &f.scene, tu_offset(ws, 2), need));
    assert_true(intact(ws, bytes));
    assert_int_equal(vsh_plan_build(&plan, &f.scene, ws, bytes), VSH_OK);

    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_plan_shade(NULL, vox, rgba, 4));
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_plan_shade(&plan, NULL, rgba, 4));
    assert_int_equal(vsh_plan_shade(&plan, vox, NULL, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_plan_shade(&plan, vox, rgba, 4), VSH_OK);
    {   /* vsh_plan_set_opacity: the caller's table replaces the plan's; nothing changes on an error */
        static uint8_t op[VSH_MAX_MATERIALS * 256u];
        const size_t need_op = ((size_t)plan.material_mask + 1u) * 256u;
        vsh_plan before = plan, flat;
        vsh_scene s2 = f.scene;
        size_t b2;
        void *ws2;
        assert_int_equal(vsh_plan_set_opacity(NULL, op, sizeof op), VSH_ERR_NULL);
        assert_int_equal(vsh_plan_set_opacity(&plan, NULL, sizeof op), VSH_ERR_NULL);
        assert_int_equal(vsh_plan_set_opacity(&plan, op, need_op - 1u), VSH_ERR_SIZE);
        assert_memory_equal(&before, &plan, sizeof plan);
        s2.effects = VSH_EFFECTS_ALL & ~VSH_EFFECT_OPACITY;
        b2 = fx_plan_workspace_size(&s2);
        ws2 = tu_alloc(b2 ? b2 : 4u);
        assert_int_equal(vsh_plan_build(&flat, &s2, ws2, b2), VSH_OK);
        assert_int_equal(vsh_plan_set_opacity(&flat, op, sizeof op), VSH_ERR_RANGE);
        assert_int_equal(vsh_plan_set_opacity(&plan, op, need_op), VSH_OK);
        assert_ptr_equal(plan.opacity, op);
        free(ws2);
        plan = before;
    }
    /* cannot fail: NULL is 1.0, out of range slices are the front's factor */
    assert_int_equal(vsh_plan_depth_factor(NULL, 0, 10), VSH_UQ15_ONE);
    assert_int_equal(vsh_plan_depth_factor(&plan, 0, 1), VSH_UQ15_ONE);
    assert_int_equal(vsh_plan_depth_factor(&plan, 10, 10), VSH_UQ15_ONE);
    assert_int_equal(vsh_plan_depth_factor(&plan, 0, 65537), VSH_UQ15_ONE);
    assert_int_equal(vsh_plan_depth_factor(&plan, 9, 10), 16000u);
    free(ws);
    free(f.tables);
}

/* ---- render.h --------------------------------------------------------------------------- */

static vsh_render_params render_params(void)
{
    vsh_render_params p;
    memset(&p, 0, sizeof p);
    p.nx = NX; p.ny = NY; p.nz = NZ;
    p.spacing[0] = p.spacing[1] = 1; p.spacing[2] = 2;
    p.dir[0] = 3; p.dir[1] = 5; p.dir[2] = 7;
    p.up[0] = 0; p.up[1] = 1; p.up[2] = 0;
    p.width = 16; p.height = 12;
    p.ert_threshold = VSH_RENDER_ERT_DEFAULT;
    return p;
}

static void bad_view(vsh_status expected, const vsh_render_params *p)
{
    vsh_render_view v;
    BAD(expected, &v, sizeof v, vsh_render_view_init(&v, p));
}

static vsh_status opaque_slice(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba)
{
    const vsh_render_view *v = ctx;
    size_t i;
    (void)axis;
    (void)k;
    for (i = 0; i < (size_t)v->ni * v->nj; ++i)
        rgba[i] = 0xFF808080u;
    return VSH_OK;
}

static vsh_status failing_slice(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba)
{
    (void)ctx; (void)axis; (void)k; (void)rgba;
    return VSH_ERR_ZERO;
}

static void test_render(void **state)
{
    vsh_render_params p = render_params(), b;
    vsh_render_view view, broken;
    size_t ws_bytes, img_bytes, bound, n;
    uint32_t *ws;
    uint8_t *img;
    vsh_render_stats stats;
    (void)state;

    assert_int_equal(vsh_render_view_init(&view, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_render_view_init(NULL, &p), VSH_ERR_NULL);
    b = p; b.dir[0] = b.dir[1] = b.dir[2] = 0; bad_view(VSH_ERR_ZERO, &b);
    b = p; b.dir[1] = VSH_RENDER_VEC_MAX + 1; bad_view(VSH_ERR_RANGE, &b);
    b = p; b.up[2] = -VSH_RENDER_VEC_MAX - 1; bad_view(VSH_ERR_RANGE, &b);
    b = p; b.up[0] = 6; b.up[1] = 10; b.up[2] = 14; bad_view(VSH_ERR_RANGE, &b); /* parallel */
    b = p; b.up[0] = b.up[1] = b.up[2] = 0; bad_view(VSH_ERR_RANGE, &b);
    b = p; b.nx = 0; bad_view(VSH_ERR_RANGE, &b);
    b = p; b.nz = VSH_RENDER_DIM_MAX + 1u; bad_view(VSH_ERR_RANGE, &b);
    b = p; b.width = 0; bad_view(VSH_ERR_RANGE, &b);
    b = p; b.height = VSH_RENDER_DIM_MAX + 1u; bad_view(VSH_ERR_RANGE, &b);
    b = p; b.spacing[1] = 0; bad_view(VSH_ERR_RANGE, &b);
    b = p; b.ert_threshold = 0; bad_view(VSH_ERR_RANGE, &b);
    b = p; b.ert_threshold = VSH_RENDER_ERT_MAX + 1u; bad_view(VSH_ERR_RANGE, &b);
    assert_int_equal(vsh_render_view_init(&view, &p), VSH_OK);
    broken = view;
    /* Views vsh_render_view_init would never make (issue 21): every field the renderer
       indexes or adds with is checked, so none reaches render_warp.c's int64 sums. */
    broken.axis_i = broken.axis;
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_render_workspace_size(&broken, &n));
    broken = view;
    broken.warp_u0 = INT64_MAX;
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_render_workspace_size(&broken, &n));
    broken = view;
    broken.warp_dv_dy = INT64_MIN;
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_render_workspace_size(&broken, &n));
    broken = view;
    broken.shear_i = INT32_MAX;
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_render_workspace_size(&broken, &n));
    broken = view;
    broken.k_first = view.nk;
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_render_workspace_size(&broken, &n));
    broken = view;
    broken.ni = 0; /* a view vsh_render_view_init would never make */

    assert_int_equal(vsh_render_workspace_size(NULL, &n), VSH_ERR_NULL);
    assert_int_equal(vsh_render_workspace_size(&view, NULL), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_render_workspace_size(&broken, &n));
    assert_int_equal(vsh_render_workspace_size(&view, &ws_bytes), VSH_OK);
    assert_int_equal(vsh_render_workspace_bound(NX, NY, NZ, NULL), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_render_workspace_bound(0, NY, NZ, &n));
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_render_workspace_bound(NX, VSH_RENDER_DIM_MAX + 1u, NZ, &n));
    assert_int_equal(vsh_render_workspace_bound(NX, NY, NZ, &bound), VSH_OK);
    assert_true(bound >= ws_bytes);
    assert_int_equal(vsh_render_image_size(NULL, &n), VSH_ERR_NULL);
    assert_int_equal(vsh_render_image_size(&view, NULL), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_render_image_size(&broken, &n));
    assert_int_equal(vsh_render_image_size(&view, &img_bytes), VSH_OK);
    assert_int_equal(img_bytes, 16u * 12u * 3u);

    ws = tu_alloc(ws_bytes + img_bytes + 16u);
    img = tu_alloc(img_bytes + 8u);
    BAD(VSH_ERR_NULL, ws, ws_bytes, vsh_render_composite(NULL, opaque_slice, &view, ws, ws_bytes, &stats));
    BAD(VSH_ERR_NULL, ws, ws_bytes, vsh_render_composite(&view, NULL, &view, ws, ws_bytes, &stats));
    BAD(VSH_ERR_NULL, &stats, sizeof stats, vsh_render_composite(&view, opaque_slice, &view, NULL, ws_bytes, &stats));
    BAD(VSH_ERR_RANGE, ws, ws_bytes, vsh_render_composite(&broken, opaque_slice, &view, ws, ws_bytes, &stats));
    BAD(VSH_ERR_SIZE, ws, ws_bytes, vsh_render_composite(&view, opaque_slice, &view, ws, ws_bytes - 1u, &stats));
    BAD(VSH_ERR_ALIGN, ws, ws_bytes + 4u, vsh_render_composite(&view, opaque_slice, &view, tu_offset(ws, 2), ws_bytes, &stats));
    fill(&stats, sizeof stats);
    assert_int_equal(vsh_render_composite(&view, failing_slice, &view, ws, ws_bytes, &stats), VSH_ERR_ZERO);
    assert_true(intact(&stats, sizeof stats)); /* stats only on success */
    assert_int_equal(vsh_render_composite(&view, opaque_slice, &view, ws, ws_bytes, NULL), VSH_OK);

    BAD(VSH_ERR_NULL, img, img_bytes, vsh_render_warp(NULL, ws, ws_bytes, img, img_bytes));
    BAD(VSH_ERR_NULL, img, img_bytes, vsh_render_warp(&view, NULL, ws_bytes, img, img_bytes));
    assert_int_equal(vsh_render_warp(&view, ws, ws_bytes, NULL, img_bytes), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, img, img_bytes, vsh_render_warp(&broken, ws, ws_bytes, img, img_bytes));
    BAD(VSH_ERR_SIZE, img, img_bytes, vsh_render_warp(&view, ws, ws_bytes - 1u, img, img_bytes));
    BAD(VSH_ERR_SIZE, img, img_bytes, vsh_render_warp(&view, ws, ws_bytes, img, img_bytes - 1u));
    BAD(VSH_ERR_ALIGN, img, img_bytes, vsh_render_warp(&view, tu_offset(ws, 1), ws_bytes, img, img_bytes));
    assert_int_equal(vsh_render_warp(&view, ws, ws_bytes + img_bytes, (uint8_t *)ws + ws_bytes, img_bytes),
                     VSH_ERR_RANGE); /* the image inside the workspace it reads */
    assert_int_equal(vsh_render_warp(&view, ws, ws_bytes, (uint8_t *)ws + ws_bytes, img_bytes), VSH_OK);
    assert_int_equal(vsh_render_warp(&view, ws, ws_bytes, img, img_bytes), VSH_OK);

    BAD(VSH_ERR_NULL, img, img_bytes, vsh_render(NULL, opaque_slice, &view, ws, ws_bytes, img, img_bytes, &stats));
    BAD(VSH_ERR_NULL, img, img_bytes, vsh_render(&view, NULL, &view, ws, ws_bytes, img, img_bytes, &stats));
    BAD(VSH_ERR_NULL, img, img_bytes, vsh_render(&view, opaque_slice, &view, NULL, ws_bytes, img, img_bytes, &stats));
    assert_int_equal(vsh_render(&view, opaque_slice, &view, ws, ws_bytes, NULL, img_bytes, &stats), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, img, img_bytes, vsh_render(&broken, opaque_slice, &view, ws, ws_bytes, img, img_bytes, &stats));
    fill(ws, ws_bytes);
    BAD(VSH_ERR_SIZE, img, img_bytes, vsh_render(&view, opaque_slice, &view, ws, ws_bytes, img, img_bytes - 1u, &stats));
    assert_true(intact(ws, ws_bytes)); /* checked before any work */
    BAD(VSH_ERR_SIZE, img, img_bytes, vsh_render(&view, opaque_slice, &view, ws, ws_bytes - 1u, img, img_bytes, &stats));
    BAD(VSH_ERR_ALIGN, img, img_bytes, vsh_render(&view, opaque_slice, &view, tu_offset(ws, 2), ws_bytes, img, img_bytes, &stats));
    BAD(VSH_ERR_ZERO, img, img_bytes, vsh_render(&view, failing_slice, &view, ws, ws_bytes, img, img_bytes, &stats));
    fill(ws, ws_bytes + img_bytes);
    assert_int_equal(vsh_render(&view, opaque_slice, &view, ws, ws_bytes + img_bytes, (uint8_t *)ws + ws_bytes,
                                img_bytes, &stats), VSH_ERR_RANGE);
    assert_true(intact(ws, ws_bytes + img_bytes));
    assert_int_equal(vsh_render(&view, opaque_slice, &view, ws, ws_bytes, img, img_bytes, &stats), VSH_OK);
    free(ws);
    free(img);
}

static void test_render_shade_voxels(void **state)
{
    size_t tb, mb;
    vsh_q14 *tables = fx_tables(VSH_LAYOUT_QUARTER, &tb);
    const vsh_material mat[1] = {{3277, 29491, 240, 230, 210, 255}};
    uint32_t *materials = fx_material_table(mat, 1, &mb);
    vsh_shader sh;
    uint32_t vox[NV], rgba[NV];
    vsh_render_source src, b;
    size_t i;
    (void)state;
    fx_shader(&sh, VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, tables, tb, NULL, materials, mb, 1, VSH_ONE_SIDED);
    assert_int_equal(vsh_shader_set_light(&sh, fx_light(30, 40)), VSH_OK);
    for (i = 0; i < NV; ++i)
        vox[i] = (uint32_t)(i * 2654435761u) & 0x00FFFFFFu;
    memset(&src, 0, sizeof src);
    src.voxels = vox;
    src.nx = NX; src.ny = NY; src.nz = NZ;
    src.shader = &sh;
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_render_shade_voxels(NULL, VSH_AXIS_Z, 0, rgba));
    assert_int_equal(vsh_render_shade_voxels(&src, VSH_AXIS_Z, 0, NULL), VSH_ERR_NULL);
    b = src; b.voxels = NULL;
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_render_shade_voxels(&b, VSH_AXIS_Z, 0, rgba));
    b = src; b.shader = NULL;
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_render_shade_voxels(&b, VSH_AXIS_Z, 0, rgba));
    b = src; b.ny = 0;
    BAD(VSH_ERR_RANGE, rgba, sizeof rgba, vsh_render_shade_voxels(&b, VSH_AXIS_Y, 0, rgba));
    BAD(VSH_ERR_RANGE, rgba, sizeof rgba, vsh_render_shade_voxels(&src, (vsh_axis)3, 0, rgba));
    BAD(VSH_ERR_RANGE, rgba, sizeof rgba, vsh_render_shade_voxels(&src, VSH_AXIS_X, NX, rgba));
    BAD(VSH_ERR_RANGE, rgba, sizeof rgba, vsh_render_shade_voxels(&src, VSH_AXIS_Y, NY, rgba));
    BAD(VSH_ERR_RANGE, rgba, sizeof rgba, vsh_render_shade_voxels(&src, VSH_AXIS_Z, NZ, rgba));
    assert_int_equal(vsh_render_shade_voxels(&src, VSH_AXIS_X, NX - 1u, rgba), VSH_OK);
    free(tables);
    free(materials);
}

/* ---- rle.h: the run-length volume and its renderer ------------------------------------- */

static void test_rle(void **state)
{
    size_t tb, mb, bytes = 0, bound = 0, ws = 0, ib = 0;
    vsh_q14 *tables = fx_tables(VSH_LAYOUT_QUARTER, &tb);
    const vsh_material mat[1] = {{3277, 29491, 240, 230, 210, 255}};
    uint32_t *materials = fx_material_table(mat, 1, &mb);
    vsh_shader sh;
    uint32_t vox[NV], rgba[NV], mem[512], work[2048];
    uint8_t opacity[256], image[8 * 8 * 3];
    vsh_rle_volume rle, out;
    vsh_rle_stats st;
    vsh_render_params p;
    vsh_render_view view;
    size_t i;
    (void)state;
    fx_shader(&sh, VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, tables, tb, NULL, materials, mb, 1, VSH_ONE_SIDED);
    assert_int_equal(vsh_shader_set_light(&sh, fx_light(30, 40)), VSH_OK);
    for (i = 0; i < NV; ++i)
        vox[i] = (uint32_t)(i * 2654435761u) & 0x00FFFFFFu;
    for (i = 0; i < 256u; ++i)
        opacity[i] = (uint8_t)(i & 1u ? 200u : 0u);
    assert_int_equal(vsh_rle_measure(vox, NV, NX, NY, NZ, opacity, 1, VSH_RLE_BOTH, &bytes), VSH_OK);
    assert_int_equal(vsh_rle_bound(NX, NY, NZ, VSH_RLE_BOTH, &bound), VSH_OK);
    assert_true(bytes <= bound && bound <= sizeof mem);
    BAD(VSH_ERR_NULL, &bytes, sizeof bytes, vsh_rle_measure(NULL, NV, NX, NY, NZ, opacity, 1, VSH_RLE_BOTH, &bytes));
    BAD(VSH_ERR_RANGE, &bytes, sizeof bytes, vsh_rle_measure(vox, NV, NX, NY, NZ, opacity, 0, VSH_RLE_BOTH, &bytes));
    BAD(VSH_ERR_RANGE, &bytes, sizeof bytes, vsh_rle_measure(vox, NV, NX, 0, NZ, opacity, 1, VSH_RLE_BOTH, &bytes));
    BAD(VSH_ERR_SIZE, &bytes, sizeof bytes, vsh_rle_measure(vox, NV - 1u, NX, NY, NZ, opacity, 1, VSH_RLE_BOTH, &bytes));
    BAD(VSH_ERR_RANGE, &bound, sizeof bound, vsh_rle_bound(NX, NY, NZ, 8u, &bound));
    BAD(VSH_ERR_OVERFLOW, &bound, sizeof bound, vsh_rle_bound(4096, 4096, 4096, VSH_RLE_BOTH, &bound));
    {
        uint32_t copy = 0;
        BAD(VSH_ERR_NULL, &copy, sizeof copy, vsh_rle_copy_for_axis(VSH_AXIS_X, VSH_RLE_ALL, NULL));
        BAD(VSH_ERR_RANGE, &copy, sizeof copy, vsh_rle_copy_for_axis((vsh_axis)3, VSH_RLE_ALL, &copy));
        BAD(VSH_ERR_RANGE, &copy, sizeof copy, vsh_rle_copy_for_axis(VSH_AXIS_Z, 0u, &copy));
        BAD(VSH_ERR_RANGE, &copy, sizeof copy, vsh_rle_copy_for_axis(VSH_AXIS_Z, VSH_RLE_X_RUNS | 8u, &copy));
        BAD(VSH_ERR_RANGE, &copy, sizeof copy, vsh_rle_copy_for_axis(VSH_AXIS_X, VSH_RLE_X_RUNS, &copy));
        assert_int_equal(vsh_rle_copy_for_axis(VSH_AXIS_Y, VSH_RLE_BOTH, &copy), VSH_OK);
        assert_int_equal(copy, VSH_RLE_X_RUNS);
    }
    bytes = 0;
    assert_int_equal(vsh_rle_measure(vox, NV, NX, NY, NZ, opacity, 1, VSH_RLE_BOTH, &bytes), VSH_OK);
    BAD(VSH_ERR_SIZE, &out, sizeof out, vsh_rle_build(&out, vox, NV, NX, NY, NZ, opacity, 1, VSH_RLE_BOTH, mem, bytes - 1u));
    BAD(VSH_ERR_ALIGN, &out, sizeof out,
        vsh_rle_build(&out, vox, NV, NX, NY, NZ, opacity, 1, VSH_RLE_BOTH, tu_offset(mem, 2), bytes));
    BAD(VSH_ERR_RANGE, &out, sizeof out, vsh_rle_build(&out, vox, NV, NX, NY, NZ, opacity, 1, VSH_RLE_BOTH, vox, bytes));
    BAD(VSH_ERR_NULL, &out, sizeof out, vsh_rle_build(&out, vox, NV, NX, NY, NZ, NULL, 1, VSH_RLE_BOTH, mem, bytes));
    assert_int_equal(vsh_rle_build(&rle, vox, NV, NX, NY, NZ, opacity, 1, VSH_RLE_BOTH, mem, sizeof mem), VSH_OK);

    memset(&p, 0, sizeof p);
    p.nx = NX; p.ny = NY; p.nz = NZ;
    p.spacing[0] = p.spacing[1] = p.spacing[2] = 1;
    p.dir[0] = 1; p.dir[1] = 2; p.dir[2] = 3;
    p.up[1] = 1;
    p.width = p.height = 8;
    p.ert_threshold = VSH_RENDER_ERT_DEFAULT;
    assert_int_equal(vsh_render_view_init(&view, &p), VSH_OK);
    assert_int_equal(vsh_render_rle_workspace_size(&view, &ws), VSH_OK);
    assert_int_equal(vsh_render_image_size(&view, &ib), VSH_OK);
    assert_true(ws <= sizeof work && ib == sizeof image);
    BAD(VSH_ERR_NULL, &bound, sizeof bound, vsh_render_rle_workspace_size(NULL, &bound));
    BAD(VSH_ERR_SIZE, image, sizeof image,
        vsh_render_rle(&view, &rle, vsh_rle_span_shader, &sh, work, ws, image, sizeof image - 1u, &st));
    BAD(VSH_ERR_SIZE, image, sizeof image,
        vsh_render_rle(&view, &rle, vsh_rle_span_shader, &sh, work, ws - 1u, image, sizeof image, &st));
    BAD(VSH_ERR_ALIGN, image, sizeof image,
        vsh_render_rle(&view, &rle, vsh_rle_span_shader, &sh, tu_offset(work, 2), ws, image, sizeof image, &st));
    BAD(VSH_ERR_NULL, image, sizeof image,
        vsh_render_rle(&view, NULL, vsh_rle_span_shader, &sh, work, ws, image, sizeof image, &st));
    BAD(VSH_ERR_RANGE, image, sizeof image,
        vsh_render_rle(&view, &rle, vsh_rle_span_shader, &sh, work, ws, (uint8_t *)work, sizeof image, &st));
    out = rle;
    out.nx = NX + 1u;
    BAD(VSH_ERR_RANGE, &st, sizeof st, vsh_render_rle_composite(&view, &out, vsh_rle_span_shader, &sh, work, ws, &st));
    assert_int_equal(vsh_render_rle(&view, &rle, vsh_rle_span_shader, &sh, work, ws, image, sizeof image, &st), VSH_OK);
    assert_true(st.shaded > 0u);
    /* the span functions: vsh_shade's and vsh_plan_shade's statuses */
    assert_int_equal(vsh_rle_span_shader(&sh, 0, vox, rgba, NV), VSH_OK);
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_rle_span_shader(NULL, 0, vox, rgba, NV));
    BAD(VSH_ERR_NULL, rgba, sizeof rgba, vsh_rle_span_plan(NULL, 0, vox, rgba, NV));
    free(tables);
    free(materials);
}

/* ---- voxel.h: total functions (shifts and masks; every input valid) ---------------------- */

static void test_voxel_words(void **state)
{
    const uint32_t w = vsh_voxel_pack(0x1FF, 0x2FE, 0x3FD, 0x4FC); /* high bits dropped */
    const uint32_t c = vsh_rgba_pack(0x101, 0x202, 0x303, 0x404);
    (void)state;
    assert_int_equal(w, 0xFFFEFDFCu);
    assert_int_equal(vsh_voxel_material(w), 0xFF);
    assert_int_equal(vsh_voxel_magnitude(w), 0xFE);
    assert_int_equal(vsh_voxel_phi(w), 0xFD);
    assert_int_equal(vsh_voxel_theta(w), 0xFC);
    assert_int_equal(vsh_voxel_normal_code(w), 0xFDFC);
    assert_int_equal(c, 0x04030201u);
    assert_int_equal(vsh_rgba_r(c), 1);
    assert_int_equal(vsh_rgba_g(c), 2);
    assert_int_equal(vsh_rgba_b(c), 3);
    assert_int_equal(vsh_rgba_a(c), 4);
}

/* ---- transfer.h ---------------------------------------------------------------------------- */

static void test_transfer(void **state)
{
    const vsh_tf_point ramp[] = {{10, 0}, {20, 32768}};
    const vsh_tf_point unsorted[] = {{20, 0}, {10, 32768}};
    const vsh_tf_colour_point colour[] = {{0, 0, 0, 0}, {255, 255, 128, 1}};
    const uint8_t alpha[3] = {0, 128, 255};
    static uint8_t map[256], table[4 * 256];
    static vsh_tf_class mats[256];
    vsh_uq15 level;
    uint8_t rgb[3];
    size_t n;
    (void)state;
    BAD(VSH_ERR_NULL, &level, sizeof level, vsh_tf_eval(NULL, 2, 0, &level));
    assert_int_equal(vsh_tf_eval(ramp, 2, 0, NULL), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, &level, sizeof level, vsh_tf_eval(ramp, 0, 0, &level));
    BAD(VSH_ERR_RANGE, &level, sizeof level, vsh_tf_eval(unsorted, 2, 0, &level));
    BAD(VSH_ERR_RANGE, &level, sizeof level, vsh_tf_eval(ramp, 2, VSH_TF_VALUE_MIN - 1, &level));
    assert_int_equal(vsh_tf_eval(ramp, 2, 15, &level), VSH_OK);
    assert_int_equal(level, 16384);

    BAD(VSH_ERR_NULL, rgb, sizeof rgb, vsh_tf_colour_eval(NULL, 2, 0, rgb));
    assert_int_equal(vsh_tf_colour_eval(colour, 2, 0, NULL), VSH_ERR_NULL);
    BAD(VSH_ERR_RANGE, rgb, sizeof rgb, vsh_tf_colour_eval(colour, VSH_TF_MAX_POINTS + 1u, 0, rgb));
    BAD(VSH_ERR_RANGE, rgb, sizeof rgb, vsh_tf_colour_eval(colour, 2, VSH_TF_VALUE_MAX + 1, rgb));
    assert_int_equal(vsh_tf_colour_eval(colour, 2, 255, rgb), VSH_OK);
    assert_int_equal(rgb[1], 128);

    BAD(VSH_ERR_NULL, map, sizeof map, vsh_tf_classify(NULL, 2, NULL, 0, VSH_SCALAR_U8, 0, map, 256, mats, 256));
    BAD(VSH_ERR_NULL, mats, sizeof mats, vsh_tf_classify(ramp, 2, NULL, 2, VSH_SCALAR_U8, 0, map, 256, mats, 256));
    BAD(VSH_ERR_RANGE, map, sizeof map, vsh_tf_classify(unsorted, 2, colour, 2, VSH_SCALAR_U8, 0, map, 256, mats, 256));
    BAD(VSH_ERR_RANGE, map, sizeof map, vsh_tf_classify(ramp, 2, colour, 2, VSH_SCALAR_U8, 0, map, 256, mats, 1));
    BAD(VSH_ERR_RANGE, map, sizeof map, vsh_tf_classify(ramp, 2, colour, 2, (vsh_scalar)0, 0, map, 256, mats, 256));
    BAD(VSH_ERR_SIZE, map, sizeof map, vsh_tf_classify(ramp, 2, colour, 2, VSH_SCALAR_U8, 0, map, 255, mats, 256));
    assert_int_equal(vsh_tf_classify(ramp, 2, colour, 2, VSH_SCALAR_U8, 0, map, 256, mats, 256), VSH_OK);
    assert_int_equal(mats[map[255]].a, 255);
    assert_int_equal(mats[map[0]].a, 0);

    BAD(VSH_ERR_NULL, &n, sizeof n, vsh_tf_opacity_table_size(3, NULL));
    BAD(VSH_ERR_RANGE, &n, sizeof n, vsh_tf_opacity_table_size(0, &n));
    assert_int_equal(vsh_tf_opacity_table_size(3, &n), VSH_OK);
    assert_int_equal(n, 4u * 256u);
    BAD(VSH_ERR_NULL, table, sizeof table, vsh_tf_opacity_table(NULL, 3, NULL, 0, table, sizeof table));
    BAD(VSH_ERR_NULL, table, sizeof table, vsh_tf_opacity_table(alpha, 3, NULL, 2, table, sizeof table));
    BAD(VSH_ERR_RANGE, table, sizeof table, vsh_tf_opacity_table(alpha, 257, NULL, 0, table, sizeof table));
    BAD(VSH_ERR_RANGE, table, sizeof table, vsh_tf_opacity_table(alpha, 3, unsorted, 2, table, sizeof table));
    BAD(VSH_ERR_SIZE, table, sizeof table, vsh_tf_opacity_table(alpha, 3, ramp, 2, table, sizeof table - 1u));
    assert_int_equal(vsh_tf_opacity_table(alpha, 3, ramp, 2, table, sizeof table), VSH_OK);
    assert_int_equal(table[2 * 256 + 15], 128);
    assert_int_equal(table[3 * 256 + 100], 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_status_and_tables),
        cmocka_unit_test(test_light),
        cmocka_unit_test(test_materials),
        cmocka_unit_test(test_trad),
        cmocka_unit_test(test_normalize),
        cmocka_unit_test(test_trad_float),
        cmocka_unit_test(test_shader),
        cmocka_unit_test(test_nvol),
        cmocka_unit_test(test_plan),
        cmocka_unit_test(test_render),
        cmocka_unit_test(test_render_shade_voxels),
        cmocka_unit_test(test_rle),
        cmocka_unit_test(test_voxel_words),
        cmocka_unit_test(test_transfer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
