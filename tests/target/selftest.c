/* selftest.c - the library on a MIPS target (under qemu-user) against the host's golden vectors.
 *
 * Usage: selftest [FILE.vshn]   Recomputes every golden result with the
 * target build and compares bits; with a file, also reads a normalized volume
 * that the host wrote and compares it with the target's own normalization.
 * The hard-case set (golden.h) also reports its own "hard cases: N passed,
 * N failed" line, and the renders (four views of a 24^3 volume, every pixel)
 * a "renders: N passed, N failed" line.  Ends with "N passed, N failed"; exit status 1 on any
 * failure.
 */
#include "golden.h"
#include "sys.h"
#include "volshade.h"
#include "vsh_port.h"

static uint32_t passed, failed;

static void check(int ok, const char *what, uint32_t index, uint32_t got, uint32_t want)
{
    if (ok) {
        ++passed;
        return;
    }
    if (++failed <= 20) {
        out_str("FAIL ");
        out_str(what);
        out_str(" #");
        out_u32(index);
        out_str(": got ");
        out_hex(got);
        out_str(", want ");
        out_hex(want);
        out_str("\n");
    }
}

static vsh_q14 t768[VSH_PAPER768_ENTRIES], t128[VSH_PAPER128_ENTRIES], tq[VSH_QUARTER_ENTRIES];
static vsh_q14 lut[VSH_LUT_ENTRIES];
static uint32_t mtab[8 * VSH_MATERIAL_ROW_WORDS];
static vsh_trad_material ttab[8];
static uint32_t rgba[GOLDEN_VOXELS_PER_LIGHT];
static int16_t nl[GOLDEN_VOXELS_PER_LIGHT];
static uint32_t norm[GOLDEN_NORM_VOXELS];
static uint8_t file_buf[VSH_NVOL_HEADER_BYTES + 4 * GOLDEN_NORM_VOXELS + 1];

static vsh_q14 *layout_tables(int layout)
{
    return layout == VSH_LAYOUT_PAPER768 ? t768 : layout == VSH_LAYOUT_PAPER128 ? t128 : tq;
}

static void check_tables(void)
{
    int l;
    for (l = VSH_LAYOUT_FIRST; l <= VSH_LAYOUT_LAST; ++l) {
        size_t bytes = 0;
        const vsh_q14 *rom = vsh_rom_tables((vsh_layout)l);
        uint32_t h;
        check(vsh_tables_size((vsh_layout)l, &bytes) == VSH_OK, "tables_size", (uint32_t)l, 0, 0);
        check(vsh_tables_build((vsh_layout)l, layout_tables(l), bytes) == VSH_OK, "tables_build", (uint32_t)l, 0, 0);
        h = golden_fnv_q14(layout_tables(l), bytes / 2);
        check(h == golden_table_fnv[l], "table checksum (run time)", (uint32_t)l, h, golden_table_fnv[l]);
        h = rom != NULL ? golden_fnv_q14(rom, bytes / 2) : 0u;
        check(h == golden_table_fnv[l], "table checksum (ROM)", (uint32_t)l, h, golden_table_fnv[l]);
    }
    check(vsh_material_table_build(golden_materials, GOLDEN_MATERIALS, mtab, sizeof mtab) == VSH_OK, "materials", 0, 0, 0);
    check(vsh_trad_materials_build(golden_materials, GOLDEN_MATERIALS, ttab, sizeof ttab) == VSH_OK, "trad materials", 0, 0, 0);
}

static void check_table_kernels(void)
{
    int kern, li, i;
    static const char *names[GOLDEN_TABLE_KERNELS] = { "paper768", "paper128", "quarter", "lut" };
    for (kern = 0; kern < GOLDEN_TABLE_KERNELS; ++kern) {
        for (li = 0; li < GOLDEN_LIGHTS; ++li) {
            vsh_shader s;
            vsh_shader_config c = { 0 };
            vsh_light light;
            const uint32_t at = (uint32_t)li * GOLDEN_VOXELS_PER_LIGHT;
            c.kernel = (vsh_kernel)(kern + 1);
            c.layout = kern < 3 ? (vsh_layout)(kern + 1) : VSH_LAYOUT_QUARTER;
            c.tables = layout_tables(c.layout);
            check(vsh_tables_size(c.layout, &c.table_bytes) == VSH_OK, "tables_size", 0, 0, 0);
            c.lut = lut;
            c.lut_bytes = sizeof lut;
            c.materials = mtab;
            c.material_bytes = sizeof mtab;
            c.n_materials = GOLDEN_MATERIALS;
            c.sides = (vsh_sides)golden_lights[li].sides;
            if (vsh_shader_init(&s, &c) != VSH_OK || vsh_light_from_codes(golden_lights[li].phi, golden_lights[li].theta, &light) != VSH_OK
                || vsh_shader_set_light(&s, light) != VSH_OK
                || vsh_shade(&s, golden_voxels + at, rgba, GOLDEN_VOXELS_PER_LIGHT) != VSH_OK) {
                check(0, names[kern], at, 0, 0);
                continue;
            }
            for (i = 0; i < GOLDEN_VOXELS_PER_LIGHT; ++i)
                check(rgba[i] == golden_rgba[kern][at + (uint32_t)i], names[kern], at + (uint32_t)i, rgba[i],
                      golden_rgba[kern][at + (uint32_t)i]);
            if (kern == 0 && vsh_shade_nl(&s, golden_voxels + at, nl, GOLDEN_VOXELS_PER_LIGHT) == VSH_OK)
                for (i = 0; i < GOLDEN_VOXELS_PER_LIGHT; ++i)
                    check(nl[i] == golden_nl[at + (uint32_t)i], "N.L", at + (uint32_t)i, (uint32_t)(uint16_t)nl[i],
                          (uint32_t)(uint16_t)golden_nl[at + (uint32_t)i]);
        }
    }
}

