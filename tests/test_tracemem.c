/* test_tracemem.c - the traced kernels record the shipped loops' access streams, access for access, in program order. */
#include "support/testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "volshade.h"
#include "volshade/host.h"
#include "vsh_instrument/mulcount.h"
#include "vsh_instrument/tracemem.h"

typedef struct access {
    const char *address;
    uint32_t bytes, is_write;
} access;

typedef struct stream {
    access *a;
    size_t n, cap;
} stream;

static stream trace; /* what the traced kernel reported */
static stream want;  /* what this test expects, written from the voxel words alone */

static void push(stream *s, const void *address, uint32_t bytes, uint32_t is_write)
{
    if (s->n == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 4096;
        s->a = realloc(s->a, s->cap * sizeof *s->a);
        assert_non_null(s->a);
    }
    s->a[s->n].address = address;
    s->a[s->n].bytes = bytes;
    s->a[s->n].is_write = is_write;
    ++s->n;
}

void vsh_trace_access(const void *address, uint32_t bytes, uint32_t is_write) { push(&trace, address, bytes, is_write); }

static int inside(const access *a, const void *base, size_t bytes)
{
    const char *b = base;
    return a->address >= b && a->address + a->bytes <= b + bytes;
}

/* Not a multiple of 2 or 4: every loop's one-voxel tail runs after its blocks. */
#define NVOX 4099u

static const vsh_material mats[3] = {
    {3277, 29491, 255, 255, 255, 255}, {0, 32768, 200, 100, 50, 128}, {32768, 0, 10, 20, 30, 40}};

/* The voxels per block of the shipped loop (options.h); the reference loops (VSH_OPT_TUNED = 0) take one. */
static unsigned block_of(vsh_kernel kernel)
{
#if VSH_OPT_TUNED
    switch (kernel) {
    case VSH_KERNEL_PAPER768: return VSH_OPT_PAPER768_UNROLL;
    case VSH_KERNEL_PAPER128: return VSH_OPT_PAPER128_UNROLL;
    case VSH_KERNEL_QUARTER: return VSH_OPT_QUARTER_UNROLL;
    case VSH_KERNEL_LUT: return VSH_OPT_LUT_UNROLL;
    default: break;
    }
#endif
    (void)kernel;
    return 1u;
}

#if VSH_OPT_TUNED
/* The fold of row distance a (tuned_index.h, written again here): the byte offset of row
 * 128 - |a| of Q, bit 31 when a < 0. */
static uint32_t fold_word(int32_t a)
{
    const int32_t m = a < 0 ? -a : a;
    return (uint32_t)(128 - m) * (VSH_QUARTER_COLS * 2u) | (a < 0 ? 0x80000000u : 0u);
}
#endif

/* Entry k of the quarter table at unfolded row k in [0, 256] and column d in [0, 128], with its sign. */
static const vsh_q14 *quarter_entry(const vsh_q14 *q, uint32_t k, uint32_t d, int32_t *sign)
{
    *sign = k <= 128u ? 1 : -1;
    if (k > 128u)
        k = 256u - k;
    return &q[k * VSH_QUARTER_COLS + d];
}

typedef struct kernel_case {
    vsh_kernel kernel;
    vsh_layout layout;
    const vsh_q14 *tables; /* or the LUT */
    const uint32_t *folds; /* quarter's fold table (tracemem.h), NULL for the others */
    const uint16_t *levels; /* the LUT's attached level table, read by the tuned loop instead of the LUT */
    uint32_t pl, tl;
} kernel_case;

/* Appends to `want` the loads one voxel's N.L takes in the shipped loop (its table entries, and
 * before them quarter's two fold words) and returns its raw F + G from those entries. */
