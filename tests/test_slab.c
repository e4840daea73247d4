/* test_slab.c - streaming slabs in the library: normalize, shade and render slab by slab, bit-identical to the whole volume.
 *
 * Normalize: every slab z0 .. z1-1 normalized from a window holding only the
 * slab and its one-slice halo (normalize.h, "Streaming") must give exactly the
 * words vsh_normalize gives for those slices, for slab sizes 1, 2, 3, 7 and
 * nz, odd dimensions, both borders, 8- and 16-bit types, nz = 1 and 2.
 *
 * Render, z principal axis: a slice callback that keeps only a window of
 * three raw slices, normalizes the slice asked for and shades it; x and y
 * principal axes: the normalized words are written slab by slab into a
 * slice-ordered store (what `vsh render --slab` keeps in a file) and the
 * callback copies each slice from it.  Every image must equal the one
 * rendered from the whole normalized volume with vsh_render_shade_voxels.
 */
#include "support/testutil.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "volshade.h"

typedef struct test_volume {
    uint32_t nx, ny, nz;
    vsh_scalar type;
    void *data;
    uint8_t classify[256];
    vsh_normalize_params params;
} test_volume;

/* A ball of dense material with a noisy rim, so every slab border cuts gradients. */
static void make_volume(test_volume *t, uint32_t nx, uint32_t ny, uint32_t nz, vsh_scalar type, uint64_t seed)
{
    const size_t n = (size_t)nx * ny * nz;
    const int wide = type == VSH_SCALAR_U16 || type == VSH_SCALAR_S16;
    tu_rng r;
    size_t i;
    uint32_t x, y, z;
    tu_seed(&r, seed);
    t->nx = nx;
    t->ny = ny;
    t->nz = nz;
    t->type = type;
    t->data = tu_alloc(n * (wide ? 2u : 1u) + 1u);
    i = 0;
    for (z = 0; z < nz; ++z)
        for (y = 0; y < ny; ++y)
            for (x = 0; x < nx; ++x, ++i) {
                const int32_t dx = 2 * (int32_t)x - (int32_t)nx, dy = 2 * (int32_t)y - (int32_t)ny;
                const int32_t dz = 2 * (int32_t)z - (int32_t)nz;
                const int32_t d2 = dx * dx + dy * dy + dz * dz;
                const int32_t r2 = (int32_t)(nx * nx + ny * ny + nz * nz) / 4;
                int32_t v = d2 < r2 ? 200 : 20;
                v += tu_range(&r, -15, 15);
                if (wide)
                    ((uint16_t *)t->data)[i] = (uint16_t)(v * 251);
                else
                    ((uint8_t *)t->data)[i] = (uint8_t)v;
            }
    for (i = 0; i < 256; ++i)
        t->classify[i] = (uint8_t)(i < 60 ? 0 : i < 150 ? 1 : 2);
    t->params.classify = t->classify;
    t->params.classify_shift = wide ? 8u : 0u;
    t->params.weight_q8[0] = 2u * VSH_WEIGHT_ONE;
    t->params.weight_q8[1] = 1u * VSH_WEIGHT_ONE;
    t->params.weight_q8[2] = 3u * VSH_WEIGHT_ONE;
    t->params.mag_shift = wide ? 6u : 0u;
}

static size_t sample_bytes(const test_volume *t)
{
    return t->type == VSH_SCALAR_U16 || t->type == VSH_SCALAR_S16 ? 2u : 1u;
}

/* The window of raw slices w0 .. w1-1 as a volume of its own. */
static vsh_volume window(const test_volume *t, uint32_t w0, uint32_t w1)
{
    vsh_volume v;
    v.data = (const uint8_t *)t->data + (size_t)w0 * t->nx * t->ny * sample_bytes(t);
    v.type = t->type;
    v.nx = t->nx;
    v.ny = t->ny;
    v.nz = w1 - w0;
    return v;
}

/* Normalizes slices z0 .. z1-1 from the window holding only them and their halo. */
static vsh_status normalize_from_window(const test_volume *t, uint32_t z0, uint32_t z1, uint32_t *out, size_t count)
{
    const uint32_t w0 = z0 > 0u ? z0 - 1u : 0u, w1 = z1 + 1u < t->nz ? z1 + 1u : t->nz;
    const vsh_volume v = window(t, w0, w1);
    return vsh_normalize_slab(&v, &t->params, z0 - w0, z1 - w0, out, count);
}