static void check_trad(void)
{
    uint32_t k;
    for (k = 0; k < GOLDEN_TRAD_CASES; ++k) {
        const golden_trad_case *t = &golden_trad[k];
        vsh_trad_shader s;
        vsh_light light;
        uint32_t out = 0;
        (void)vsh_light_from_codes(t->light.phi, t->light.theta, &light);
        (void)vsh_trad_shader_init(&s, &light, (vsh_sides)t->light.sides, ttab, sizeof ttab, GOLDEN_MATERIALS);
        (void)vsh_shade_trad_fixed(&s, &t->voxel, &out, 1);
        check(out == t->rgba, "trad_fixed", k, out, t->rgba);
    }
}

static void check_encode(void)
{
    uint32_t k;
    for (k = 0; k < GOLDEN_ENCODE_CASES; ++k) {
        const golden_encode_case *e = &golden_encode[k];
        uint32_t mag = 0, phi = 0, theta = 0, got;
        (void)vsh_encode_gradient(e->g, e->mag_shift, &mag, &phi, &theta);
        got = mag << 16 | phi << 8 | theta;
        check(got == e->expect, "encode_gradient", k, got, e->expect);
    }
}

static void check_normalize(void)
{
    vsh_volume v;
    vsh_normalize_params p;
    uint32_t i;
    v.data = golden_norm_in;
    v.type = VSH_SCALAR_S16;
    v.nx = GOLDEN_NORM_NX;
    v.ny = GOLDEN_NORM_NY;
    v.nz = GOLDEN_NORM_NZ;
    p.classify = golden_norm_classify;
    p.classify_shift = 4;
    p.weight_q8[0] = 2u * VSH_WEIGHT_ONE;
    p.weight_q8[1] = 2u * VSH_WEIGHT_ONE;
    p.weight_q8[2] = 1u * VSH_WEIGHT_ONE;
    p.mag_shift = 3;
    check(vsh_normalize(&v, &p, norm, GOLDEN_NORM_VOXELS) == VSH_OK, "normalize", 0, 0, 0);
    for (i = 0; i < GOLDEN_NORM_VOXELS; ++i)
        check(norm[i] == golden_norm_out[i], "normalize", i, norm[i], golden_norm_out[i]);
}

static void check_lights(void)
{
    uint32_t k, h = VSH_FNV_OFFSET;
    for (k = 0; k < GOLDEN_LIGHT_VECTORS; ++k) {
        vsh_light light = { 0, 0 };
        int16_t q[3] = { 0, 0, 0 };
        uint32_t got;
        int a;
        (void)vsh_light_from_vector(golden_light_in[k][0], golden_light_in[k][1], golden_light_in[k][2], &light);
        got = (uint32_t)light.phi << 8 | light.theta;
        check(got == golden_light_out[k], "light_from_vector", k, got, golden_light_out[k]);
        (void)vsh_light_vector_q14(&light, q);
        for (a = 0; a < 3; ++a) {
            uint32_t w = (uint32_t)(uint16_t)q[a];
            h = vsh_fnv1a_words(h, &w, 1);
        }
    }
    check(h == golden_light_q14_fnv, "light_vector_q14 checksum", 0, h, golden_light_q14_fnv);
}

/* ---- the hard-case set (golden.h) ------------------------------------------ */

static vsh_q14 s768[VSH_PAPER768_ENTRIES], s128[VSH_PAPER128_ENTRIES], sq[VSH_QUARTER_ENTRIES];
static uint32_t hard_mtab[GOLDEN_HARD_MATERIALS * VSH_MATERIAL_ROW_WORDS];
static vsh_trad_material hard_ttab[GOLDEN_HARD_MATERIALS];
static uint32_t hard_rgba[GOLDEN_HARD_VOXELS];
static int16_t hard_nl[GOLDEN_HARD_VOXELS];
static union {
    uint8_t u8[512];
    int8_t s8[512];
    uint16_t u16[512];
    int16_t s16[512];
} hard_vol;
static uint32_t hard_norm[512], hard_slab[512];

static vsh_q14 *sign_tables(int layout)
{
    return layout == VSH_LAYOUT_PAPER768 ? s768 : layout == VSH_LAYOUT_PAPER128 ? s128 : sq;
}

static int hard_shader(vsh_shader *s, uint32_t k, int sat, vsh_sides sides)
{
    vsh_shader_config c = { 0 };
    c.kernel = k < 3u ? (vsh_kernel)(k + 1u) : VSH_KERNEL_LUT;
    c.layout = (vsh_layout)(k % 3u + 1u);
    c.tables = sat ? sign_tables(c.layout) : layout_tables(c.layout);
    check(vsh_tables_size(c.layout, &c.table_bytes) == VSH_OK, "tables_size", 0, 0, 0);
    c.lut = lut;
    c.lut_bytes = sizeof lut;
    c.materials = hard_mtab;
    c.material_bytes = sizeof hard_mtab;
    c.n_materials = GOLDEN_HARD_MATERIALS;
    c.sides = sides;
    return vsh_shader_init(s, &c) == VSH_OK;
}