static int32_t expect_nl_reads(const kernel_case *c, uint32_t w)
{
    const uint32_t p = vsh_voxel_phi(w), t = vsh_voxel_theta(w), pl = c->pl, tl = c->tl;
    const uint32_t d = (tl - t) & 255u;
    const vsh_q14 *e0, *e1;
    int32_t s0 = 1, s1 = 1;
    if (c->kernel == VSH_KERNEL_LUT) {
        e0 = &c->tables[w & 0xFFFFu];
        push(&want, e0, 2, 0);
        return *e0;
    }
    if (c->layout == VSH_LAYOUT_PAPER768) {
        e0 = &c->tables[((pl + 256u - p) << 8) | d];
        e1 = &c->tables[VSH_PAPER768_ROWS * VSH_PAPER768_COLS + (((pl + p + 257u) << 8) | d)];
    } else if (c->layout == VSH_LAYOUT_PAPER128) {
        const uint32_t kf = pl >= p ? pl - p : p - pl, s = pl + p + 1u;
        e0 = &c->tables[(kf << 8) | d];
        e1 = &c->tables[((s <= 256u ? s : 512u - s) << 8) | ((d + 128u) & 255u)];
    } else {
        const uint32_t kf = pl >= p ? pl - p : p - pl, s = pl + p + 1u;
        e0 = quarter_entry(c->tables, kf, d <= 128u ? d : 256u - d, &s0);
        e1 = quarter_entry(c->tables, s <= 256u ? s : 512u - s, d >= 128u ? d - 128u : 128u - d, &s1);
        if (c->folds != NULL) { /* the tuned loop reads F's and G's row folds first */
            push(&want, &c->folds[pl - p + 255u], 4, 0);
            push(&want, &c->folds[256u + pl + p], 4, 0);
        }
    }
    push(&want, e0, 2, 0);
    push(&want, e1, 2, 0);
    return s0 * *e0 + s1 * *e1;
}

/* The material-table word index of raw N.L (shade_word.h's rule, written again here). */
static uint32_t material_index(const vsh_shader *sh, int32_t raw, uint32_t w, int two_sided)
{
    int32_t nl = raw > VSH_Q14_ONE ? VSH_Q14_ONE : raw < -VSH_Q14_ONE ? -VSH_Q14_ONE : raw;
    uint32_t level;
    if (nl < 0)
        nl = two_sided ? -nl : 0;
    if (vsh_voxel_magnitude(w) == 0)
        nl = 0;
    level = ((uint32_t)nl + (1u << (13 - VSH_OPT_NL_BITS))) >> (14 - VSH_OPT_NL_BITS);
    return (vsh_voxel_material(w) & sh->material_mask) * VSH_MATERIAL_ROW_WORDS + level;
}

/* Appends one voxel's N.L reads and returns the index of the material word it then reads: from
 * F + G (or the LUT entry), or straight from the level table's byte offset in the row. */
static uint32_t expect_voxel(const kernel_case *c, const vsh_shader *sh, uint32_t w, int two_sided)
{
    uint32_t level_bytes;
    if (c->levels == NULL)
        return material_index(sh, expect_nl_reads(c, w), w, two_sided);
    push(&want, &c->levels[w & 0xFFFFu], 2, 0);
    level_bytes = c->levels[w & 0xFFFFu];
#if !VSH_OPT_ZERO_CODE
    if (vsh_voxel_magnitude(w) == 0) /* the zero-gradient rule the loop still applies */
        level_bytes = 0;
#endif
    return (vsh_voxel_material(w) & sh->material_mask) * VSH_MATERIAL_ROW_WORDS + level_bytes / 4u;
}

/* The shipped loop's stream over in[0..n): blocks of B voxels - the B voxel words, then each
 * voxel's N.L reads and material word in turn, then the B stores - and then one voxel at a time. */
