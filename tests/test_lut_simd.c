/* test_lut_simd.c - the LUT kernel's SSE2 / AVX2 loops (src/host/kernel_lut_x86.c) word for word against a scalar oracle and vsh_kernel_lut_ref.
 *
 * Exit status: 0 every loop tested and passed; 1 a failure; 77 (the automake
 * skip, reported as SKIPPED by tests/run_tests.sh) when a part could not run
 * here and nothing that ran failed - the whole test on a host that is not
 * x86-64, the AVX2 loop alone on a CPU without AVX2 (or with
 * VSH_TEST_PRETEND_NO_AVX2=1 in the environment, which checks that path on
 * an AVX2 machine).  A skip prints one "SKIPPED: " line saying what did not
 * run and why. */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include "support/fixture.h"
#include "support/testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "volshade.h"
#include "../src/host/kernel_lut_x86.h"

#define EXIT_SKIP 77 /* the automake convention: tests/run_tests.sh reports it as SKIPPED */

#if defined(VSHI_HAVE_LUT_X86)
#include <sys/mman.h>
#include <unistd.h>

#define NV 65536u
#define SENTINEL 0xDEADBEEFu

typedef void (*kernel_fn)(const vsh_shader *, const uint32_t *, uint32_t *, size_t);

/* Both poles, both sides of the theta seam, the equator, and a few in between. */
static const uint32_t lights[][2] = {{0, 0}, {0, 255}, {255, 0}, {255, 255}, {128, 0}, {127, 255},
                                     {64, 1}, {200, 128}, {1, 254}, {33, 77}};
#define NL (sizeof lights / sizeof lights[0])

/* Input sets: every code (A), every material x edge codes x edge magnitudes (B), random words (C). */
enum { SET_CODES, SET_MATERIALS, SET_RANDOM, NSETS };
static const char *const set_names[NSETS] = {"every code", "every material", "random words"};

static struct {
    vsh_q14 *tables;
    size_t table_bytes;
    uint32_t *materials[2]; /* 5 materials (8 rows, so the mask folds bytes 5..255), 256 materials */
    size_t material_bytes[2];
    uint32_t n_materials[2];
    vsh_q14 *lut;     /* exactly VSH_LUT_BYTES between two inaccessible pages */
    uint16_t *levels; /* the same for VSH_LUT_LEVELS_BYTES */
    unsigned char *maps[2];
    size_t map_bytes;
    uint32_t *in[NSETS];
    size_t n[NSETS];
    uint32_t *ref, *out;
} g;

/* `bytes` (a whole number of pages) with a PROT_NONE page on each side: a read past either end faults. */
static void *guarded(size_t bytes, unsigned char **map, size_t *map_bytes)
{
    const size_t page = (size_t)sysconf(_SC_PAGESIZE);
    unsigned char *m;
    if (bytes % page != 0u)
        return NULL;
    *map_bytes = bytes + 2u * page;
    m = mmap(NULL, *map_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED)
        return NULL;
    if (mprotect(m, page, PROT_NONE) != 0 || mprotect(m + page + bytes, page, PROT_NONE) != 0)
        return NULL;
    *map = m;
    return m + page;
}

/* The words the encoder can write.  Under VSH_OPT_ZERO_CODE (options.h) normal
 * code 0 and magnitude 0 come together, as the zero gradient, and the level
 * table's entry 0 is level 0; a word with only one of the two is outside the
 * format, and the reference loop (which reads the LUT) and the level table
 * may shade it differently.  Without the option every word is in it. */
static uint32_t encodable(uint32_t w)
{
#if VSH_OPT_ZERO_CODE
    if (vsh_voxel_magnitude(w) == 0u || (w & 0xFFFFu) == 0u)
        return w & 0xFF000000u;
#endif
    return w;
}