/* Pole, seam, zero-gradient and index-extreme voxels under the pole and
 * seam lights, on the real and on the saturating tables, all six shaders. */
static void check_hard_tables(void)
{
    static const char *names[2][GOLDEN_HARD_SHADERS] = {
        { "hard paper768", "hard paper128", "hard quarter", "hard lut/paper768", "hard lut/paper128", "hard lut/quarter" },
        { "hard sat paper768", "hard sat paper128", "hard sat quarter", "hard sat lut/paper768", "hard sat lut/paper128",
          "hard sat lut/quarter" },
    };
    uint32_t h, k, li, i;
    int l, sat, sides;
    check(vsh_material_table_build(golden_hard_materials, GOLDEN_HARD_MATERIALS, hard_mtab, sizeof hard_mtab) == VSH_OK,
          "hard materials", 0, 0, 0);
    check(vsh_trad_materials_build(golden_hard_materials, GOLDEN_HARD_MATERIALS, hard_ttab, sizeof hard_ttab) == VSH_OK,
          "hard trad materials", 0, 0, 0);
    h = vsh_fnv1a_words(VSH_FNV_OFFSET, hard_mtab, GOLDEN_HARD_MATERIALS * VSH_MATERIAL_ROW_WORDS);
    check(h == golden_hard_material_fnv, "hard material table checksum", 0, h, golden_hard_material_fnv);
    for (l = VSH_LAYOUT_FIRST; l <= VSH_LAYOUT_LAST; ++l)
        golden_sign_tables((vsh_layout)l, sign_tables(l));
    for (sat = 0; sat < 2; ++sat)
        for (k = 0; k < GOLDEN_HARD_SHADERS; ++k)
            for (li = 0; li < GOLDEN_HARD_LIGHTS; ++li)
                for (sides = 0; sides < 2; ++sides) {
                    const uint32_t at = (li * 2u + (uint32_t)sides) * GOLDEN_HARD_VOXELS;
                    vsh_shader s;
                    vsh_light light;
                    if (!hard_shader(&s, k, sat, (vsh_sides)sides)
                        || vsh_light_from_codes(golden_hard_lights[li].phi, golden_hard_lights[li].theta, &light) != VSH_OK
                        || vsh_shader_set_light(&s, light) != VSH_OK
                        || vsh_shade(&s, golden_hard_voxels, hard_rgba, GOLDEN_HARD_VOXELS) != VSH_OK
                        || vsh_shade_nl(&s, golden_hard_voxels, hard_nl, GOLDEN_HARD_VOXELS) != VSH_OK) {
                        check(0, names[sat][k], at, 0, 0);
                        continue;
                    }
                    for (i = 0; i < GOLDEN_HARD_VOXELS; ++i) {
                        uint32_t want = sat ? golden_hard_sat_rgba[at + i] : golden_hard_rgba[k][at + i];
                        int16_t want_nl = sat ? golden_hard_sat_nl[at + i] : golden_hard_nl[at + i];
                        check(hard_rgba[i] == want, names[sat][k], at + i, hard_rgba[i], want);
                        check(hard_nl[i] == want_nl, names[sat][k], at + i, (uint32_t)(uint16_t)hard_nl[i],
                              (uint32_t)(uint16_t)want_nl);
                    }
                }
}

static void check_hard_trad(void)
{
    uint32_t k;
    for (k = 0; k < GOLDEN_HARD_TRAD_CASES; ++k) {
        const golden_trad_case *t = &golden_hard_trad[k];
        vsh_trad_shader s;
        vsh_light light;
        uint32_t out = 0;
        vsh_q14 nlq = 0;
        (void)vsh_light_from_codes(t->light.phi, t->light.theta, &light);
        check(vsh_trad_shader_init(&s, &light, (vsh_sides)t->light.sides, hard_ttab, sizeof hard_ttab,
                                   GOLDEN_HARD_MATERIALS) == VSH_OK, "hard trad shader", k, 0, 0);
        (void)vsh_shade_trad_fixed(&s, &t->voxel, &out, 1);
        (void)vsh_shade_nl_trad_fixed(&s, &t->voxel, &nlq, 1);
        check(out == t->rgba, "hard trad_fixed", k, out, t->rgba);
        check(nlq == golden_hard_trad_nl[k], "hard trad_fixed N.L", k, (uint32_t)(uint16_t)nlq,
              (uint32_t)(uint16_t)golden_hard_trad_nl[k]);
    }
}

static void check_hard_encode(void)
{
    uint32_t k;
    for (k = 0; k < GOLDEN_HARD_ENCODES; ++k) {
        const golden_encode_case *e = &golden_hard_encode[k];
        uint32_t mag = 0, phi = 0, theta = 0, got;
        check(vsh_encode_gradient(e->g, e->mag_shift, &mag, &phi, &theta) == VSH_OK, "hard encode status", k, 0, 0);
        got = mag << 16 | phi << 8 | theta;
        check(got == e->expect, "hard encode_gradient", k, got, e->expect);
    }
}