static void expect_stream(const kernel_case *c, const vsh_shader *sh, const uint32_t *mt, const uint32_t *in,
                          const uint32_t *out, size_t n, int two_sided, uint32_t *expect_word)
{
    const unsigned block = block_of(c->kernel);
    size_t i = 0, j;
    want.n = 0;
    for (; i + block <= n && block > 1u; i += block) {
        for (j = 0; j < block; ++j)
            push(&want, &in[i + j], 4, 0);
        for (j = 0; j < block; ++j) {
            const uint32_t m = expect_voxel(c, sh, in[i + j], two_sided);
            push(&want, &mt[m], 4, 0);
            expect_word[i + j] = mt[m];
        }
        for (j = 0; j < block; ++j)
            push(&want, &out[i + j], 4, 1);
    }
    for (; i < n; ++i) {
        uint32_t m;
        push(&want, &in[i], 4, 0);
        m = expect_voxel(c, sh, in[i], two_sided);
        push(&want, &mt[m], 4, 0);
        expect_word[i] = mt[m];
        push(&want, &out[i], 4, 1);
    }
}

static int same_access(const access *a, const access *b)
{
    return a->address == b->address && a->bytes == b->bytes && a->is_write == b->is_write;
}

/* The reference loops' two entries of a voxel are the operands of one +, read in either order. */
static int swapped_pair(size_t k)
{
#if VSH_OPT_TUNED
    (void)k;
    return 0;
#else
    return k + 1 < trace.n && k + 1 < want.n && same_access(&trace.a[k], &want.a[k + 1])
        && same_access(&trace.a[k + 1], &want.a[k]) && trace.a[k].bytes == 2;
#endif
}

/* Compares `trace` with `want` access for access; the first few differences are named. */
static void compare_streams(tu_tally *t, const char *name, const char *const regions[], const void *const bases[],
                            const size_t sizes[], unsigned n_regions)
{
    size_t k, shown = 0;
    TU_CHECK(t, trace.n == want.n, "%s: %zu accesses traced, the shipped loop makes %zu", name, trace.n, want.n);
    for (k = 0; k < trace.n && k < want.n; ++k) {
        if (same_access(&trace.a[k], &want.a[k]))
            continue;
        if (swapped_pair(k)) {
            ++k;
            continue;
        }
        if (shown++ < 3) {
            const char *got = "elsewhere", *exp = "elsewhere";
            unsigned r;
            for (r = 0; r < n_regions; ++r) {
                if (inside(&trace.a[k], bases[r], sizes[r]))
                    got = regions[r];
                if (inside(&want.a[k], bases[r], sizes[r]))
                    exp = regions[r];
            }
            TU_CHECK(t, 0, "%s: access %zu is a %u-byte %s in %s, the shipped loop's is a %u-byte %s in %s", name, k,
                     trace.a[k].bytes, trace.a[k].is_write ? "store" : "load", got, want.a[k].bytes,
                     want.a[k].is_write ? "store" : "load", exp);
        } else {
            TU_CHECK(t, 0, "%s: access %zu differs", name, k);
        }
    }
}