static uint32_t *normalize_whole(const test_volume *t)
{
    const size_t n = (size_t)t->nx * t->ny * t->nz;
    uint32_t *words = tu_alloc(n * 4u);
    const vsh_volume v = window(t, 0, t->nz);
    assert_int_equal(vsh_normalize(&v, &t->params, words, n), VSH_OK);
    return words;
}

static void check_slabs(const test_volume *t, tu_tally *tally)
{
    const uint32_t sizes[] = {1, 2, 3, 7, t->nz};
    const size_t plane = (size_t)t->nx * t->ny;
    uint32_t *whole = normalize_whole(t);
    uint32_t *slab = tu_alloc(plane * t->nz * 4u);
    unsigned s;
    for (s = 0; s < sizeof sizes / sizeof sizes[0]; ++s) {
        uint32_t z0;
        for (z0 = 0; z0 < t->nz; z0 += sizes[s]) {
            const uint32_t z1 = z0 + sizes[s] < t->nz ? z0 + sizes[s] : t->nz;
            const size_t words = plane * (z1 - z0);
            size_t i, diffs = 0;
            assert_int_equal(normalize_from_window(t, z0, z1, slab, words), VSH_OK);
            for (i = 0; i < words; ++i)
                diffs += slab[i] != whole[(size_t)z0 * plane + i];
            TU_CHECK(tally, diffs == 0u, "%ux%ux%u type %d slab %u: slices %u..%u differ in %zu words", t->nx, t->ny,
                     t->nz, (int)t->type, sizes[s], z0, z1 - 1u, diffs);
        }
    }
    free(whole);
    free(slab);
}

static void test_normalize_slabs(void **state)
{
    static const struct { uint32_t nx, ny, nz; vsh_scalar type; } cases[] = {
        {7, 5, 11, VSH_SCALAR_U16}, {9, 3, 10, VSH_SCALAR_U8}, {6, 7, 13, VSH_SCALAR_S16},
        {5, 5, 2, VSH_SCALAR_U8},   {4, 6, 1, VSH_SCALAR_U16}, {1, 1, 9, VSH_SCALAR_S8},
    };
    tu_tally tally;
    unsigned c;
    (void)state;
    tu_tally_init(&tally, "slab words = whole-volume words");
    for (c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
        test_volume t;
        make_volume(&t, cases[c].nx, cases[c].ny, cases[c].nz, cases[c].type, 100u + c);
        check_slabs(&t, &tally);
        free(t.data);
    }
    printf("  %llu slabs compared word by word\n", tally.checks);
    tu_tally_done(&tally);
}

/* Without the halo a slab's border slice is one-sided: the test must be able to see that. */
static void test_missing_halo_is_seen(void **state)
{
    test_volume t;
    const size_t plane = 7u * 5u;
    uint32_t *whole, slab[7 * 5 * 3];
    vsh_volume no_halo;
    size_t i, diffs = 0;
    (void)state;
    make_volume(&t, 7, 5, 11, VSH_SCALAR_U16, 7);
    whole = normalize_whole(&t);
    no_halo = window(&t, 4, 7); /* slices 4..6 with no neighbour on either side */
    assert_int_equal(vsh_normalize_slab(&no_halo, &t.params, 0, 3, slab, 3u * plane), VSH_OK);
    for (i = 0; i < 3u * plane; ++i)
        diffs += slab[i] != whole[4u * plane + i];
    printf("  slab 4..6 without its halo: %zu of %zu words differ (must be > 0)\n", diffs, 3u * plane);
    assert_true(diffs > 0u);
    free(whole);
    free(t.data);
}

/* ---- rendering -------------------------------------------------------------------------- */

typedef struct shading {
    vsh_q14 *tables;
    uint32_t *materials;
    vsh_shader shader;
} shading;

