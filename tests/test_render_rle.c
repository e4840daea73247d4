/* test_render_rle.c - the run-length renderer (rle.h) against the full-slice renderer (render.h): same bits, fewer visits. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/fixture.h"
#include "support/testutil.h"

enum { NM = 8 };

/* A packed test volume and its classification. */
typedef struct vol {
    uint32_t n[3];
    uint32_t *words;
    uint8_t opacity[NM * 256];
} vol;

/* Scalar field of a kind: 0 a soft sphere shell, 1 random blobs, 2 a cube
 * with a hole, at dims n; normalized with an 8-material map (value >> 5). */
static void vol_make(vol *v, int kind, const uint32_t n[3], tu_rng *r)
{
    const size_t count = (size_t)n[0] * n[1] * n[2];
    uint8_t *s = tu_alloc(count), map[256];
    double cx[6], cy[6], cz[6], rad[6];
    for (int b = 0; b < 6; b++) {
        cx[b] = tu_unit(r) * n[0];
        cy[b] = tu_unit(r) * n[1];
        cz[b] = tu_unit(r) * n[2];
        rad[b] = 1.5 + tu_unit(r) * (double)n[0] / 3.0;
    }
    for (uint32_t z = 0; z < n[2]; z++)
        for (uint32_t y = 0; y < n[1]; y++)
            for (uint32_t x = 0; x < n[0]; x++) {
                double dx = x - (n[0] - 1) / 2.0, dy = y - (n[1] - 1) / 2.0, dz = z - (n[2] - 1) / 2.0, val = 0;
                if (kind == 0) {
                    double d = __builtin_sqrt(dx * dx + dy * dy + dz * dz), R = n[0] * 0.4;
                    val = d < R ? 255.0 : d < R + 3 ? 255.0 * (R + 3 - d) / 3.0 : 0.0;
                } else if (kind == 1) {
                    for (int b = 0; b < 6; b++) {
                        double ex = x - cx[b], ey = y - cy[b], ez = z - cz[b];
                        double d = __builtin_sqrt(ex * ex + ey * ey + ez * ez);
                        if (d < rad[b])
                            val += 255.0 * (1.0 - d / rad[b]);
                    }
                    val = val > 255 ? 255 : val;
                } else {
                    int inside = __builtin_fabs(dx) < n[0] * 0.35 && __builtin_fabs(dy) < n[1] * 0.35
                              && __builtin_fabs(dz) < n[2] * 0.35;
                    int hole = dx * dx + dy * dy < n[0] * n[0] * 0.02;
                    val = inside && !hole ? 200.0 + tu_below(r, 56) : tu_below(r, 40);
                }
                s[((size_t)z * n[1] + y) * n[0] + x] = (uint8_t)val;
            }
    for (int i = 0; i < 256; i++)
        map[i] = (uint8_t)(i >> 5);
    vsh_volume vv = {s, VSH_SCALAR_U8, n[0], n[1], n[2]};
    vsh_normalize_params p;
    memset(&p, 0, sizeof p);
    p.classify = map;
    p.classify_shift = 0;
    p.weight_q8[0] = p.weight_q8[1] = p.weight_q8[2] = 256; /* 1.0 in UQ8.8 */
    p.mag_shift = 0;
    memcpy(v->n, n, sizeof v->n);
    v->words = tu_alloc(count * 4u);
    assert_int_equal(vsh_normalize(&vv, &p, v->words, count), VSH_OK);
    free(s);
}

/* Materials: 0 and 1 transparent, then rising alpha (7 is opaque). */
static void materials(vsh_material m[NM])
{
    static const uint8_t alpha[NM] = {0, 0, 12, 40, 90, 150, 220, 255};
    for (int i = 0; i < NM; i++) {
        m[i].ka = VSH_UQ15_ONE / 8u;
        m[i].kd = VSH_UQ15_ONE - VSH_UQ15_ONE / 8u;
        m[i].r = (uint8_t)(255 - 20 * i);
        m[i].g = (uint8_t)(100 + 15 * i);
        m[i].b = (uint8_t)(30 * i);
        m[i].a = alpha[i];
    }
}

typedef struct full_ctx {
    vsh_render_source src;
} full_ctx;

static void params_of(vsh_render_params *p, const uint32_t n[3], const int dir[3], const int up[3], uint32_t thr,
                      const unsigned sp[3])
{
    memset(p, 0, sizeof *p);
    p->nx = n[0];
    p->ny = n[1];
    p->nz = n[2];
    for (int a = 0; a < 3; a++) {
        p->spacing[a] = (uint16_t)(sp[a] * 256u); /* UQ8.8 */
        p->dir[a] = dir[a];
        p->up[a] = up[a];
    }
    p->width = 61;
    p->height = 47;
    p->ert_threshold = thr;
}