static int setup(void **state)
{
    static const vsh_material five[] = {
        {0, 32768, 255, 128, 1, 10},     {32768, 0, 255, 7, 0, 200},      {16384, 16384, 255, 255, 255, 255},
        {20000, 20000, 255, 37, 200, 1}, {9000, 20000, 17, 250, 99, 128},
    };
    static const uint32_t edge_codes[] = {0x0000u, 0x0001u, 0x00FFu, 0x0100u, 0x7FFFu, 0x8000u,
                                          0xFF00u, 0xFFFDu, 0xFFFEu, 0xFFFFu};
    static const uint32_t edge_magnitudes[] = {0u, 1u, 128u, 255u};
    vsh_material many[256];
    tu_rng r;
    uint32_t i, m, c, k;
    (void)state;
    tu_seed(&r, 19u);
    g.table_bytes = fx_tables_size(VSH_LAYOUT_QUARTER);
    g.tables = tu_alloc(g.table_bytes);
    if (vsh_tables_build(VSH_LAYOUT_QUARTER, g.tables, g.table_bytes) != VSH_OK)
        return -1;
    for (i = 0; i < 256u; ++i) {
        many[i].ka = (vsh_uq15)tu_below(&r, 32769u);
        many[i].kd = (vsh_uq15)tu_below(&r, 32769u);
        many[i].r = (uint8_t)tu_below(&r, 256u);
        many[i].g = (uint8_t)tu_below(&r, 256u);
        many[i].b = (uint8_t)tu_below(&r, 256u);
        many[i].a = (uint8_t)i;
    }
    g.n_materials[0] = 5u;
    g.n_materials[1] = 256u;
    for (k = 0; k < 2u; ++k) {
        g.material_bytes[k] = fx_material_table_size(g.n_materials[k]);
        g.materials[k] = tu_alloc(g.material_bytes[k]);
        if (vsh_material_table_build(k == 0u ? five : many, g.n_materials[k], g.materials[k], g.material_bytes[k]) !=
            VSH_OK)
            return -1;
    }
    g.lut = guarded(VSH_LUT_BYTES, &g.maps[0], &g.map_bytes);
    g.levels = guarded(VSH_LUT_LEVELS_BYTES, &g.maps[1], &g.map_bytes);
    if (g.lut == NULL || g.levels == NULL)
        return -1;

    /* A: every normal code once; material bytes 0..255 spread over them; magnitude 0 on every 5th */
    g.n[SET_CODES] = NV;
    g.in[SET_CODES] = tu_alloc(NV * 4u);
    for (i = 0; i < NV; ++i) {
        const uint32_t magnitude = i % 5u == 0u ? 0u : 1u + (i * 37u) % 255u;
        g.in[SET_CODES][i] = encodable(((i * 7u + (i >> 8)) & 255u) << 24 | magnitude << 16 | i);
    }
    /* B: every material byte x the edge codes x the edge magnitudes */
    g.n[SET_MATERIALS] = 256u * (sizeof edge_codes / sizeof edge_codes[0]) * 4u;
    g.in[SET_MATERIALS] = tu_alloc(g.n[SET_MATERIALS] * 4u);
    i = 0;
    for (m = 0; m < 256u; ++m)
        for (c = 0; c < sizeof edge_codes / sizeof edge_codes[0]; ++c)
            for (k = 0; k < 4u; ++k)
                g.in[SET_MATERIALS][i++] =
                    encodable(vsh_voxel_pack(m, edge_magnitudes[k], edge_codes[c] >> 8, edge_codes[c] & 255u));
    /* C: random 32-bit words (every field at random, magnitude 0 about once in 256) */
    g.n[SET_RANDOM] = NV;
    g.in[SET_RANDOM] = tu_alloc(NV * 4u);
    for (i = 0; i < NV; ++i)
        g.in[SET_RANDOM][i] = encodable((uint32_t)tu_next(&r));

    g.ref = tu_alloc((NV + 2u) * 4u);
    g.out = tu_alloc((NV + 2u) * 4u);
    return 0;
}

static int teardown(void **state)
{
    unsigned k;
    (void)state;
    for (k = 0; k < 2u; ++k)
        if (g.maps[k] != NULL)
            munmap(g.maps[k], g.map_bytes);
    return 0;
}