static void run_table_kernel(vsh_kernel kernel, vsh_layout layout, vsh_sides sides,
                             void (*traced)(const vsh_shader *, const uint32_t *, uint32_t *, size_t), const char *name)
{
    const int with_levels = strcmp(name, "lut_levels") == 0;
    uint16_t *levels = with_levels ? tu_alloc(VSH_LUT_LEVELS_BYTES) : NULL;
    size_t tbytes, mbytes, i, fold_bytes = 0;
    vsh_q14 *tables = fx_tables(layout, &tbytes);
    uint32_t *mt = fx_material_table(mats, 3, &mbytes);
    vsh_q14 *lut = kernel == VSH_KERNEL_LUT ? tu_alloc(VSH_LUT_BYTES) : NULL;
    uint32_t *in = tu_alloc(NVOX * 4), *plain = tu_alloc(NVOX * 4), *out = tu_alloc(NVOX * 4);
    uint32_t *expect_word = tu_alloc(NVOX * 4);
    const uint32_t *folds = kernel == VSH_KERNEL_QUARTER ? vsh_trace_quarter_folds(&fold_bytes) : NULL;
    const int two_sided = sides == VSH_TWO_SIDED;
    const vsh_light light = fx_light(77, 201);
    kernel_case c;
    vsh_shader sh;
    tu_rng r;
    tu_tally t;
    char label[64];
    tu_seed(&r, 0x7ACE);
    for (i = 0; i < NVOX; ++i) {
        in[i] = (uint32_t)tu_next(&r) & (i % 5 == 0 ? 0x03FFFFFFu : 0x03FFFFFFu & ~(i % 7 == 0 ? 0x00FF0000u : 0u));
        /* the level table relies on the encoder's rule that a zero gradient has code 0 (VSH_OPT_ZERO_CODE) */
        if (with_levels && VSH_OPT_ZERO_CODE && vsh_voxel_magnitude(in[i]) == 0)
            in[i] &= ~0xFFFFu;
    }
    fx_shader(&sh, kernel, layout, tables, tbytes, lut, mt, mbytes, 3, sides);
    if (with_levels)
        assert_int_equal(vsh_shader_attach_lut_levels(&sh, levels, VSH_LUT_LEVELS_BYTES), VSH_OK);
    vsh_shader_set_light(&sh, light);
    assert_int_equal(vsh_shade(&sh, in, plain, NVOX), VSH_OK);
    c.kernel = kernel;
    c.layout = layout;
    c.tables = kernel == VSH_KERNEL_LUT ? lut : tables;
    c.folds = folds;
    c.levels = VSH_OPT_TUNED ? levels : NULL; /* the reference loop reads the LUT */
    c.pl = sh.light.phi;
    c.tl = sh.light.theta;
    trace.n = 0;
    traced(&sh, in, out, NVOX);
    expect_stream(&c, &sh, mt, in, out, NVOX, two_sided, expect_word);

    snprintf(label, sizeof label, "%s %s", name, two_sided ? "two-sided" : "one-sided");
    tu_tally_init(&t, label);
#if VSH_OPT_TUNED
    TU_CHECK(&t, kernel != VSH_KERNEL_QUARTER || (folds != NULL && fold_bytes == 767u * 4u),
             "%s: the fold table is %zu bytes, expected 767 words", label, fold_bytes);
#endif
    {
        const char *const regions[] = {"voxels", "tables", "folds", "levels", "materials", "out"};
        const void *const bases[] = {in, c.tables, folds, levels, mt, out};
        const size_t sizes[] = {NVOX * 4u, kernel == VSH_KERNEL_LUT ? VSH_LUT_BYTES : tbytes, fold_bytes,
                                with_levels ? VSH_LUT_LEVELS_BYTES : 0u, mbytes, NVOX * 4u};
        compare_streams(&t, label, regions, bases, sizes, 6);
    }
    for (i = 0; i < NVOX; ++i)
        TU_CHECK(&t, out[i] == expect_word[i] && out[i] == plain[i], "%s voxel %zu: stored %08x, replay %08x, vsh_shade %08x",
                 label, i, out[i], expect_word[i], plain[i]);
    printf("  %s: %zu accesses in blocks of %u voxels, as the shipped loop makes them\n", label, trace.n, block_of(kernel));
    tu_tally_done(&t);
    free(tables);
    free(mt);
    free(lut);
    free(in);
    free(plain);
    free(out);
    free(expect_word);
    free(levels);
}

typedef void (*traced_kernel)(const vsh_shader *, const uint32_t *, uint32_t *, size_t);

/* Both sides: the one-sided and two-sided loops are separate instances of each kernel's loop. */
static void run_both_sides(vsh_kernel kernel, vsh_layout layout, traced_kernel traced, const char *name)
{
    run_table_kernel(kernel, layout, VSH_ONE_SIDED, traced, name);
    run_table_kernel(kernel, layout, VSH_TWO_SIDED, traced, name);
}