/* The 0/65535 gradient volumes, flat, spike, noise and degenerate shapes,
 * normalized whole and slab by slab. */
static void check_hard_volumes(void)
{
    uint32_t v, i, z;
    for (v = 0; v < GOLDEN_HARD_VOLUMES; ++v) {
        const golden_hard_volume *h = &golden_hard_volumes[v];
        const uint32_t n = h->nx * h->ny * h->nz, slice = h->nx * h->ny;
        vsh_volume vol;
        vsh_normalize_params p;
        for (i = 0; i < n; ++i) {
            int32_t sample = golden_hard_samples[h->first + i];
            switch (h->type) {
            case VSH_SCALAR_U8: hard_vol.u8[i] = (uint8_t)sample; break;
            case VSH_SCALAR_S8: hard_vol.s8[i] = (int8_t)sample; break;
            case VSH_SCALAR_U16: hard_vol.u16[i] = (uint16_t)sample; break;
            default: hard_vol.s16[i] = (int16_t)sample; break;
            }
        }
        vol.data = &hard_vol;
        vol.type = (vsh_scalar)h->type;
        vol.nx = h->nx;
        vol.ny = h->ny;
        vol.nz = h->nz;
        p.classify = golden_hard_classify;
        p.classify_shift = h->classify_shift;
        p.weight_q8[0] = (uint16_t)(h->weight[0] * VSH_WEIGHT_ONE); /* golden.h: whole weights */
        p.weight_q8[1] = (uint16_t)(h->weight[1] * VSH_WEIGHT_ONE);
        p.weight_q8[2] = (uint16_t)(h->weight[2] * VSH_WEIGHT_ONE);
        p.mag_shift = h->mag_shift;
        check(vsh_normalize(&vol, &p, hard_norm, n) == VSH_OK, "hard normalize status", v, 0, 0);
        for (z = 0; z < h->nz; ++z)
            check(vsh_normalize_slab(&vol, &p, z, z + 1u, hard_slab + z * slice, slice) == VSH_OK, "hard slab status", v, z, 0);
        for (i = 0; i < n; ++i) {
            check(hard_norm[i] == golden_hard_words[h->first + i], "hard normalize", h->first + i, hard_norm[i],
                  golden_hard_words[h->first + i]);
            check(hard_slab[i] == hard_norm[i], "hard normalize slab", h->first + i, hard_slab[i], hard_norm[i]);
        }
    }
}

/* On a 32-bit size_t the shapes past 2^32 bytes are refused, never wrapped. */
static void check_hard_shapes(void)
{
    static uint16_t dummy[8];
    uint32_t k, out[4] = { 0, 0, 0, 0 };
    check(sizeof(size_t) == 4u, "size_t is 32 bits on this target", 0, (uint32_t)sizeof(size_t), 4u);
    for (k = 0; k < GOLDEN_HARD_SHAPES; ++k) {
        const golden_shape *g = &golden_hard_shapes[k];
        vsh_volume v;
        vsh_normalize_params p;
        vsh_nvol_info info;
        uint8_t hdr[VSH_NVOL_HEADER_BYTES];
        const uint32_t dims[3] = { g->nx, g->ny, g->nz };
        size_t count = 0;
        vsh_status st, want;
        int a, b;
        v.data = dummy;
        v.type = VSH_SCALAR_U16;
        v.nx = g->nx;
        v.ny = g->ny;
        v.nz = g->nz;
        st = vsh_volume_voxels(&v, &count);
        check(st == g->volume_status, "hard shape: vsh_volume_voxels", k, (uint32_t)st, (uint32_t)g->volume_status);
        if (st == VSH_OK)
            check((uint32_t)count == g->voxels, "hard shape: voxel count", k, (uint32_t)count, g->voxels);
        p.classify = golden_hard_classify;
        p.classify_shift = 8;
        p.weight_q8[0] = p.weight_q8[1] = p.weight_q8[2] = VSH_WEIGHT_ONE;
        p.mag_shift = 0;
        want = g->volume_status == VSH_OK ? VSH_ERR_SIZE : VSH_ERR_OVERFLOW;
        st = vsh_normalize(&v, &p, out, 1);
        check(st == want, "hard shape: vsh_normalize", k, (uint32_t)st, (uint32_t)want);
        st = vsh_normalize_slab(&v, &p, 0, 1, out, 1);
        check(st == want, "hard shape: vsh_normalize_slab", k, (uint32_t)st, (uint32_t)want);
        if (g->volume_status != VSH_OK) {
            int32_t grad[3];
            static const uint16_t w[3] = { VSH_WEIGHT_ONE, VSH_WEIGHT_ONE, VSH_WEIGHT_ONE };
            st = vsh_gradient(&v, w, 0, 0, 0, grad);
            check(st == VSH_ERR_OVERFLOW, "hard shape: vsh_gradient", k, (uint32_t)st, (uint32_t)VSH_ERR_OVERFLOW);
        }
        check(vsh_nvol_make_header(1, 1, 1, VSH_NVOL_BIG_ENDIAN, out, 1, hdr) == VSH_OK, "hard shape: header", k, 0, 0);
        for (a = 0; a < 3; ++a)
            for (b = 0; b < 4; ++b)
                hdr[12 + 4 * a + b] = (uint8_t)(dims[a] >> (24 - 8 * b));
        hdr[24] = hdr[25] = hdr[26] = hdr[27] = 0;
        st = vsh_nvol_parse_header(hdr, VSH_NVOL_HEADER_BYTES + 4u, &info);
        check(st == g->nvol_status, "hard shape: nvol header", k, (uint32_t)st, (uint32_t)g->nvol_status);
    }
}

