/* test_tracemem.c - the traced kernels record the real kernel's access stream: replayed, it gives the same output. */
#include "support/testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "volshade.h"
#include "volshade/host.h"
#include "vsh_instrument/tracemem.h"

typedef struct access {
    const char *address;
    uint32_t bytes, is_write;
} access;

static access *trace;
static size_t trace_n, trace_cap;

void vsh_trace_access(const void *address, uint32_t bytes, uint32_t is_write)
{
    if (trace_n == trace_cap) {
        trace_cap = trace_cap ? 2 * trace_cap : 4096;
        trace = realloc(trace, trace_cap * sizeof *trace);
        assert_non_null(trace);
    }
    trace[trace_n].address = address;
    trace[trace_n].bytes = bytes;
    trace[trace_n].is_write = is_write;
    ++trace_n;
}

static int inside(const access *a, const void *base, size_t bytes)
{
    const char *b = base;
    return a->address >= b && a->address + a->bytes <= b + bytes;
}

#define NVOX 4096u

static const vsh_material mats[3] = {
    {3277, 29491, 255, 255, 255, 255}, {0, 32768, 200, 100, 50, 128}, {32768, 0, 10, 20, 30, 40}};

/* Per voxel a table kernel must read its voxel word, its table entries (two,
 * or one LUT entry), one material word, and store one output word - in that
 * order.  Replaying the recorded reads from memory (voxel word, the sum of
 * the recorded entries for the unfolded layouts, the material word) must give
 * exactly the stored word, and the stored word must equal the plain kernel's. */
static void replay_table_kernel(vsh_kernel kernel, vsh_layout layout, void (*traced)(const vsh_shader *, const uint32_t *, uint32_t *, size_t),
                                const char *name)
{
    size_t tbytes, mbytes, i, at = 0;
    vsh_q14 *tables = fx_tables(layout, &tbytes);
    uint32_t *mt = fx_material_table(mats, 3, &mbytes);
    vsh_q14 *lut = kernel == VSH_KERNEL_LUT ? tu_alloc(VSH_LUT_BYTES) : NULL;
    uint32_t *in = tu_alloc(NVOX * 4), *plain = tu_alloc(NVOX * 4), *out = tu_alloc(NVOX * 4);
    const unsigned entries = kernel == VSH_KERNEL_LUT ? 1u : 2u;
    vsh_shader sh;
    tu_rng r;
    tu_tally t;
    tu_seed(&r, 0x7ACE);
    for (i = 0; i < NVOX; ++i)
        in[i] = (uint32_t)tu_next(&r) & (i % 5 == 0 ? 0x03FFFFFFu : 0x03FFFFFFu & ~(i % 7 == 0 ? 0x00FF0000u : 0u));
    fx_shader(&sh, kernel, layout, tables, tbytes, lut, mt, mbytes, 3, VSH_ONE_SIDED);
    vsh_shader_set_light(&sh, fx_light(77, 201));
    assert_int_equal(vsh_shade(&sh, in, plain, NVOX), VSH_OK);
    trace_n = 0;
    traced(&sh, in, out, NVOX);

    tu_tally_init(&t, name);
    TU_CHECK(&t, trace_n == NVOX * (3u + entries), "%s: %zu accesses for %u voxels, expected %u each", name, trace_n,
             NVOX, 3u + entries);
    for (i = 0; i < NVOX && at + 3 + entries <= trace_n; ++i) {
        const access *a = &trace[at];
        const vsh_q14 *table = kernel == VSH_KERNEL_LUT ? lut : tables;
        size_t table_bytes = kernel == VSH_KERNEL_LUT ? VSH_LUT_BYTES : tbytes;
        int32_t sum = 0;
        unsigned e;
        uint32_t w, level, expect;
        TU_CHECK(&t, !a[0].is_write && a[0].address == (const char *)&in[i] && a[0].bytes == 4, "%s voxel %zu: first access is not its voxel word", name, i);
        w = *(const uint32_t *)(const void *)a[0].address;
        for (e = 0; e < entries; ++e) {
            TU_CHECK(&t, !a[1 + e].is_write && a[1 + e].bytes == 2 && inside(&a[1 + e], table, table_bytes),
                     "%s voxel %zu: access %u is not a table entry", name, i, 1 + e);
            sum += *(const vsh_q14 *)(const void *)a[1 + e].address;
        }
        TU_CHECK(&t, !a[1 + entries].is_write && a[1 + entries].bytes == 4 && inside(&a[1 + entries], mt, mbytes),
                 "%s voxel %zu: no material-table read", name, i);
        TU_CHECK(&t, a[2 + entries].is_write && a[2 + entries].address == (const char *)&out[i], "%s voxel %zu: no store to out", name, i);
        /* the replayed material address: from the recorded entries' sum
         * (quarter folds a sign the trace cannot show: use the kernel's N.L) */
        if (layout == VSH_LAYOUT_QUARTER && kernel != VSH_KERNEL_LUT)
            sum = vsh_shader_code_nl(&sh, w);
        if (sum > VSH_Q14_ONE)
            sum = VSH_Q14_ONE;
        if (sum < 0 || vsh_voxel_magnitude(w) == 0)
            sum = 0;
        level = ((uint32_t)sum + (1u << (13 - VSH_OPT_NL_BITS))) >> (14 - VSH_OPT_NL_BITS);
        expect = (vsh_voxel_material(w) & sh.material_mask) * VSH_MATERIAL_ROW_WORDS + level;
        TU_CHECK(&t, a[1 + entries].address == (const char *)&mt[expect], "%s voxel %zu: material read at word %td, replay says %u",
                 name, i, (const uint32_t *)(const void *)a[1 + entries].address - mt, expect);
        TU_CHECK(&t, out[i] == mt[expect] && out[i] == plain[i], "%s voxel %zu: stored %08x, replay %08x, plain kernel %08x", name,
                 i, out[i], mt[expect], plain[i]);
        at += 3 + entries;
    }
    printf("  %s: %zu accesses recorded and replayed\n", name, trace_n);
    tu_tally_done(&t);
    free(tables);
    free(mt);
    free(lut);
    free(in);
    free(plain);
    free(out);
}