static void test_traced_paper768(void **s) { (void)s; run_both_sides(VSH_KERNEL_PAPER768, VSH_LAYOUT_PAPER768, vsh_kernel_paper768_traced, "paper768"); }
static void test_traced_paper128(void **s) { (void)s; run_both_sides(VSH_KERNEL_PAPER128, VSH_LAYOUT_PAPER128, vsh_kernel_paper128_traced, "paper128"); }
static void test_traced_quarter(void **s) { (void)s; run_both_sides(VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, vsh_kernel_quarter_traced, "quarter"); }
static void test_traced_lut(void **s) { (void)s; run_both_sides(VSH_KERNEL_LUT, VSH_LAYOUT_PAPER128, vsh_kernel_lut_traced, "lut"); }
/* The LUT kernel with a level table attached: the tuned loop reads it instead of the LUT. */
static void test_traced_lut_levels(void **s) { (void)s; run_both_sides(VSH_KERNEL_LUT, VSH_LAYOUT_PAPER128, vsh_kernel_lut_traced, "lut_levels"); }

/* Every word of the fold table the traced quarter kernel reads (the generated one, tools/gentables)
 * is the fold tuned_index.h defines: entry i of F's 511 (i <= 510) folds a = 128 - |i - 255|, entry
 * i - 256 of G's 511 (i >= 256) folds a = |255 - (i - 256)| - 128; where both apply they agree. */
static void test_quarter_fold_table(void **state)
{
    size_t bytes = 0, i;
    const uint32_t *folds = vsh_trace_quarter_folds(&bytes);
    tu_tally t;
    (void)state;
    tu_tally_init(&t, "quarter fold table");
#if VSH_OPT_TUNED
    TU_CHECK(&t, folds != NULL && bytes == 767u * 4u, "%zu bytes, expected 767 words", bytes);
    for (i = 0; folds != NULL && i < bytes / 4u; ++i) {
        if (i <= 510u) {
            const int32_t k = (int32_t)i - 255;
            TU_CHECK(&t, folds[i] == fold_word(128 - (k < 0 ? -k : k)), "F entry %zu: %08x, expected %08x", i, folds[i],
                     fold_word(128 - (k < 0 ? -k : k)));
        }
        if (i >= 256u) {
            const int32_t k = 255 - (int32_t)(i - 256u);
            TU_CHECK(&t, folds[i] == fold_word((k < 0 ? -k : k) - 128), "G entry %zu: %08x, expected %08x", i - 256u,
                     folds[i], fold_word((k < 0 ? -k : k) - 128));
        }
    }
    printf("  quarter fold table: %zu words, each the fold of its row distance\n", bytes / 4u);
#else
    TU_CHECK(&t, folds == NULL && bytes == 0, "the reference loop reads no fold table, yet %zu bytes", bytes);
    (void)i;
#endif
    tu_tally_done(&t);
}

/* trad_fixed: per voxel it reads the material index, the three normal
 * components, alpha and per channel KaC, KdC and the limit (13 loads), and
 * stores one word equal to the plain kernel's. */