static void shading_init(shading *s)
{
    const vsh_material mats[3] = {
        {0, 0, 0, 0, 0, 0}, {3277, 29491, 230, 160, 140, 90}, {3277, 29491, 255, 250, 240, 255}};
    size_t tb, mb;
    s->tables = fx_tables(VSH_LAYOUT_QUARTER, &tb);
    s->materials = fx_material_table(mats, 3, &mb);
    fx_shader(&s->shader, VSH_KERNEL_QUARTER, VSH_LAYOUT_QUARTER, s->tables, tb, NULL, s->materials, mb, 3,
              VSH_ONE_SIDED);
    assert_int_equal(vsh_shader_set_light(&s->shader, fx_light(40, 170)), VSH_OK);
}

/* z principal axis: three raw slices in a window, the one asked for normalized and shaded. */
typedef struct z_stream {
    const test_volume *t;
    const vsh_shader *shader;
    uint32_t *words;      /* one slice of normalized words */
    uint32_t last_k;      /* slices must come in order: each differs from the last by one */
    int started;
    unsigned out_of_order;
} z_stream;

static vsh_status z_stream_slice(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba)
{
    z_stream *s = ctx;
    const size_t plane = (size_t)s->t->nx * s->t->ny;
    vsh_status st;
    if (axis != VSH_AXIS_Z)
        return VSH_ERR_RANGE;
    if (s->started && k + 1u != s->last_k && k != s->last_k + 1u)
        s->out_of_order++;
    s->started = 1;
    s->last_k = k;
    st = normalize_from_window(s->t, k, k + 1u, s->words, plane);
    if (st != VSH_OK)
        return st;
    return vsh_shade(s->shader, s->words, rgba, plane);
}

/* Any axis: the normalized words in slice order for the view's axis, written slab by slab. */
typedef struct slice_store {
    vsh_axis axis;
    uint32_t ni, nj;
    uint32_t *words; /* nk slices of ni x nj words, i fastest, then j */
    const vsh_shader *shader;
} slice_store;

static void store_fill(slice_store *st, const test_volume *t, uint32_t slab_slices)
{
    const size_t plane = (size_t)t->nx * t->ny;
    uint32_t *slab = tu_alloc(plane * slab_slices * 4u);
    uint32_t z0;
    for (z0 = 0; z0 < t->nz; z0 += slab_slices) {
        const uint32_t z1 = z0 + slab_slices < t->nz ? z0 + slab_slices : t->nz;
        uint32_t x, y, z;
        assert_int_equal(normalize_from_window(t, z0, z1, slab, plane * (z1 - z0)), VSH_OK);
        for (z = z0; z < z1; ++z)
            for (y = 0; y < t->ny; ++y)
                for (x = 0; x < t->nx; ++x) {
                    const uint32_t w = slab[(size_t)(z - z0) * plane + (size_t)y * t->nx + x];
                    size_t at;
                    if (st->axis == VSH_AXIS_X)      /* slice x: (i, j) = (y, z) */
                        at = ((size_t)x * t->nz + z) * t->ny + y;
                    else if (st->axis == VSH_AXIS_Y) /* slice y: (i, j) = (x, z) */
                        at = ((size_t)y * t->nz + z) * t->nx + x;
                    else                             /* slice z: (i, j) = (x, y) */
                        at = ((size_t)z * t->ny + y) * t->nx + x;
                    st->words[at] = w;
                }
    }
    free(slab);
}

static vsh_status store_slice(void *ctx, vsh_axis axis, uint32_t k, uint32_t *rgba)
{
    const slice_store *st = ctx;
    const size_t n = (size_t)st->ni * st->nj;
    if (axis != st->axis)
        return VSH_ERR_RANGE;
    return vsh_shade(st->shader, st->words + (size_t)k * n, rgba, n);
}

typedef struct render_case {
    int32_t dir[3];
    const char *name;
} render_case;

static void render_with(const vsh_render_view *view, vsh_render_slice_fn fn, void *ctx, uint8_t *image,
                        size_t image_bytes)
{
    size_t ws_bytes;
    void *ws;
    assert_int_equal(vsh_render_workspace_size(view, &ws_bytes), VSH_OK);
    ws = tu_alloc(ws_bytes);
    assert_int_equal(vsh_render(view, fn, ctx, ws, ws_bytes, image, image_bytes, NULL), VSH_OK);
    free(ws);
}

