/* test_tuned.c - the tuned table kernels (VSH_OPT_TUNED) bit for bit against the reference loops vsh_kernel_*_ref. */
#include "support/fixture.h"
#include "support/testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "volshade.h"

#define NV 65536u
#define SENTINEL 0xDEADBEEFu

typedef void (*kernel_fn)(const vsh_shader *, const uint32_t *, uint32_t *, size_t);

/* 5 materials: 8 table rows, so material bytes 5..255 hit padding rows and the mask. */
static const vsh_material mats[] = {
    {0, 32768, 255, 128, 1, 10},       {32768, 0, 255, 7, 0, 200},       {16384, 16384, 255, 255, 255, 255},
    {20000, 20000, 255, 37, 200, 1},   {9000, 20000, 17, 250, 99, 128},
};
#define NM 5u

/* Both poles, both sides of the theta seam, the equator, and a few in between. */
static const uint32_t lights[][2] = {{0, 0}, {0, 255}, {255, 0}, {255, 255}, {128, 0}, {127, 255},
                                     {64, 1}, {200, 128}, {1, 254}, {33, 77}};
#define NL (sizeof lights / sizeof lights[0])

enum { K_PAPER768, K_PAPER128, K_QUARTER, K_LUT, K_LUT_LEVELS, NK };
static const char *const knames[NK] = {"paper768", "paper128", "quarter", "lut", "lut+levels"};
static const kernel_fn tuned[NK] = {vsh_kernel_paper768, vsh_kernel_paper128, vsh_kernel_quarter, vsh_kernel_lut,
                                    vsh_kernel_lut};
static const kernel_fn reference[NK] = {vsh_kernel_paper768_ref, vsh_kernel_paper128_ref, vsh_kernel_quarter_ref,
                                        vsh_kernel_lut_ref, vsh_kernel_lut_ref};

static struct {
    vsh_q14 *tables[4]; /* by vsh_layout 1..3 */
    uint32_t *materials;
    size_t material_bytes;
    vsh_q14 *lut;
    uint16_t *levels;
    uint32_t *voxels; /* every normal code, materials 0..255, magnitude 0 on every 5th (code 0 under VSH_OPT_ZERO_CODE) */
    uint32_t *ref, *out;
} g;

static const vsh_layout layout_of[NK] = {VSH_LAYOUT_PAPER768, VSH_LAYOUT_PAPER128, VSH_LAYOUT_QUARTER,
                                         VSH_LAYOUT_QUARTER, VSH_LAYOUT_PAPER768};

static int setup(void **state)
{
    vsh_layout l;
    uint32_t i;
    (void)state;
    for (l = VSH_LAYOUT_PAPER768; l <= VSH_LAYOUT_QUARTER; l = (vsh_layout)(l + 1)) {
        size_t bytes = fx_tables_size(l);
        g.tables[l] = tu_alloc(bytes);
        if (vsh_tables_build(l, g.tables[l], bytes) != VSH_OK)
            return -1;
    }
    g.material_bytes = fx_material_table_size(NM);
    g.materials = tu_alloc(g.material_bytes);
    if (vsh_material_table_build(mats, NM, g.materials, g.material_bytes) != VSH_OK)
        return -1;
    g.lut = tu_alloc(VSH_LUT_BYTES);
    g.levels = tu_alloc(VSH_LUT_LEVELS_BYTES);
    g.voxels = tu_alloc(NV * 4u);
    g.ref = tu_alloc(NV * 4u);
    g.out = tu_alloc((NV + 8u) * 4u);
    for (i = 0; i < NV; ++i) {
        uint32_t magnitude = i % 5u == 0u ? 0u : 1u + (i * 37u) % 255u;
        /* VSH_OPT_ZERO_CODE = 1: only the words the encoder can write (a zero
         * gradient has code 0, a gradient never); test_zero_code.c covers every
         * code with a gradient */
        uint32_t code = VSH_OPT_ZERO_CODE && magnitude == 0u ? 0u : i;
        g.voxels[i] = ((i * 7u + (i >> 8)) & 255u) << 24 | magnitude << 16 | code;
    }
    return 0;
}