/* Renders both ways; checks images, intermediate images and sample counts. */
static void compare(tu_tally *t, const vsh_render_view *view, const vsh_rle_volume *rle, vsh_render_slice_fn slice,
                    void *slice_ctx, vsh_rle_span_fn span, void *span_ctx, const char *what,
                    unsigned long long *visited_total, unsigned long long *full_total)
{
    size_t wf = 0, wr = 0, ib = 0;
    assert_int_equal(vsh_render_workspace_size(view, &wf), VSH_OK);
    assert_int_equal(vsh_render_rle_workspace_size(view, &wr), VSH_OK);
    assert_int_equal(vsh_render_image_size(view, &ib), VSH_OK);
    uint32_t *a = tu_alloc(wf), *b = tu_alloc(wr);
    uint8_t *ia = tu_alloc(ib), *ibb = tu_alloc(ib);
    vsh_render_stats fs;
    vsh_rle_stats rs;
    assert_int_equal(vsh_render(view, slice, slice_ctx, a, wf, ia, ib, &fs), VSH_OK);
    assert_int_equal(vsh_render_rle(view, rle, span, span_ctx, b, wr, ibb, ib, &rs), VSH_OK);
    TU_CHECK(t, memcmp(ia, ibb, ib) == 0, "%s: images differ", what);
    TU_CHECK(t, memcmp(a, b, (size_t)view->inter_w * view->inter_h * 8u) == 0, "%s: intermediate images differ", what);
    TU_CHECK(t, fs.samples == rs.samples, "%s: samples %llu (full) vs %llu (rle)", what,
             (unsigned long long)fs.samples, (unsigned long long)rs.samples);
    TU_CHECK(t, rs.shaded <= rs.visited, "%s: shaded %llu > visited %llu", what, (unsigned long long)rs.shaded,
             (unsigned long long)rs.visited);
    TU_CHECK(t, rs.slices == view->nk, "%s: %u slices", what, rs.slices);
    *visited_total += rs.visited;
    *full_total += (unsigned long long)view->ni * view->nj * view->nk;
    free(a);
    free(b);
    free(ia);
    free(ibb);
}

static const int dirs[10][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1},
                                {0, 0, -1}, {3, -5, 7}, {-7, 2, 3}, {4, 9, -2}, {-5, -5, -5}};
static const int ups[10][3] = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0},
                               {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}};

/* The 8 test materials, their table (returned: the caller frees it) and the
 * fixture's table shaders over it, one-sided, lit from (300, -500, 800). */
static uint32_t *lit_shaders(vsh_material m[NM], fx_shaders *sh)
{
    size_t mb = 0;
    materials(m);
    uint32_t *mt = fx_material_table(m, NM, &mb);
    fx_shaders_init(sh, NULL, mt, mb, NM, VSH_ONE_SIDED);
    vsh_light light;
    assert_int_equal(vsh_light_from_vector(300, -500, 800, &light), VSH_OK);
    fx_shaders_set_light(sh, light);
    return mt;
}

/* The run-length volume of v (dims n, its opacity, NM materials) with the
 * given copies, in memory of exactly the measured size (returned: the caller
 * frees it); the build must use all of it. */
static void *rle_of(const vol *v, const uint32_t n[3], uint32_t copies, vsh_rle_volume *rle)
{
    const size_t count = (size_t)n[0] * n[1] * n[2];
    size_t bytes = 0;
    assert_int_equal(vsh_rle_measure(v->words, count, n[0], n[1], n[2], v->opacity, NM, copies, &bytes), VSH_OK);
    void *mem = tu_alloc(bytes);
    assert_int_equal(vsh_rle_build(rle, v->words, count, n[0], n[1], n[2], v->opacity, NM, copies, mem, bytes),
                     VSH_OK);
    assert_int_equal(rle->bytes, bytes);
    return mem;
}

/* Every view, threshold, volume kind and table kernel: bit-identical to render.h. */
static void test_same_bits_shaders(void **state)
{
    (void)state;
    tu_rng r;
    tu_seed(&r, 0x51E1u);
    vsh_material m[NM];
    fx_shaders sh;
    uint32_t *mt = lit_shaders(m, &sh);
    static const uint32_t thr[4] = {1u, 30000u, VSH_RENDER_ERT_DEFAULT, VSH_RENDER_ERT_MAX};
    static const unsigned spacing[2][3] = {{1, 1, 1}, {1, 2, 3}};
    tu_tally t;
    tu_tally_init(&t, "rle render = full render (table kernels)");
    unsigned long long visited = 0, full = 0;
    for (int kind = 0; kind < 3; kind++) {
        const uint32_t n[3] = {23u + (uint32_t)kind, 19u, 17u + 2u * (uint32_t)kind};
        vol v;
        vol_make(&v, kind, n, &r);
        for (int i = 0; i < NM * 256; i++)
            v.opacity[i] = m[i >> 8].a;
        /* two copies (axis y reads its slice's lines ny apart) and all three (axis y streams x runs by y) */
        const uint32_t copies = kind == 1 ? VSH_RLE_BOTH : VSH_RLE_ALL;
        vsh_rle_volume rle;
        void *mem = rle_of(&v, n, copies, &rle);
        for (int s = 0; s < FX_NSH; s++)
            for (int d = 0; d < 10; d++)
                for (int q = 0; q < 4; q++) {
                    if (s > 0 && q != 2 && d > 5) /* every threshold for every view on the first kernel */
                        continue;
                    vsh_render_params p;
                    vsh_render_view view;
                    params_of(&p, n, dirs[d], ups[d], thr[q], spacing[d & 1]);
                    assert_int_equal(vsh_render_view_init(&view, &p), VSH_OK);
                    vsh_render_source src = {v.words, n[0], n[1], n[2], &sh.sh[s], NULL, NULL};
                    char what[96];
                    snprintf(what, sizeof what, "kind %d copies %u %s dir %d thr %u", kind, copies,
                             fx_shader_names[s], d, thr[q]);
                    compare(&t, &view, &rle, vsh_render_shade_voxels, &src, vsh_rle_span_shader, &sh.sh[s], what,
                            &visited, &full);
                }
        free(mem);
        free(v.words);
    }
    printf("  rle walked %.1f %% of the voxels the full path shades\n", 100.0 * (double)visited / (double)full);
    TU_CHECK(&t, visited < full, "visited %llu of %llu", visited, full);
    tu_tally_done(&t);
    fx_shaders_free(&sh);
    free(mt);
}

static vsh_status plan_span(const void *plan, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    return vsh_plan_shade((const vsh_plan *)plan, voxels, rgba, n);
}