static void test_traced_trad_fixed(void **state)
{
    size_t i, at = 0;
    const size_t bytes = fx_trad_materials_size(3);
    vsh_trad_material *tm = tu_alloc(bytes);
    vsh_trad_voxel *in = tu_alloc(NVOX * sizeof *in);
    uint32_t *plain = tu_alloc(NVOX * 4), *out = tu_alloc(NVOX * 4);
    vsh_trad_shader sh;
    vsh_light light = fx_light(30, 99);
    tu_rng r;
    tu_tally t;
    (void)state;
    tu_seed(&r, 0x7AD);
    for (i = 0; i < NVOX; ++i) {
        in[i].n[0] = (vsh_q15)tu_range(&r, -20000, 20000);
        in[i].n[1] = (vsh_q15)tu_range(&r, -20000, 20000);
        in[i].n[2] = (vsh_q15)tu_range(&r, -20000, 20000);
        in[i].material = (uint8_t)tu_below(&r, 4);
        in[i].magnitude = 1;
    }
    assert_int_equal(vsh_trad_materials_build(mats, 3, tm, bytes), VSH_OK);
    assert_int_equal(vsh_trad_shader_init(&sh, &light, VSH_ONE_SIDED, tm, bytes, 3), VSH_OK);
    assert_int_equal(vsh_shade_trad_fixed(&sh, in, plain, NVOX), VSH_OK);
    trace.n = 0;
    assert_int_equal(vsh_shade_trad_fixed_traced(&sh, in, out, NVOX), VSH_OK);
    tu_tally_init(&t, "trad_fixed");
    TU_CHECK(&t, trace.n == NVOX * 15u, "%zu accesses, expected 15 per voxel", trace.n);
    for (i = 0; i < NVOX && at + 15 <= trace.n; ++i, at += 15) {
        unsigned k, loads_in_voxel = 0, loads_in_materials = 0;
        for (k = 0; k < 14; ++k) {
            loads_in_voxel += !trace.a[at + k].is_write && inside(&trace.a[at + k], &in[i], sizeof in[i]);
            loads_in_materials += !trace.a[at + k].is_write && inside(&trace.a[at + k], &tm[in[i].material & sh.material_mask], sizeof *tm);
        }
        TU_CHECK(&t, loads_in_voxel == 4 && loads_in_materials == 10, "voxel %zu: %u voxel and %u material loads", i, loads_in_voxel, loads_in_materials);
        TU_CHECK(&t, trace.a[at + 14].is_write && trace.a[at + 14].address == (const char *)&out[i] && out[i] == plain[i],
                 "voxel %zu: store %08x vs plain %08x", i, out[i], plain[i]);
    }
    printf("  trad_fixed: %zu accesses recorded and checked\n", trace.n);
    tu_tally_done(&t);
    free(tm);
    free(in);
    free(plain);
    free(out);
}

/* The instrumented entry points keep the checked entry points' argument checks: a NULL fails
 * before any access or count. */
static void test_instrumented_null(void **state)
{
    vsh_trad_shader tsh;
    vsh_trad_voxel vox[4];
    uint32_t rgba[4];
    const size_t bytes = fx_trad_materials_size(3);
    vsh_trad_material *tm = tu_alloc(bytes);
    vsh_light light = fx_light(30, 99);
    unsigned long long muls = vsh_mul_count;
    (void)state;
    memset(vox, 0, sizeof vox);
    assert_int_equal(vsh_trad_materials_build(mats, 3, tm, bytes), VSH_OK);
    assert_int_equal(vsh_trad_shader_init(&tsh, &light, VSH_ONE_SIDED, tm, bytes, 3), VSH_OK);
    trace.n = 0;
    assert_int_equal(vsh_shade_trad_fixed_traced(NULL, vox, rgba, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade_trad_fixed_traced(&tsh, NULL, rgba, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade_trad_fixed_traced(&tsh, vox, NULL, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade_trad_fixed_counted(NULL, vox, rgba, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_shade_trad_fixed_counted(&tsh, vox, NULL, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_plan_shade_traced(NULL, rgba, rgba, 4), VSH_ERR_NULL);
    assert_int_equal(vsh_plan_shade_counted(NULL, rgba, rgba, 4), VSH_ERR_NULL);
    assert_int_equal(trace.n, 0);
    assert_int_equal(vsh_mul_count, muls);
    free(tm);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_traced_paper768), cmocka_unit_test(test_traced_paper128),
        cmocka_unit_test(test_traced_quarter),  cmocka_unit_test(test_traced_lut),
        cmocka_unit_test(test_traced_lut_levels),
        cmocka_unit_test(test_quarter_fold_table), cmocka_unit_test(test_traced_trad_fixed),
        cmocka_unit_test(test_instrumented_null),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    free(trace.a);
    free(want.a);
    return rc;
}