static void make_shader(vsh_shader *sh, int k, vsh_sides sides, uint32_t phi, uint32_t theta)
{
    vsh_shader_config c;
    vsh_light light;
    memset(&c, 0, sizeof c);
    c.kernel = k >= K_LUT ? VSH_KERNEL_LUT : (vsh_kernel)(k + 1);
    c.layout = layout_of[k];
    c.tables = g.tables[c.layout];
    c.table_bytes = fx_tables_size(c.layout);
    c.lut = g.lut;
    c.lut_bytes = VSH_LUT_BYTES;
    c.materials = g.materials;
    c.material_bytes = g.material_bytes;
    c.n_materials = NM;
    c.sides = sides;
    assert_int_equal(vsh_shader_init(sh, &c), VSH_OK);
    if (k == K_LUT_LEVELS)
        assert_int_equal(vsh_shader_attach_lut_levels(sh, g.levels, VSH_LUT_LEVELS_BYTES), VSH_OK);
    assert_int_equal(vsh_light_from_codes(phi, theta, &light), VSH_OK);
    assert_int_equal(vsh_shader_set_light(sh, light), VSH_OK);
}

static void expect_same(const uint32_t *ref, const uint32_t *out, size_t n, const char *what)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (ref[i] != out[i]) {
            char msg[200];
            snprintf(msg, sizeof msg, "%s: voxel %zu (word 0x%08x): reference 0x%08x, tuned 0x%08x", what, i,
                     (unsigned)g.voxels[i], (unsigned)ref[i], (unsigned)out[i]);
            fail_msg("%s", msg);
        }
}

/* All 65,536 codes x every light x both sides, one call over the whole array. */
static void test_every_code(void **state)
{
    int k, sd;
    size_t l;
    (void)state;
    for (k = 0; k < NK; ++k)
        for (sd = 0; sd < 2; ++sd)
            for (l = 0; l < NL; ++l) {
                vsh_shader sh;
                char what[96];
                make_shader(&sh, k, sd ? VSH_TWO_SIDED : VSH_ONE_SIDED, lights[l][0], lights[l][1]);
                reference[k](&sh, g.voxels, g.ref, NV);
                memset(g.out, 0, NV * 4u);
                tuned[k](&sh, g.voxels, g.out, NV);
                snprintf(what, sizeof what, "%s %s-sided light (%u, %u)", knames[k], sd ? "two" : "one",
                         (unsigned)lights[l][0], (unsigned)lights[l][1]);
                expect_same(g.ref, g.out, NV, what);
            }
}

/* Span lengths 0..17 (every unroll remainder) from unaligned starts; nothing
 * outside the span is written. */
static void test_spans(void **state)
{
    int k, sd;
    (void)state;
    for (k = 0; k < NK; ++k)
        for (sd = 0; sd < 2; ++sd) {
            vsh_shader sh;
            size_t start, len, i;
            make_shader(&sh, k, sd ? VSH_TWO_SIDED : VSH_ONE_SIDED, 33, 77);
            reference[k](&sh, g.voxels, g.ref, NV);
            for (start = 0; start < 40000u; start += 4099u)
                for (len = 0; len <= 17u; ++len) {
                    char what[96];
                    for (i = 0; i < len + 2u; ++i)
                        g.out[i] = SENTINEL;
                    tuned[k](&sh, g.voxels + start, g.out + 1, len);
                    snprintf(what, sizeof what, "%s %s-sided span %zu+%zu", knames[k], sd ? "two" : "one", start, len);
                    expect_same(g.ref + start, g.out + 1, len, what);
                    assert_int_equal(g.out[0], SENTINEL);
                    assert_int_equal(g.out[len + 1u], SENTINEL);
                }
        }
}

/* Tables whose F + G pass 2^14 (any entries within |E| <= 2^14): the tuned
 * tail's clamp must give the reference's bits too.  Pseudo-random entries. */