/* A shading plan with an opacity ramp (alpha by material and magnitude), two lights and specular. */
static void test_same_bits_plan(void **state)
{
    (void)state;
    tu_rng r;
    tu_seed(&r, 0x9A11u);
    vsh_scene_material sm[NM];
    vsh_material m[NM];
    materials(m);
    for (int i = 0; i < NM; i++) {
        memset(&sm[i], 0, sizeof sm[i]);
        sm[i].ka = m[i].ka;
        sm[i].kd = m[i].kd;
        sm[i].ks = i > 4 ? VSH_UQ15_ONE / 3u : 0u;
        sm[i].shininess = 12;
        sm[i].r = m[i].r;
        sm[i].g = m[i].g;
        sm[i].b = m[i].b;
        sm[i].a = m[i].a;
        sm[i].mag_lo = (uint8_t)(i > 3 ? 4 : 0);
        sm[i].mag_hi = (uint8_t)(i > 3 ? 30 : 0);
    }
    vsh_scene_light lights[2] = {{{300, -500, 800}, {VSH_UQ15_ONE, VSH_UQ15_ONE, VSH_UQ15_ONE}, VSH_UQ15_ONE},
                                 {{-900, 100, 200}, {VSH_UQ15_ONE, VSH_UQ15_ONE / 2u, 0}, VSH_UQ15_ONE / 2u}};
    size_t tb = 0;
    /* PAPER128 when this build has its plan kernels (VSH_OPT_PLAN_LAYOUTS), else QUARTER. */
    const vsh_layout plan_layout = (VSH_OPT_PLAN_LAYOUTS & (1u << VSH_LAYOUT_PAPER128)) ? VSH_LAYOUT_PAPER128 : VSH_LAYOUT_QUARTER;
    vsh_q14 *tables = fx_tables(plan_layout, &tb);
    tu_tally t;
    tu_tally_init(&t, "rle render = full render (shading plan, opacity ramp)");
    unsigned long long visited = 0, full = 0;
    const uint32_t n[3] = {21, 24, 18};
    vol v;
    vol_make(&v, 1, n, &r);
    /* plan.h's opacity rule, written out here independently of plan.c */
    for (uint32_t mat = 0; mat < NM; mat++)
        for (uint32_t g = 0; g < 256; g++) {
            uint32_t a = sm[mat].a, lo = sm[mat].mag_lo, hi = sm[mat].mag_hi;
            if (hi != 0 && g < hi)
                a = g <= lo ? 0u : (a * (g - lo) + (hi - lo) / 2u) / (hi - lo);
            v.opacity[mat * 256 + g] = (uint8_t)a;
        }
    size_t bytes = 0, count = (size_t)n[0] * n[1] * n[2];
    assert_int_equal(vsh_rle_measure(v.words, count, n[0], n[1], n[2], v.opacity, NM, VSH_RLE_ALL, &bytes), VSH_OK);
    void *mem = tu_alloc(bytes);
    vsh_rle_volume rle;
    assert_int_equal(vsh_rle_build(&rle, v.words, count, n[0], n[1], n[2], v.opacity, NM, VSH_RLE_ALL, mem, bytes),
                     VSH_OK);
    for (int d = 0; d < 10; d++) {
        vsh_render_params p;
        vsh_render_view view;
        const unsigned sp[3] = {1, 1, 1};
        params_of(&p, n, dirs[d], ups[d], VSH_RENDER_ERT_DEFAULT, sp);
        assert_int_equal(vsh_render_view_init(&view, &p), VSH_OK);
        vsh_scene sc;
        memset(&sc, 0, sizeof sc);
        sc.layout = plan_layout;
        sc.tables = tables;
        sc.table_bytes = tb;
        sc.lights = lights;
        sc.n_lights = 2;
        sc.materials = sm;
        sc.n_materials = NM;
        for (int a = 0; a < 3; a++)
            sc.view[a] = dirs[d][a];
        sc.ambient = VSH_UQ15_ONE;
        sc.sides = VSH_ONE_SIDED;
        sc.effects = VSH_EFFECTS_ALL;
        sc.depth_front = sc.depth_back = VSH_UQ15_ONE;
        size_t pw = fx_plan_workspace_size(&sc);
        assert_true(pw > 0);
        uint32_t *ws = tu_alloc(pw);
        vsh_plan plan;
        assert_int_equal(vsh_plan_build(&plan, &sc, ws, pw), VSH_OK);
        assert_true(plan.opacity != NULL);
        assert_memory_equal(plan.opacity, v.opacity, sizeof v.opacity);
        vsh_render_source src = {v.words, n[0], n[1], n[2], NULL, NULL, NULL};
        src.span = plan_span;
        src.span_ctx = &plan;
        char what[64];
        snprintf(what, sizeof what, "plan dir %d", d);
        compare(&t, &view, &rle, vsh_render_shade_voxels, &src, vsh_rle_span_plan, &plan, what, &visited, &full);
        free(ws);
    }
    tu_tally_done(&t);
    free(mem);
    free(v.words);
    free(tables);
}