static void test_render_slabs(void **state)
{
    static const render_case views[] = {
        {{3, -2, 11}, "z, front to back ascending"},  {{-2, 3, -9}, "z, descending"},
        {{13, 4, -3}, "x, ascending"},                {{-9, 2, 5}, "x, descending"},
        {{2, 12, 3}, "y, ascending"},                 {{-3, -10, -2}, "y, descending"},
    };
    const uint32_t slab_sizes[] = {1, 2, 3, 7, 0 /* nz */};
    test_volume t;
    shading sh;
    uint32_t *whole;
    tu_tally tally;
    unsigned v;
    (void)state;
    make_volume(&t, 19, 15, 23, VSH_SCALAR_U16, 42);
    shading_init(&sh);
    whole = normalize_whole(&t);
    tu_tally_init(&tally, "slab render = whole render");
    for (v = 0; v < sizeof views / sizeof views[0]; ++v) {
        vsh_render_params p;
        vsh_render_view view;
        vsh_render_source src;
        size_t image_bytes, nonblack = 0, i;
        uint8_t *ref, *img;
        unsigned s;
        memset(&p, 0, sizeof p);
        p.nx = t.nx; p.ny = t.ny; p.nz = t.nz;
        p.spacing[0] = 1; p.spacing[1] = 1; p.spacing[2] = 1;
        memcpy(p.dir, views[v].dir, sizeof p.dir);
        p.up[0] = 0; p.up[1] = 1; p.up[2] = 1;
        p.width = 48; p.height = 40;
        p.ert_threshold = VSH_RENDER_ERT_DEFAULT;
        assert_int_equal(vsh_render_view_init(&view, &p), VSH_OK);
        assert_int_equal(vsh_render_image_size(&view, &image_bytes), VSH_OK);
        ref = tu_alloc(image_bytes);
        img = tu_alloc(image_bytes);
        memset(&src, 0, sizeof src);
        src.voxels = whole;
        src.nx = t.nx; src.ny = t.ny; src.nz = t.nz;
        src.shader = &sh.shader;
        render_with(&view, vsh_render_shade_voxels, &src, ref, image_bytes);
        for (i = 0; i < image_bytes; ++i)
            nonblack += ref[i] != 0u;
        assert_true(nonblack > image_bytes / 8u); /* the ball is in the picture */

        if (view.axis == VSH_AXIS_Z) {
            z_stream zs;
            memset(&zs, 0, sizeof zs);
            zs.t = &t;
            zs.shader = &sh.shader;
            zs.words = tu_alloc((size_t)t.nx * t.ny * 4u);
            memset(img, 0x5A, image_bytes);
            render_with(&view, z_stream_slice, &zs, img, image_bytes);
            TU_CHECK(&tally, memcmp(img, ref, image_bytes) == 0, "%s: the 3-slice window render differs", views[v].name);
            TU_CHECK(&tally, zs.out_of_order == 0u, "%s: %u slices out of order", views[v].name, zs.out_of_order);
            free(zs.words);
        }
        for (s = 0; s < sizeof slab_sizes / sizeof slab_sizes[0]; ++s) {
            slice_store st;
            const uint32_t n = slab_sizes[s] ? slab_sizes[s] : t.nz;
            st.axis = view.axis;
            st.ni = view.ni;
            st.nj = view.nj;
            st.shader = &sh.shader;
            st.words = tu_alloc((size_t)t.nx * t.ny * t.nz * 4u);
            store_fill(&st, &t, n);
            memset(img, 0x5A, image_bytes);
            render_with(&view, store_slice, &st, img, image_bytes);
            TU_CHECK(&tally, memcmp(img, ref, image_bytes) == 0, "%s, slabs of %u: the slice-store render differs",
                     views[v].name, n);
            free(st.words);
        }
        printf("  %-28s principal axis %c, %u slices: identical for slabs of 1, 2, 3, 7, %u%s\n", views[v].name,
               "xyz"[view.axis], view.nk, t.nz, view.axis == VSH_AXIS_Z ? " and the 3-slice window" : "");
        free(ref);
        free(img);
    }
    tu_tally_done(&tally);
    free(whole);
    free(sh.tables);
    free(sh.materials);
    free(t.data);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_normalize_slabs),
        cmocka_unit_test(test_missing_halo_is_seen),
        cmocka_unit_test(test_render_slabs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