static void check_hard_lights(void)
{
    uint32_t k;
    for (k = 0; k < GOLDEN_HARD_LIGHT_VECTORS; ++k) {
        vsh_light light = { 0, 0 };
        int16_t q[3] = { 0, 0, 0 };
        uint32_t got;
        int a;
        check(vsh_light_from_vector(golden_hard_light_in[k][0], golden_hard_light_in[k][1], golden_hard_light_in[k][2],
                                    &light) == VSH_OK, "hard light status", k, 0, 0);
        got = (uint32_t)light.phi << 8 | light.theta;
        check(got == golden_hard_light_out[k], "hard light_from_vector", k, got, golden_hard_light_out[k]);
        (void)vsh_light_vector_q14(&light, q);
        for (a = 0; a < 3; ++a)
            check(q[a] == golden_hard_light_q14[k][a], "hard light_vector_q14", k * 3u + (uint32_t)a, (uint32_t)(uint16_t)q[a],
                  (uint32_t)(uint16_t)golden_hard_light_q14[k][a]);
    }
}

static void check_hard_cases(void)
{
    const uint32_t passed0 = passed, failed0 = failed;
    check_hard_tables();
    check_hard_trad();
    check_hard_encode();
    check_hard_volumes();
    check_hard_shapes();
    check_hard_lights();
    out_str("hard cases: ");
    out_u32(passed - passed0);
    out_str(" passed, ");
    out_u32(failed - failed0);
    out_str(" failed\n");
}

/* ---- renders (golden.h): the view set-up, the statistics and every pixel ---- */

static uint8_t render_vol[GOLDEN_RENDER_VOXELS];
static uint32_t render_words[GOLDEN_RENDER_VOXELS];
static uint32_t render_mtab[4 * VSH_MATERIAL_ROW_WORDS];
static uint32_t render_ws[GOLDEN_RENDER_WORKSPACE / 4], render_plan_ws[GOLDEN_PLAN_WORKSPACE / 4];
static uint8_t render_img[GOLDEN_RENDER_IMAGE_BYTES];
static uint8_t render_cls[256];
/* The run-length path (rle.h): runs of both copies, its workspace (10 bytes per
 * intermediate pixel of at most 2N x 2N, the 2 KiB of row-weight tables, two
 * scanlines, a slice's gathered voxels and colours), its image. */
#define RLE_WORKSPACE_BYTES (10u * 4u * GOLDEN_RENDER_N * GOLDEN_RENDER_N + 2048u + 12u * (GOLDEN_RENDER_N + 2u) \
                             + 10u * GOLDEN_RENDER_N * GOLDEN_RENDER_N + 64u)
static uint32_t rle_mem[2u * (2u * (GOLDEN_RENDER_N * GOLDEN_RENDER_N + 1u) + GOLDEN_RENDER_N * GOLDEN_RENDER_N
                              * ((GOLDEN_RENDER_N + 1u) / 2u) + GOLDEN_RENDER_VOXELS)];
static uint32_t rle_ws[RLE_WORKSPACE_BYTES / 4u];
static uint8_t rle_img[GOLDEN_RENDER_IMAGE_BYTES];
static uint8_t rle_opacity[GOLDEN_RENDER_MATERIALS * 256u];

static vsh_status rle_plan_span(void *ctx, uint32_t k, const uint32_t *voxels, uint32_t *out, size_t n)
{
    (void)k;
    return golden_plan_span(ctx, voxels, out, n);
}

/* The same view through the run-length renderer: every pixel and the sample
 * count must equal the full-slice render's (which the golden vectors pin to
 * the host's bits). */