/* A LUT shader over the guarded LUT, with or without the guarded level table, its light set. */
static void make_shader(vsh_shader *sh, unsigned mt, vsh_sides sides, int levels, uint32_t phi, uint32_t theta)
{
    fx_shader(sh, VSH_KERNEL_LUT, VSH_LAYOUT_QUARTER, g.tables, g.table_bytes, g.lut, g.materials[mt],
              g.material_bytes[mt], g.n_materials[mt], sides);
    if (levels)
        assert_int_equal(vsh_shader_attach_lut_levels(sh, g.levels, VSH_LUT_LEVELS_BYTES), VSH_OK);
    assert_int_equal(vsh_shader_set_light(sh, fx_light(phi, theta)), VSH_OK);
}

/* The scalar oracle, shade.h's contract voxel by voxel from the shader's own tables: with a level
 * table its byte offset (0 for magnitude 0) into the material row; without, the LUT's N.L clamped,
 * sided, 0 for magnitude 0, rounded to a level.  Independent of the library's kernels, so it stays
 * a check when vsh_kernel_lut itself calls the SIMD loop. */
static void oracle(const vsh_shader *sh, const uint32_t *in, uint32_t *out, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) {
        const uint32_t w = in[i], code = w & 0xFFFFu, row = vsh_voxel_material(w) & sh->material_mask;
        uint32_t level = 0;
        if (vsh_voxel_magnitude(w) != 0u)
            level = sh->lut_levels != NULL ? sh->lut_levels[code] / 4u
                                           : fx_level(fx_sided(fx_clamp_q14(sh->lut[code]), sh->sides));
        out[i] = sh->materials[row * VSH_MATERIAL_ROW_WORDS + level];
    }
}

static void expect_same(const uint32_t *in, const uint32_t *ref, const uint32_t *out, size_t n, const char *path,
                        const char *what)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (ref[i] != out[i])
            fail_msg("%s, %s: voxel %zu (word 0x%08x): expected 0x%08x, got 0x%08x", path, what, i, (unsigned)in[i],
                     (unsigned)ref[i], (unsigned)out[i]);
}

/* Whole sets, then spans of 0..33 voxels from unaligned starts with guard words around the output.
 * Against the oracle; with the library's own tables (not random ones) also against the scalar
 * reference loop vsh_kernel_lut_ref, which reads the LUT only. */
static void compare(const vsh_shader *sh, kernel_fn fn, const char *path, const char *what, int spans, int real)
{
    char label[160];
    size_t s, start, len;
    for (s = 0; s < NSETS; ++s) {
        oracle(sh, g.in[s], g.ref, g.n[s]);
        if (real) {
            vsh_kernel_lut_ref(sh, g.in[s], g.out, g.n[s]);
            snprintf(label, sizeof label, "%s, %s: the oracle against vsh_kernel_lut_ref", what, set_names[s]);
            expect_same(g.in[s], g.ref, g.out, g.n[s], "scalar", label);
        }
        memset(g.out, 0, g.n[s] * 4u);
        fn(sh, g.in[s], g.out, g.n[s]);
        snprintf(label, sizeof label, "%s, %s", what, set_names[s]);
        expect_same(g.in[s], g.ref, g.out, g.n[s], path, label);
    }
    if (!spans)
        return;
    oracle(sh, g.in[SET_RANDOM], g.ref, NV);
    for (start = 0; start < 40u; start += (start < 9u ? 1u : 13u))
        for (len = 0; len <= 33u; ++len) {
            size_t i;
            for (i = 0; i < len + 2u; ++i)
                g.out[i] = SENTINEL;
            fn(sh, g.in[SET_RANDOM] + start, g.out + 1, len);
            snprintf(label, sizeof label, "%s, span %zu+%zu", what, start, len);
            expect_same(g.in[SET_RANDOM] + start, g.ref + start, g.out + 1, len, path, label);
            assert_int_equal(g.out[0], SENTINEL);
            assert_int_equal(g.out[len + 1u], SENTINEL);
        }
}