static void test_saturating_tables(void **state)
{
    vsh_q14 *real[4];
    vsh_layout l;
    uint32_t seed = 12345u;
    int k, sd;
    (void)state;
    memcpy(real, g.tables, sizeof real);
    for (l = VSH_LAYOUT_PAPER768; l <= VSH_LAYOUT_QUARTER; l = (vsh_layout)(l + 1)) {
        size_t i, n = fx_tables_size(l) / 2u;
        g.tables[l] = tu_alloc(n * 2u);
        for (i = 0; i < n; ++i) {
            seed = seed * 1664525u + 1013904223u;
            g.tables[l][i] = (vsh_q14)((int32_t)((seed >> 8) % 32769u) - 16384);
        }
        g.tables[l][0] = 16384;
        g.tables[l][1] = -16384;
    }
    for (k = 0; k < NK; ++k)
        for (sd = 0; sd < 2; ++sd) {
            size_t li;
            for (li = 0; li < NL; li += 3u) {
                vsh_shader sh;
                char what[96];
                make_shader(&sh, k, sd ? VSH_TWO_SIDED : VSH_ONE_SIDED, lights[li][0], lights[li][1]);
                reference[k](&sh, g.voxels, g.ref, NV);
                tuned[k](&sh, g.voxels, g.out, NV);
                snprintf(what, sizeof what, "%s %s-sided, random tables", knames[k], sd ? "two" : "one");
                expect_same(g.ref, g.out, NV, what);
            }
        }
    for (l = VSH_LAYOUT_PAPER768; l <= VSH_LAYOUT_QUARTER; l = (vsh_layout)(l + 1))
        free(g.tables[l]);
    memcpy(g.tables, real, sizeof real);
}

/* The level table follows the light; attaching checks its buffer. */
static void test_levels_follow_light(void **state)
{
    vsh_shader sh, plain;
    vsh_light light;
    (void)state;
    make_shader(&sh, K_LUT_LEVELS, VSH_ONE_SIDED, 0, 0);
    assert_int_equal(vsh_light_from_codes(150, 3, &light), VSH_OK);
    assert_int_equal(vsh_shader_set_light(&sh, light), VSH_OK);
    vsh_kernel_lut_ref(&sh, g.voxels, g.ref, NV);
    vsh_kernel_lut(&sh, g.voxels, g.out, NV);
    expect_same(g.ref, g.out, NV, "lut+levels after a light move");
    /* detached: the tuned kernel reads the LUT again */
    assert_int_equal(vsh_shader_attach_lut_levels(&sh, NULL, 0), VSH_OK);
    vsh_kernel_lut(&sh, g.voxels, g.out, NV);
    expect_same(g.ref, g.out, NV, "lut after detaching");
    /* attached after the light was set: filled at once */
    memset(g.levels, 0xFF, VSH_LUT_LEVELS_BYTES);
    assert_int_equal(vsh_shader_attach_lut_levels(&sh, g.levels, VSH_LUT_LEVELS_BYTES), VSH_OK);
    vsh_kernel_lut(&sh, g.voxels, g.out, NV);
    expect_same(g.ref, g.out, NV, "lut+levels attached late");
    assert_int_equal(vsh_shader_attach_lut_levels(NULL, g.levels, VSH_LUT_LEVELS_BYTES), VSH_ERR_NULL);
    assert_int_equal(vsh_shader_attach_lut_levels(&sh, g.levels, VSH_LUT_LEVELS_BYTES - 2u), VSH_ERR_SIZE);
    assert_int_equal(vsh_shader_attach_lut_levels(&sh, (uint16_t *)(void *)((char *)g.levels + 1),
                                                  VSH_LUT_LEVELS_BYTES), VSH_ERR_ALIGN);
    make_shader(&plain, K_QUARTER, VSH_ONE_SIDED, 0, 0);
    assert_int_equal(vsh_shader_attach_lut_levels(&plain, g.levels, VSH_LUT_LEVELS_BYTES), VSH_ERR_RANGE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_code),
        cmocka_unit_test(test_spans),
        cmocka_unit_test(test_saturating_tables),
        cmocka_unit_test(test_levels_follow_light),
    };
    return cmocka_run_group_tests(tests, setup, NULL);
}