static void check_rle_render(int k, const vsh_render_view *view, const vsh_render_source *src, size_t ib,
                             uint64_t samples, int use_plan)
{
    vsh_rle_volume rle;
    vsh_rle_stats rs;
    size_t need = 0, wsb = 0, b;
    uint32_t mat, g;
    int ok;
    for (mat = 0; mat < GOLDEN_RENDER_MATERIALS; ++mat)
        for (g = 0; g < 256u; ++g) { /* plan.h's opacity rule (no ramp: the material's alpha) */
            const vsh_scene_material *sm = &golden_render_materials[mat];
            uint32_t a = sm->a;
            if (use_plan && sm->mag_hi != 0u && g < sm->mag_hi)
                a = g <= sm->mag_lo ? 0u : (a * (g - sm->mag_lo) + (uint32_t)(sm->mag_hi - sm->mag_lo) / 2u)
                                               / (uint32_t)(sm->mag_hi - sm->mag_lo);
            rle_opacity[mat * 256u + g] = (uint8_t)a;
        }
    ok = vsh_rle_measure(render_words, GOLDEN_RENDER_VOXELS, GOLDEN_RENDER_N, GOLDEN_RENDER_N, GOLDEN_RENDER_N,
                         rle_opacity, GOLDEN_RENDER_MATERIALS, VSH_RLE_BOTH, &need) == VSH_OK
      && need <= sizeof rle_mem
      && vsh_rle_build(&rle, render_words, GOLDEN_RENDER_VOXELS, GOLDEN_RENDER_N, GOLDEN_RENDER_N, GOLDEN_RENDER_N,
                       rle_opacity, GOLDEN_RENDER_MATERIALS, VSH_RLE_BOTH, rle_mem, sizeof rle_mem) == VSH_OK
      && vsh_render_rle_workspace_size(view, &wsb) == VSH_OK && wsb <= sizeof rle_ws;
    check(ok, "rle build", (uint32_t)k, (uint32_t)need, (uint32_t)wsb);
    if (!ok)
        return;
    for (b = 0; b < sizeof rle_img; ++b)
        rle_img[b] = 0;
    if (use_plan)
        ok = vsh_render_rle(view, &rle, rle_plan_span, (void *)(uintptr_t)src->span_ctx, rle_ws, sizeof rle_ws, rle_img,
                            ib, &rs) == VSH_OK;
    else
        ok = vsh_render_rle(view, &rle, vsh_rle_span_shader, (void *)(uintptr_t)src->shader, rle_ws, sizeof rle_ws,
                            rle_img, ib, &rs) == VSH_OK;
    check(ok, "rle render status", (uint32_t)k, 0, 0);
    if (!ok)
        return;
    check(rs.samples == samples, "rle samples", (uint32_t)k, (uint32_t)rs.samples, (uint32_t)samples);
    for (b = 0; b < ib; b += 3) {
        const uint8_t *got = rle_img + b, *want = golden_render_rgb[k] + b;
        const uint32_t gw = (uint32_t)got[0] << 16 | (uint32_t)got[1] << 8 | got[2];
        const uint32_t ww = (uint32_t)want[0] << 16 | (uint32_t)want[1] << 8 | want[2];
        check(gw == ww, "rle render pixel", (uint32_t)k * 100000u + (uint32_t)(b / 3u), gw, ww);
    }
}