/* Every material table x sides x with and without the level table x every light; then tables of
 * random entries: a LUT over the whole int16 range (so the clamp is hit) and a level table of random
 * levels whose last two entries differ (so the 0xFFFF lane must take the right half). */
static void check_path(kernel_fn fn, const char *path)
{
    unsigned mt, sd, lv;
    size_t l;
    tu_rng r;
    tu_seed(&r, 0x5EEDu);
    for (mt = 0; mt < 2u; ++mt)
        for (sd = 0; sd < 2u; ++sd)
            for (lv = 0; lv < 2u; ++lv) {
                const vsh_sides sides = sd ? VSH_TWO_SIDED : VSH_ONE_SIDED;
                vsh_shader sh;
                char what[128];
                uint32_t i;
                for (l = 0; l < NL; ++l) {
                    make_shader(&sh, mt, sides, (int)lv, lights[l][0], lights[l][1]);
                    snprintf(what, sizeof what, "%s %u materials %s-sided light (%u, %u)", lv ? "lut_levels" : "lut",
                             (unsigned)g.n_materials[mt], sd ? "two" : "one", (unsigned)lights[l][0],
                             (unsigned)lights[l][1]);
                    compare(&sh, fn, path, what, l == NL - 1u, 1);
                }
                /* the light stays set; the tables are overwritten behind the shader's back */
                if (lv) {
                    for (i = 0; i < NV; ++i)
                        g.levels[i] = (uint16_t)(4u * tu_below(&r, VSH_NL_LEVELS));
                    g.levels[0xFFFEu] = (uint16_t)(4u * 3u);
                    g.levels[0xFFFFu] = (uint16_t)(4u * (VSH_NL_LEVELS - 2u));
                } else {
                    for (i = 0; i < NV; ++i)
                        g.lut[i] = (vsh_q14)((int32_t)tu_below(&r, 65536u) - 32768);
                    g.lut[0xFFFEu] = -32768;
                    g.lut[0xFFFFu] = 32767;
                }
                snprintf(what, sizeof what, "%s %u materials %s-sided, random table", lv ? "lut_levels" : "lut",
                         (unsigned)g.n_materials[mt], sd ? "two" : "one");
                compare(&sh, fn, path, what, 1, 0);
            }
}

static void test_sse2(void **state)
{
    (void)state;
    check_path(vshi_kernel_lut_sse2, "sse2");
}

/* Why the AVX2 loop was not tested, or NULL when it was. */
static const char *avx2_skipped;

static void test_avx2(void **state)
{
    const char *pretend = getenv("VSH_TEST_PRETEND_NO_AVX2");
    (void)state;
    if (pretend != NULL && strcmp(pretend, "1") == 0)
        avx2_skipped = "VSH_TEST_PRETEND_NO_AVX2=1 is set";
    else if (!vshi_lut_x86_has_avx2())
        avx2_skipped = "this CPU has no AVX2";
    if (avx2_skipped != NULL) {
        print_message("%s: the AVX2 loop is not tested here\n", avx2_skipped);
        skip();
    }
    check_path(vshi_kernel_lut_avx2, "avx2");
}

/* The pick (the loop vsh_kernel_lut would call) gives the scalar bits. */
static void test_pick(void **state)
{
    (void)state;
    check_path(vshi_kernel_lut_x86, "x86 pick");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sse2),
        cmocka_unit_test(test_avx2),
        cmocka_unit_test(test_pick),
    };
    const int failed = cmocka_run_group_tests(tests, setup, teardown);
    if (failed != 0)
        return 1; /* a failure of what ran fails the program, skip or not */
    if (avx2_skipped != NULL) {
        printf("SKIPPED: the AVX2 loop (%s); the SSE2 loop and the x86 pick were tested and passed\n",
               avx2_skipped);
        return EXIT_SKIP;
    }
    return 0;
}

#else
/* Not x86-64: the SIMD loops do not exist, so there is nothing to compare. */
int main(void)
{
    printf("SKIPPED: the whole test (not an x86-64 host: no SIMD LUT loops to test)\n");
    return EXIT_SKIP;
}
#endif