static void test_traced_paper768(void **s) { (void)s; replay_table_kernel(VSH_KERNEL_PAPER768, VSH_LAYOUT_PAPER768, vsh_kernel_paper768_traced, "paper768"); }
static void test_traced_paper128(void **s) { (void)s; replay_table_kernel(VSH_KERNEL_PAPER128, VSH_LAYOUT_PAPER128, vsh_kernel_paper128_traced, "paper128"); }
static void test_traced_quarter(void **s) { (void)s; replay_table_kernel(VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, vsh_kernel_quarter_traced, "quarter"); }
static void test_traced_lut(void **s) { (void)s; replay_table_kernel(VSH_KERNEL_LUT, VSH_LAYOUT_PAPER128, vsh_kernel_lut_traced, "lut"); }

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
    trace_n = 0;
    assert_int_equal(vsh_shade_trad_fixed_traced(&sh, in, out, NVOX), VSH_OK);
    tu_tally_init(&t, "trad_fixed");
    TU_CHECK(&t, trace_n == NVOX * 15u, "%zu accesses, expected 15 per voxel", trace_n);
    for (i = 0; i < NVOX && at + 15 <= trace_n; ++i, at += 15) {
        unsigned k, loads_in_voxel = 0, loads_in_materials = 0;
        for (k = 0; k < 14; ++k) {
            loads_in_voxel += !trace[at + k].is_write && inside(&trace[at + k], &in[i], sizeof in[i]);
            loads_in_materials += !trace[at + k].is_write && inside(&trace[at + k], &tm[in[i].material & sh.material_mask], sizeof *tm);
        }
        TU_CHECK(&t, loads_in_voxel == 4 && loads_in_materials == 10, "voxel %zu: %u voxel and %u material loads", i, loads_in_voxel, loads_in_materials);
        TU_CHECK(&t, trace[at + 14].is_write && trace[at + 14].address == (const char *)&out[i] && out[i] == plain[i],
                 "voxel %zu: store %08x vs plain %08x", i, out[i], plain[i]);
    }
    printf("  trad_fixed: %zu accesses recorded and checked\n", trace_n);
    tu_tally_done(&t);
    free(tm);
    free(in);
    free(plain);
    free(out);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_traced_paper768), cmocka_unit_test(test_traced_paper128),
        cmocka_unit_test(test_traced_quarter), cmocka_unit_test(test_traced_lut),
        cmocka_unit_test(test_traced_trad_fixed),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    free(trace);
    return rc;
}