/* The comparison can fail: a classification that drops visible voxels changes the image. */
static void test_wrong_classification_differs(void **state)
{
    (void)state;
    tu_rng r;
    tu_seed(&r, 0xD1FFu);
    vsh_material m[NM];
    materials(m);
    size_t mb = 0;
    uint32_t *mt = fx_material_table(m, NM, &mb);
    fx_shaders sh;
    fx_shaders_init(&sh, NULL, mt, mb, NM, VSH_ONE_SIDED);
    vsh_light light;
    assert_int_equal(vsh_light_from_vector(1, 1, 1, &light), VSH_OK);
    fx_shaders_set_light(&sh, light);
    const uint32_t n[3] = {20, 20, 20};
    vol v;
    vol_make(&v, 0, n, &r);
    for (int i = 0; i < NM * 256; i++)
        v.opacity[i] = (i >> 8) == 7 ? 0 : m[i >> 8].a; /* drops the opaque material */
    size_t bytes = 0, count = 8000;
    assert_int_equal(vsh_rle_measure(v.words, count, 20, 20, 20, v.opacity, NM, VSH_RLE_BOTH, &bytes), VSH_OK);
    void *mem = tu_alloc(bytes);
    vsh_rle_volume rle;
    assert_int_equal(vsh_rle_build(&rle, v.words, count, 20, 20, 20, v.opacity, NM, VSH_RLE_BOTH, mem, bytes), VSH_OK);
    vsh_render_params p;
    vsh_render_view view;
    const unsigned sp[3] = {1, 1, 1};
    params_of(&p, n, dirs[4], ups[4], VSH_RENDER_ERT_DEFAULT, sp);
    assert_int_equal(vsh_render_view_init(&view, &p), VSH_OK);
    size_t wf = 0, wr = 0, ib = 0;
    assert_int_equal(vsh_render_workspace_size(&view, &wf), VSH_OK);
    assert_int_equal(vsh_render_rle_workspace_size(&view, &wr), VSH_OK);
    assert_int_equal(vsh_render_image_size(&view, &ib), VSH_OK);
    uint32_t *a = tu_alloc(wf), *b = tu_alloc(wr);
    uint8_t *ia = tu_alloc(ib), *ibb = tu_alloc(ib);
    vsh_render_source src = {v.words, n[0], n[1], n[2], &sh.sh[0], NULL, NULL};
    assert_int_equal(vsh_render(&view, vsh_render_shade_voxels, &src, a, wf, ia, ib, NULL), VSH_OK);
    assert_int_equal(vsh_render_rle(&view, &rle, vsh_rle_span_shader, &sh.sh[0], b, wr, ibb, ib, NULL), VSH_OK);
    assert_true(memcmp(ia, ibb, ib) != 0);
    free(a);
    free(b);
    free(ia);
    free(ibb);
    free(mem);
    free(v.words);
    fx_shaders_free(&sh);
    free(mt);
}