static void check_renders(void)
{
    const uint32_t passed0 = passed, failed0 = failed;
    vsh_material m[GOLDEN_RENDER_MATERIALS];
    vsh_volume vol;
    vsh_normalize_params p;
    vsh_shader_config c = { 0 };
    vsh_shader shader;
    vsh_light light;
    size_t bound = 0;
    uint32_t x, y, z, i, h;
    int k;
    for (z = 0, i = 0; z < GOLDEN_RENDER_N; ++z)
        for (y = 0; y < GOLDEN_RENDER_N; ++y)
            for (x = 0; x < GOLDEN_RENDER_N; ++x, ++i)
                render_vol[i] = golden_render_sample(x, y, z);
    for (i = 0; i < 256u; ++i)
        render_cls[i] = golden_render_class(i);
    vol.data = render_vol;
    vol.type = VSH_SCALAR_U8;
    vol.nx = vol.ny = vol.nz = GOLDEN_RENDER_N;
    p.classify = render_cls;
    p.classify_shift = 0;
    p.weight_q8[0] = p.weight_q8[1] = p.weight_q8[2] = VSH_WEIGHT_ONE;
    p.mag_shift = 0;
    check(vsh_normalize(&vol, &p, render_words, GOLDEN_RENDER_VOXELS) == VSH_OK, "render normalize", 0, 0, 0);
    h = vsh_fnv1a_words(VSH_FNV_OFFSET, render_words, GOLDEN_RENDER_VOXELS);
    check(h == golden_render_words_fnv, "render volume checksum", 0, h, golden_render_words_fnv);
    check(vsh_render_workspace_bound(GOLDEN_RENDER_N, GOLDEN_RENDER_N, GOLDEN_RENDER_N, &bound) == VSH_OK
          && bound <= sizeof render_ws, "render workspace bound", 0, (uint32_t)bound, (uint32_t)sizeof render_ws);
    for (k = 0; k < GOLDEN_RENDER_MATERIALS; ++k) {
        m[k].ka = golden_render_materials[k].ka;
        m[k].kd = golden_render_materials[k].kd;
        m[k].r = golden_render_materials[k].r;
        m[k].g = golden_render_materials[k].g;
        m[k].b = golden_render_materials[k].b;
        m[k].a = golden_render_materials[k].a;
    }
    c.kernel = VSH_KERNEL_QUARTER;
    c.layout = VSH_LAYOUT_QUARTER;
    c.tables = tq;
    c.table_bytes = sizeof tq;
    c.materials = render_mtab;
    c.material_bytes = sizeof render_mtab;
    c.n_materials = GOLDEN_RENDER_MATERIALS;
    c.sides = VSH_ONE_SIDED;
    check(vsh_material_table_build(m, GOLDEN_RENDER_MATERIALS, render_mtab, sizeof render_mtab) == VSH_OK
          && vsh_shader_init(&shader, &c) == VSH_OK
          && vsh_light_from_codes(GOLDEN_RENDER_LIGHT_PHI, GOLDEN_RENDER_LIGHT_THETA, &light) == VSH_OK
          && vsh_shader_set_light(&shader, light) == VSH_OK, "render shader", 0, 0, 0);

    for (k = 0; k < GOLDEN_RENDER_VIEWS; ++k) {
        const golden_render_view *g = &golden_render_views[k];
        vsh_render_params rp = { 0 };
        vsh_render_view view;
        vsh_render_stats st = { 0 };
        vsh_render_source src = { 0 };
        vsh_plan plan;
        uint32_t words[GOLDEN_VIEW_WORDS];
        size_t wsb = 0, ib = 0, b, plan_bytes = 0;
        int a, ok;
        rp.nx = rp.ny = rp.nz = GOLDEN_RENDER_N;
        for (a = 0; a < 3; ++a) {
            rp.spacing[a] = g->spacing[a];
            rp.dir[a] = g->dir[a];
            rp.up[a] = g->up[a];
        }
        rp.width = g->width;
        rp.height = g->height;
        rp.ert_threshold = g->ert_threshold;
        ok = vsh_render_view_init(&view, &rp) == VSH_OK && vsh_render_workspace_size(&view, &wsb) == VSH_OK
          && vsh_render_image_size(&view, &ib) == VSH_OK && wsb <= sizeof render_ws && ib <= sizeof render_img;
        check(ok, "render view set-up", (uint32_t)k, (uint32_t)wsb, (uint32_t)ib);
        if (!ok)
            continue;
        golden_view_words(&view, words);
        for (i = 0; i < GOLDEN_VIEW_WORDS; ++i)
            check(words[i] == golden_render_view_words[k][i], "render view field", (uint32_t)k * 100u + i, words[i],
                  golden_render_view_words[k][i]);
        src.voxels = render_words;
        src.nx = src.ny = src.nz = GOLDEN_RENDER_N;
        if (g->use_plan) {
            vsh_scene sc = { 0 };
            vsh_scene_light sl = { { 0, 0, 0 }, { VSH_UQ15_ONE, VSH_UQ15_ONE, VSH_UQ15_ONE }, VSH_UQ15_ONE };
            int16_t q[3];
            (void)vsh_light_vector_q14(&light, q);
            sl.dir[0] = q[0];
            sl.dir[1] = q[1];
            sl.dir[2] = q[2];
            sc.layout = VSH_LAYOUT_QUARTER;
            sc.tables = tq;
            sc.table_bytes = sizeof tq;
            sc.lights = &sl;
            sc.n_lights = 1;
            sc.materials = golden_render_materials;
            sc.n_materials = GOLDEN_RENDER_MATERIALS;
            sc.view[0] = g->dir[0];
            sc.view[1] = g->dir[1];
            sc.view[2] = g->dir[2];
            sc.ambient = VSH_UQ15_ONE;
            sc.sides = VSH_ONE_SIDED;
            sc.effects = VSH_EFFECT_DIFFUSE | VSH_EFFECT_OPACITY;
            sc.depth_front = sc.depth_back = VSH_UQ15_ONE;
            ok = vsh_plan_workspace_size(&sc, &plan_bytes) == VSH_OK && plan_bytes <= sizeof render_plan_ws
              && vsh_plan_build(&plan, &sc, render_plan_ws, sizeof render_plan_ws) == VSH_OK;
            check(ok, "render plan", (uint32_t)k, 0, 0);
            if (!ok)
                continue;
            src.span = golden_plan_span;
            src.span_ctx = &plan;
        } else {
            src.shader = &shader;
        }
        for (b = 0; b < sizeof render_img; ++b)
            render_img[b] = 0;
        ok = vsh_render(&view, vsh_render_shade_voxels, &src, render_ws, wsb, render_img, ib, &st) == VSH_OK;
        check(ok, "render status", (uint32_t)k, 0, 0);
        if (!ok)
            continue;
        check(st.slices == golden_render_stats[k][0], "render slices", (uint32_t)k, st.slices, golden_render_stats[k][0]);
        check((uint32_t)st.samples == golden_render_stats[k][1], "render samples", (uint32_t)k, (uint32_t)st.samples,
              golden_render_stats[k][1]);
        check((uint32_t)st.transparent == golden_render_stats[k][2], "render transparent", (uint32_t)k,
              (uint32_t)st.transparent, golden_render_stats[k][2]);
        check((uint32_t)st.terminated == golden_render_stats[k][3], "render terminated", (uint32_t)k,
              (uint32_t)st.terminated, golden_render_stats[k][3]);
        for (b = 0; b < ib; b += 3) { /* one check per pixel, R G B together */
            const uint8_t *got = render_img + b, *want = golden_render_rgb[k] + b;
            const uint32_t gw = (uint32_t)got[0] << 16 | (uint32_t)got[1] << 8 | got[2];
            const uint32_t ww = (uint32_t)want[0] << 16 | (uint32_t)want[1] << 8 | want[2];
            check(gw == ww, "render pixel", (uint32_t)k * 100000u + (uint32_t)(b / 3u), gw, ww);
        }
        check_rle_render(k, &view, &src, ib, st.samples, g->use_plan);
    }
    out_str("renders: ");
    out_u32(passed - passed0);
    out_str(" passed, ");
    out_u32(failed - failed0);
    out_str(" failed\n");
}

/* The normalized volume the host wrote (nvol.h), against our normalization. */
static void check_nvol_file(const char *path)
{
    long fd = sys_open(path, 0), n, total = 0;
    vsh_nvol_info info;
    uint32_t i, w;
    if (fd < 0) {
        out_str("cannot open ");
        out_str(path);
        out_str("\n");
        check(0, "nvol open", 0, (uint32_t)-fd, 0);
        return;
    }
    while ((n = sys_read((int)fd, file_buf + total, sizeof file_buf - (size_t)total)) > 0)
        total += n;
    (void)sys_close((int)fd);
    check(vsh_nvol_parse_header(file_buf, (size_t)total, &info) == VSH_OK, "nvol header", 0, (uint32_t)total, 0);
    check(info.nx == GOLDEN_NORM_NX && info.ny == GOLDEN_NORM_NY && info.nz == GOLDEN_NORM_NZ, "nvol dims", 0, info.nx, GOLDEN_NORM_NX);
    check(info.checksum == vsh_fnv1a_words(VSH_FNV_OFFSET, norm, GOLDEN_NORM_VOXELS), "nvol checksum", 0, info.checksum, 0);
    for (i = 0; i < GOLDEN_NORM_VOXELS && i < info.voxels; ++i) {
        vsh_status st;
        w = 0;
        st = vsh_nvol_decode(&info, file_buf + VSH_NVOL_HEADER_BYTES, (size_t)total - VSH_NVOL_HEADER_BYTES, i, 1,
                             &w, sizeof w);
        check(st == VSH_OK && w == norm[i], "nvol voxel", i, w, norm[i]);
    }
}

/* ---- the octahedral normal code (golden.h's octa block) ---- */
static vsh_q14 octa_lut[VSH_LUT_ENTRIES];
static uint32_t octa_norm[GOLDEN_NORM_VOXELS];

static uint32_t octa_word(const golden_encode_case *e)
{
    uint32_t mag = 0, code = 0;
    (void)vsh_octa_encode_gradient(e->g, e->mag_shift, &mag, &code);
    return mag << 16 | code;
}

static void check_octa(void)
{
    uint32_t k, i, h, got;
    vsh_volume v;
    vsh_normalize_params p;
    for (k = 0; k < GOLDEN_ENCODE_CASES; ++k) {
        got = octa_word(&golden_encode[k]);
        check(got == golden_octa_encode[k], "octa encode", k, got, golden_octa_encode[k]);
    }
    for (k = 0; k < GOLDEN_HARD_ENCODES; ++k) {
        got = octa_word(&golden_hard_encode[k]);
        check(got == golden_octa_hard_encode[k], "octa hard encode", k, got, golden_octa_hard_encode[k]);
    }
    h = VSH_FNV_OFFSET;
    for (k = 0; k < 65536u; ++k) {
        int32_t n[3];
        uint32_t w[3];
        vsh_octa_decode_q14(k, n);
        for (i = 0; i < 3; ++i)
            w[i] = (uint32_t)n[i];
        h = vsh_fnv1a_words(h, w, 3);
    }
    check(h == golden_octa_decode_fnv, "octa decode checksum", 0, h, golden_octa_decode_fnv);
    for (k = 0; k < GOLDEN_OCTA_LIGHTS; ++k) {
        vsh_light l;
        l.phi = golden_octa_lights[k].phi;
        l.theta = golden_octa_lights[k].theta;
        check(vsh_octa_lut_build(&l, octa_lut, sizeof octa_lut) == VSH_OK, "octa lut build", k, 0, 0);
        h = golden_fnv_q14(octa_lut, VSH_LUT_ENTRIES);
        check(h == golden_octa_lut_fnv[k], "octa lut checksum", k, h, golden_octa_lut_fnv[k]);
        for (i = 0; i < GOLDEN_OCTA_LUT_SAMPLES; ++i)
            check(octa_lut[i * 97u] == golden_octa_lut_samples[k][i], "octa lut entry", k * 65536u + i * 97u,
                  (uint32_t)(uint16_t)octa_lut[i * 97u], (uint32_t)(uint16_t)golden_octa_lut_samples[k][i]);
    }
    v.data = golden_norm_in;
    v.type = VSH_SCALAR_S16;
    v.nx = GOLDEN_NORM_NX;
    v.ny = GOLDEN_NORM_NY;
    v.nz = GOLDEN_NORM_NZ;
    p.classify = golden_norm_classify;
    p.classify_shift = 4;
    p.weight_q8[0] = 2u * VSH_WEIGHT_ONE;
    p.weight_q8[1] = 2u * VSH_WEIGHT_ONE;
    p.weight_q8[2] = 1u * VSH_WEIGHT_ONE;
    p.mag_shift = 3;
    check(vsh_octa_normalize(&v, &p, octa_norm, GOLDEN_NORM_VOXELS) == VSH_OK, "octa normalize", 0, 0, 0);
    for (i = 0; i < GOLDEN_NORM_VOXELS; ++i)
        check(octa_norm[i] == golden_octa_norm_out[i], "octa normalize", i, octa_norm[i], golden_octa_norm_out[i]);
}

int vsh_selftest_main(long *sp)
{
    long argc = sp[0];
    char **argv = (char **)(sp + 1);
    out_str("volshade self-test, port " VSH_PORT_NAME ", ");
    out_str(VSH_PORT_BIG_ENDIAN ? "big-endian\n" : "little-endian\n");
    check_tables();
    check_table_kernels();
    check_trad();
    check_encode();
    check_normalize();
    check_lights();
    check_hard_cases();
    check_renders();
    check_octa();
    if (argc > 1)
        check_nvol_file(argv[1]);
    out_u32(passed);
    out_str(" passed, ");
    out_u32(failed);
    out_str(" failed\n");
    return failed == 0u ? 0 : 1;
}