/* Runs as built: a hand-made line decodes to the expected pairs and words. */
static void test_runs_layout(void **state)
{
    (void)state;
    /* 8 x 2 x 1: material 1 kept (alpha 9), material 0 dropped */
    uint32_t w[16];
    static const int keep[16] = {0, 1, 1, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
    uint8_t op[2 * 256];
    memset(op, 0, sizeof op);
    memset(op + 256, 9, 256);
    for (int i = 0; i < 16; i++)
        w[i] = vsh_voxel_pack((uint32_t)keep[i], 5, (uint32_t)i, 0);
    size_t bytes = 0, bound = 0;
    assert_int_equal(vsh_rle_measure(w, 16, 8, 2, 1, op, 2, VSH_RLE_BOTH, &bytes), VSH_OK);
    assert_int_equal(vsh_rle_bound(8, 2, 1, VSH_RLE_BOTH, &bound), VSH_OK);
    /* x runs: 2 lines (24 B of tables), 2 + 1 pairs, 12 words; y runs: 8 lines (72 B), 8 pairs, 12 words */
    assert_int_equal(bytes, 24u + 12u + 48u + 72u + 32u + 48u);
    assert_true(bound >= bytes);
    uint32_t mem[64];
    vsh_rle_volume rle;
    assert_int_equal(vsh_rle_build(&rle, w, 16, 8, 2, 1, op, 2, VSH_RLE_BOTH, mem, sizeof mem), VSH_OK);
    assert_int_equal(rle.kept, 12);
    assert_int_equal(rle.x_runs.n_lines, 2);
    assert_int_equal(rle.x_runs.line_pair[1], 2);
    assert_int_equal(rle.x_runs.line_pair[2], 3);
    static const uint16_t px[6] = {1, 2, 3, 2, 0, 8};
    assert_memory_equal(rle.x_runs.pairs, px, sizeof px);
    static const uint32_t phi[12] = {1, 2, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
    for (int i = 0; i < 12; i++)
        assert_int_equal(vsh_voxel_phi(rle.x_runs.words[i]), phi[i]);
    assert_int_equal(rle.y_runs.n_lines, 8);
    /* y line x = 0: (0, 1) dropped, kept -> skip 1 count 1; x = 1: both kept */
    assert_int_equal(rle.y_runs.pairs[0], 1);
    assert_int_equal(rle.y_runs.pairs[1], 1);
    assert_int_equal(rle.y_runs.pairs[2], 0);
    assert_int_equal(rle.y_runs.pairs[3], 2);
}

/* Line order of the three copies: every voxel kept, its position in its
 * phi and theta codes, so each copy's words spell out the order of its lines. */
static void test_copy_order(void **state)
{
    (void)state;
    enum { NX = 3, NY = 4, NZ = 2 };
    uint32_t w[NX * NY * NZ];
    uint8_t op[256];
    memset(op, 7, sizeof op);
    for (uint32_t z = 0; z < NZ; z++)
        for (uint32_t y = 0; y < NY; y++)
            for (uint32_t x = 0; x < NX; x++)
                w[x + NX * (y + NY * z)] = vsh_voxel_pack(0, 5, x + 16u * y, z);
    size_t bytes = 0, two = 0;
    assert_int_equal(vsh_rle_measure(w, NX * NY * NZ, NX, NY, NZ, op, 1, VSH_RLE_ALL, &bytes), VSH_OK);
    assert_int_equal(vsh_rle_measure(w, NX * NY * NZ, NX, NY, NZ, op, 1, VSH_RLE_BOTH, &two), VSH_OK);
    /* x runs by y: the x-run copy again, 8 (ny nz + 1) + 4 ny nz + 4 nx ny nz bytes */
    assert_int_equal(bytes - two, 8u * (NY * NZ + 1u) + 4u * NY * NZ + 4u * NX * NY * NZ);
    uint32_t mem[256];
    assert_true(bytes <= sizeof mem);
    vsh_rle_volume rle;
    assert_int_equal(vsh_rle_build(&rle, w, NX * NY * NZ, NX, NY, NZ, op, 1, VSH_RLE_ALL, mem, sizeof mem), VSH_OK);
    assert_int_equal(rle.bytes, bytes);
    assert_int_equal(rle.flags, VSH_RLE_ALL);
    uint32_t i = 0;
    for (uint32_t z = 0; z < NZ; z++) /* x runs: line y + ny z */
        for (uint32_t y = 0; y < NY; y++)
            for (uint32_t x = 0; x < NX; x++, i++) {
                assert_int_equal(rle.x_runs.words[i], w[x + NX * (y + NY * z)]);
                assert_int_equal(rle.x_runs.line_word[y + NY * z], (y + NY * z) * NX);
            }
    i = 0;
    for (uint32_t y = 0; y < NY; y++) /* x runs by y: line z + nz y */
        for (uint32_t z = 0; z < NZ; z++)
            for (uint32_t x = 0; x < NX; x++, i++) {
                assert_int_equal(rle.xy_runs.words[i], w[x + NX * (y + NY * z)]);
                assert_int_equal(rle.xy_runs.line_word[z + NZ * y], (z + NZ * y) * NX);
            }
    i = 0;
    for (uint32_t x = 0; x < NX; x++) /* y runs: line z + nz x */
        for (uint32_t z = 0; z < NZ; z++)
            for (uint32_t y = 0; y < NY; y++, i++) {
                assert_int_equal(rle.y_runs.words[i], w[x + NX * (y + NY * z)]);
                assert_int_equal(rle.y_runs.line_word[z + NZ * x], (z + NZ * x) * NY);
            }
    assert_int_equal(rle.xy_runs.n_lines, NY * NZ);
    assert_int_equal(rle.y_runs.n_lines, NX * NZ);
    size_t bound = 0, bound_two = 0;
    assert_int_equal(vsh_rle_bound(NX, NY, NZ, VSH_RLE_ALL, &bound), VSH_OK);
    assert_int_equal(vsh_rle_bound(NX, NY, NZ, VSH_RLE_BOTH, &bound_two), VSH_OK);
    assert_true(bound >= bytes && bound > bound_two);
    assert_int_equal(vsh_rle_measure(w, NX * NY * NZ, NX, NY, NZ, op, 1, 0x8u, &bytes), VSH_ERR_RANGE);
}

/* Nothing visible: zero kept voxels render black, with zero samples. */
static void test_nothing_visible(void **state)
{
    (void)state;
    uint32_t w[27];
    uint8_t op[256];
    memset(op, 0, sizeof op);
    for (int i = 0; i < 27; i++)
        w[i] = vsh_voxel_pack(0, 7, 3, 4);
    uint32_t mem[64];
    vsh_rle_volume rle;
    assert_int_equal(vsh_rle_build(&rle, w, 27, 3, 3, 3, op, 1, VSH_RLE_BOTH, mem, sizeof mem), VSH_OK);
    assert_int_equal(rle.kept, 0);
    vsh_render_params p;
    vsh_render_view view;
    const uint32_t n[3] = {3, 3, 3};
    const unsigned sp[3] = {1, 1, 1};
    params_of(&p, n, dirs[7], ups[7], VSH_RENDER_ERT_DEFAULT, sp);
    assert_int_equal(vsh_render_view_init(&view, &p), VSH_OK);
    size_t wr = 0, ib = 0;
    assert_int_equal(vsh_render_rle_workspace_size(&view, &wr), VSH_OK);
    assert_int_equal(vsh_render_image_size(&view, &ib), VSH_OK);
    uint32_t *ws = tu_alloc(wr);
    uint8_t *img = tu_alloc(ib), *zero = calloc(1, ib);
    memset(img, 0xAB, ib);
    vsh_rle_stats st;
    assert_int_equal(vsh_render_rle(&view, &rle, vsh_rle_span_shader, NULL, ws, wr, img, ib, &st), VSH_OK);
    assert_memory_equal(img, zero, ib);
    assert_int_equal(st.samples, 0);
    assert_int_equal(st.shaded, 0);
    free(ws);
    free(img);
    free(zero);
}

static vsh_status failing_span(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    (void)ctx;
    (void)k;
    (void)voxels;
    (void)rgba;
    (void)n;
    return VSH_ERR_LAYOUT;
}

static void test_errors(void **state)
{
    (void)state;
    uint32_t w[64];
    uint8_t op[256];
    memset(op, 1, sizeof op);
    for (int i = 0; i < 64; i++)
        w[i] = vsh_voxel_pack(0, 1, 1, 1);
    size_t bytes = 0;
    uint32_t mem[512];
    vsh_rle_volume rle, keep;
    memset(&keep, 0x5A, sizeof keep);
    rle = keep;
    assert_int_equal(vsh_rle_measure(NULL, 64, 4, 4, 4, op, 1, VSH_RLE_BOTH, &bytes), VSH_ERR_NULL);
    assert_int_equal(vsh_rle_measure(w, 64, 4, 4, 4, NULL, 1, VSH_RLE_BOTH, &bytes), VSH_ERR_NULL);
    assert_int_equal(vsh_rle_measure(w, 64, 4, 4, 4, op, 1, VSH_RLE_BOTH, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_rle_measure(w, 64, 0, 4, 4, op, 1, VSH_RLE_BOTH, &bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_rle_measure(w, 64, 4097, 4, 4, op, 1, VSH_RLE_BOTH, &bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_rle_measure(w, 64, 4, 4, 4, op, 0, VSH_RLE_BOTH, &bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_rle_measure(w, 64, 4, 4, 4, op, 257, VSH_RLE_BOTH, &bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_rle_measure(w, 64, 4, 4, 4, op, 1, 0, &bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_rle_measure(w, 64, 4, 4, 4, op, 1, 8, &bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_rle_measure(w, 63, 4, 4, 4, op, 1, VSH_RLE_BOTH, &bytes), VSH_ERR_SIZE);
    assert_int_equal(vsh_rle_measure(w, 64, 4, 4, 4, op, 1, VSH_RLE_BOTH, &bytes), VSH_OK);
    assert_int_equal(vsh_rle_build(&rle, w, 64, 4, 4, 4, op, 1, VSH_RLE_BOTH, mem, bytes - 4), VSH_ERR_SIZE);
    assert_int_equal(vsh_rle_build(&rle, w, 64, 4, 4, 4, op, 1, VSH_RLE_BOTH, (char *)mem + 2, bytes), VSH_ERR_ALIGN);
    assert_int_equal(vsh_rle_build(&rle, w, 64, 4, 4, 4, op, 1, VSH_RLE_BOTH, w, bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_rle_build(NULL, w, 64, 4, 4, 4, op, 1, VSH_RLE_BOTH, mem, bytes), VSH_ERR_NULL);
    assert_int_equal(vsh_rle_build(&rle, w, 64, 4, 4, 4, op, 1, VSH_RLE_BOTH, NULL, bytes), VSH_ERR_NULL);
    assert_memory_equal(&rle, &keep, sizeof rle); /* nothing written on an error */
    assert_int_equal(vsh_rle_bound(4096, 4096, 4096, VSH_RLE_BOTH, &bytes), VSH_ERR_OVERFLOW);
    assert_int_equal(vsh_rle_bound(4, 4, 0, VSH_RLE_BOTH, &bytes), VSH_ERR_RANGE);
    assert_int_equal(vsh_rle_bound(4, 4, 4, VSH_RLE_BOTH, NULL), VSH_ERR_NULL);

    /* only the x runs: principal axis x is refused, z renders */
    assert_int_equal(vsh_rle_build(&rle, w, 64, 4, 4, 4, op, 1, VSH_RLE_X_RUNS, mem, sizeof mem), VSH_OK);
    vsh_render_params p;
    vsh_render_view vx, vz;
    const uint32_t n[3] = {4, 4, 4};
    const unsigned sp[3] = {1, 1, 1};
    params_of(&p, n, dirs[0], ups[0], VSH_RENDER_ERT_DEFAULT, sp);
    assert_int_equal(vsh_render_view_init(&vx, &p), VSH_OK);
    params_of(&p, n, dirs[4], ups[4], VSH_RENDER_ERT_DEFAULT, sp);
    assert_int_equal(vsh_render_view_init(&vz, &p), VSH_OK);
    size_t wr = 0, ib = 0;
    assert_int_equal(vsh_render_rle_workspace_size(&vz, &wr), VSH_OK);
    assert_int_equal(vsh_render_image_size(&vz, &ib), VSH_OK);
    uint32_t *ws = tu_alloc(wr + 8);
    uint8_t *img = tu_alloc(ib);
    size_t dummy;
    assert_int_equal(vsh_render_rle_workspace_size(NULL, &dummy), VSH_ERR_NULL);
    assert_int_equal(vsh_render_rle_workspace_size(&vz, NULL), VSH_ERR_NULL);
    vsh_render_view bad = vz;
    bad.axis = (vsh_axis)3;
    assert_int_equal(vsh_render_rle_workspace_size(&bad, &dummy), VSH_ERR_RANGE);
    assert_int_equal(vsh_render_rle(&vx, &rle, failing_span, NULL, ws, wr, img, ib, NULL), VSH_ERR_RANGE);
    assert_int_equal(vsh_render_rle(&vz, &rle, failing_span, NULL, ws, wr, img, ib, NULL), VSH_ERR_LAYOUT);
    assert_int_equal(vsh_render_rle(&vz, &rle, failing_span, NULL, ws, wr - 1, img, ib, NULL), VSH_ERR_SIZE);
    assert_int_equal(vsh_render_rle(&vz, &rle, failing_span, NULL, (char *)ws + 2, wr, img, ib, NULL), VSH_ERR_ALIGN);
    assert_int_equal(vsh_render_rle(&vz, &rle, failing_span, NULL, ws, wr, img, ib - 1, NULL), VSH_ERR_SIZE);
    assert_int_equal(vsh_render_rle(&vz, &rle, failing_span, NULL, ws, wr, (uint8_t *)ws, ib, NULL), VSH_ERR_RANGE);
    assert_int_equal(vsh_render_rle(&vz, NULL, failing_span, NULL, ws, wr, img, ib, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_render_rle(&vz, &rle, NULL, NULL, ws, wr, img, ib, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_render_rle(NULL, &rle, failing_span, NULL, ws, wr, img, ib, NULL), VSH_ERR_NULL);
    assert_int_equal(vsh_render_rle(&vz, &rle, failing_span, NULL, ws, wr, NULL, ib, NULL), VSH_ERR_NULL);
    /* only the x runs by y: axis y renders (and the failing span is reached), x and z are refused */
    vsh_render_view vy;
    params_of(&p, n, dirs[2], ups[2], VSH_RENDER_ERT_DEFAULT, sp);
    assert_int_equal(vsh_render_view_init(&vy, &p), VSH_OK);
    assert_int_equal(vy.axis, VSH_AXIS_Y);
    vsh_rle_volume only_xy;
    assert_int_equal(vsh_rle_build(&only_xy, w, 64, 4, 4, 4, op, 1, VSH_RLE_XY_RUNS, mem, sizeof mem), VSH_OK);
    assert_int_equal(vsh_render_rle(&vy, &only_xy, failing_span, NULL, ws, wr, img, ib, NULL), VSH_ERR_LAYOUT);
    assert_int_equal(vsh_render_rle(&vx, &only_xy, failing_span, NULL, ws, wr, img, ib, NULL), VSH_ERR_RANGE);
    assert_int_equal(vsh_render_rle(&vz, &only_xy, failing_span, NULL, ws, wr, img, ib, NULL), VSH_ERR_RANGE);
    assert_int_equal(vsh_rle_build(&rle, w, 64, 4, 4, 4, op, 1, VSH_RLE_X_RUNS, mem, sizeof mem), VSH_OK);
    vsh_rle_volume other = rle;
    other.nz = 5;
    assert_int_equal(vsh_render_rle_composite(&vz, &other, failing_span, NULL, ws, wr, NULL), VSH_ERR_RANGE);
    other = rle;
    other.x_runs.length = 3;
    assert_int_equal(vsh_render_rle_composite(&vz, &other, failing_span, NULL, ws, wr, NULL), VSH_ERR_RANGE);
    free(ws);
    free(img);
}

/* vsh_rle_copy_for_axis against a table written out from rle.h's rule, and the renderer reading
 * exactly that copy: with every other copy broken it still renders (reaching the span), with that
 * one broken it is refused, and with no copy for the axis it is refused. */
static void test_copy_for_axis(void **state)
{
    (void)state;
    /* [axis x, y, z][built 0 .. 7]: the copy, 0 for refused (VSH_ERR_RANGE) */
    static const uint32_t want[3][8] = {
        {0, 0, VSH_RLE_Y_RUNS, VSH_RLE_Y_RUNS, 0, 0, VSH_RLE_Y_RUNS, VSH_RLE_Y_RUNS},
        {0, VSH_RLE_X_RUNS, 0, VSH_RLE_X_RUNS, VSH_RLE_XY_RUNS, VSH_RLE_XY_RUNS, VSH_RLE_XY_RUNS, VSH_RLE_XY_RUNS},
        {0, VSH_RLE_X_RUNS, 0, VSH_RLE_X_RUNS, 0, VSH_RLE_X_RUNS, 0, VSH_RLE_X_RUNS},
    };
    static const int view_of_axis[3] = {0, 2, 4}; /* dirs[]: along x, y, z */
    uint32_t w[64], mem[1024];
    uint8_t op[256];
    memset(op, 1, sizeof op);
    for (int i = 0; i < 64; i++)
        w[i] = vsh_voxel_pack(0, 1, 1, 1);
    size_t all = 0;
    assert_int_equal(vsh_rle_measure(w, 64, 4, 4, 4, op, 1, VSH_RLE_ALL, &all), VSH_OK);
    assert_true(all <= sizeof mem);
    const uint32_t n[3] = {4, 4, 4};
    const unsigned sp[3] = {1, 1, 1};
    for (uint32_t a = 0; a < 3u; a++) {
        uint32_t copy;
        vsh_render_params p;
        vsh_render_view v;
        params_of(&p, n, dirs[view_of_axis[a]], ups[view_of_axis[a]], VSH_RENDER_ERT_DEFAULT, sp);
        assert_int_equal(vsh_render_view_init(&v, &p), VSH_OK);
        assert_int_equal(v.axis, (vsh_axis)a);
        size_t wr = 0, ib = 0;
        assert_int_equal(vsh_render_rle_workspace_size(&v, &wr), VSH_OK);
        assert_int_equal(vsh_render_image_size(&v, &ib), VSH_OK);
        uint32_t *ws = tu_alloc(wr);
        uint8_t *img = tu_alloc(ib);
        for (uint32_t built = 0; built < 8u; built++) {
            copy = 0xC0FFEEu;
            const vsh_status st = vsh_rle_copy_for_axis((vsh_axis)a, built, &copy);
            if (want[a][built] == 0u) {
                assert_int_equal(st, VSH_ERR_RANGE);
                assert_int_equal(copy, 0xC0FFEEu); /* nothing written */
            } else {
                assert_int_equal(st, VSH_OK);
                assert_int_equal(copy, want[a][built]);
            }
            if (built == 0u)
                continue; /* vsh_rle_build refuses no copies */
            vsh_rle_volume rle;
            assert_int_equal(vsh_rle_build(&rle, w, 64, 4, 4, 4, op, 1, built, mem, sizeof mem), VSH_OK);
            if (want[a][built] == 0u) {
                assert_int_equal(vsh_render_rle(&v, &rle, failing_span, NULL, ws, wr, img, ib, NULL), VSH_ERR_RANGE);
                continue;
            }
            vsh_rle_volume only = rle, without = rle;
            if (want[a][built] != VSH_RLE_X_RUNS)
                only.x_runs.line_pair = NULL;
            if (want[a][built] != VSH_RLE_Y_RUNS)
                only.y_runs.line_pair = NULL;
            if (want[a][built] != VSH_RLE_XY_RUNS)
                only.xy_runs.line_pair = NULL;
            if (want[a][built] == VSH_RLE_X_RUNS)
                without.x_runs.line_pair = NULL;
            else if (want[a][built] == VSH_RLE_Y_RUNS)
                without.y_runs.line_pair = NULL;
            else
                without.xy_runs.line_pair = NULL;
            /* the failing span's status: the walk reached a voxel of the copy it read */
            assert_int_equal(vsh_render_rle(&v, &only, failing_span, NULL, ws, wr, img, ib, NULL), VSH_ERR_LAYOUT);
            assert_int_equal(vsh_render_rle(&v, &without, failing_span, NULL, ws, wr, img, ib, NULL), VSH_ERR_RANGE);
        }
        /* unknown bits and axes are refused before any choice */
        copy = 0xC0FFEEu;
        assert_int_equal(vsh_rle_copy_for_axis((vsh_axis)a, VSH_RLE_ALL | 8u, &copy), VSH_ERR_RANGE);
        assert_int_equal(vsh_rle_copy_for_axis((vsh_axis)a, 0x80000000u, &copy), VSH_ERR_RANGE);
        assert_int_equal(vsh_rle_copy_for_axis((vsh_axis)a, VSH_RLE_ALL, NULL), VSH_ERR_NULL);
        assert_int_equal(copy, 0xC0FFEEu);
        free(ws);
        free(img);
    }
    uint32_t copy = 0xC0FFEEu;
    assert_int_equal(vsh_rle_copy_for_axis((vsh_axis)3, VSH_RLE_ALL, &copy), VSH_ERR_RANGE);
    assert_int_equal(vsh_rle_copy_for_axis((vsh_axis)-1, VSH_RLE_ALL, &copy), VSH_ERR_RANGE);
    assert_int_equal(copy, 0xC0FFEEu);
}

/* rle.h's span contract, checked on every call: the same gather buffer each
 * time, the colours right after its n voxels (so a slice's shading touches
 * 8 n bytes from the buffer's start: what the firmware's cache placement
 * relies on), both inside the workspace; then vsh_rle_span_shader. */
typedef struct span_check {
    const vsh_shader *sh;
    const unsigned char *ws_begin, *ws_end;
    const uint32_t *first;
    unsigned calls, moved, not_after, outside;
    size_t most;
} span_check;

static vsh_status checked_span(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    span_check *c = ctx;
    if (c->first == NULL)
        c->first = voxels;
    c->calls++;
    c->moved += voxels != c->first;
    c->not_after += rgba != voxels + n;
    c->outside += (const unsigned char *)(const void *)voxels < c->ws_begin
               || (const unsigned char *)(const void *)(rgba + n) > c->ws_end;
    if (n > c->most)
        c->most = n;
    return vsh_rle_span_shader((void *)(uintptr_t)c->sh, k, voxels, rgba, n);
}

/* The span contract in 30 renders (3 volumes, one opaque so slices gather
 * whole, 10 views), each bit-identical to the plain span's render. */
static void test_span_contract(void **state)
{
    (void)state;
    tu_rng r;
    tu_seed(&r, 0x5CA7u);
    vsh_material m[NM];
    fx_shaders sh;
    uint32_t *mt = lit_shaders(m, &sh);
    unsigned full_slices = 0;
    for (int kind = 0; kind < 3; kind++) {
        const uint32_t n[3] = {21u, 18u + (uint32_t)kind, 16u};
        vol v;
        vol_make(&v, kind, n, &r);
        for (int i = 0; i < NM * 256; i++)
            v.opacity[i] = kind == 2 ? 255u : m[i >> 8].a; /* kind 2 opaque: slices gathered whole */
        vsh_rle_volume rle;
        void *mem = rle_of(&v, n, VSH_RLE_ALL, &rle);
        for (int d = 0; d < 10; d++) {
            vsh_render_params p;
            vsh_render_view view;
            const unsigned sp[3] = {1, 1, 1};
            params_of(&p, n, dirs[d], ups[d], VSH_RENDER_ERT_MAX, sp);
            assert_int_equal(vsh_render_view_init(&view, &p), VSH_OK);
            size_t wr = 0, ib = 0;
            assert_int_equal(vsh_render_rle_workspace_size(&view, &wr), VSH_OK);
            assert_int_equal(vsh_render_image_size(&view, &ib), VSH_OK);
            uint32_t *ws = tu_alloc(wr);
            uint8_t *img = tu_alloc(ib), *plain = tu_alloc(ib);
            span_check c = {&sh.sh[0], (const unsigned char *)ws, (const unsigned char *)ws + wr, NULL, 0, 0, 0, 0, 0};
            assert_int_equal(vsh_render_rle(&view, &rle, checked_span, &c, ws, wr, img, ib, NULL), VSH_OK);
            assert_int_equal(vsh_render_rle(&view, &rle, vsh_rle_span_shader, &sh.sh[0], ws, wr, plain, ib, NULL),
                             VSH_OK);
            assert_true(c.calls > 0u);
            if (c.moved != 0u || c.not_after != 0u || c.outside != 0u)
                fail_msg("kind %d dir %d: %u calls, %u with the gather buffer moved, %u with the colours not right "
                         "after the voxels, %u outside the workspace", kind, d, c.calls, c.moved, c.not_after,
                         c.outside);
            assert_memory_equal(img, plain, ib);
            full_slices += c.most == (size_t)view.ni * view.nj; /* the worst case: colours end at the segments */
            free(ws);
            free(img);
            free(plain);
        }
        free(mem);
        free(v.words);
    }
    printf("  span contract held in 30 renders; %u of them had a slice gathered whole\n", full_slices);
    assert_true(full_slices > 0u); /* the worst case, colours ending at the segments, was among them */
    fx_shaders_free(&sh);
    free(mt);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_runs_layout),
        cmocka_unit_test(test_copy_order),
        cmocka_unit_test(test_same_bits_shaders),
        cmocka_unit_test(test_same_bits_plan),
        cmocka_unit_test(test_wrong_classification_differs),
        cmocka_unit_test(test_nothing_visible),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_copy_for_axis),
        cmocka_unit_test(test_span_contract),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
