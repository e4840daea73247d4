/* fuzz_api.c - libFuzzer target: the library's public C API with dimensions, strides, lights and materials from the input.
 *
 * One run: a small scalar volume (or huge dimensions, for the size checks alone) through
 * vsh_volume_voxels and vsh_normalize(_slab); tables of a random layout; a material table;
 * a shader of a random kernel, sides and light; vsh_shade; and the shear-warp renderer (both paths) with a
 * random view.  Findings: a crash or sanitizer report, a buffer guard overwritten, a status
 * that contradicts the header's contract, or an RGBA word that is not in its material's row.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "volshade.h"

typedef struct input {
    const uint8_t *p;
    size_t n;
} input;

static uint32_t take(input *in, unsigned bytes)
{
    uint32_t v = 0;
    unsigned i;
    for (i = 0; i < bytes; ++i) {
        v = v << 8;
        if (in->n > 0) {
            v |= *in->p++;
            in->n--;
        }
    }
    return v;
}

static void violated(const char *what)
{
    fprintf(stderr, "fuzz invariant violated: %s\n", what);
    abort();
}

#define GUARD 0xA5C3u

static void check_guard(const uint32_t *guard, const char *what)
{
    if (*guard != GUARD)
        violated(what);
}

/* Tables of every layout, built once; vsh_tables_build itself is fuzzed on a copy's size. */
static vsh_q14 *tables_of(vsh_layout layout)
{
    static vsh_q14 *built[VSH_LAYOUT_LAST + 1];
    if (layout < VSH_LAYOUT_FIRST || layout > VSH_LAYOUT_LAST)
        return NULL;
    if (!built[layout]) {
        size_t bytes = 0;
        if (vsh_tables_size(layout, &bytes) != VSH_OK)
            violated("vsh_tables_size refused a known layout");
        built[layout] = malloc(bytes);
        if (!built[layout] || vsh_tables_build(layout, built[layout], bytes) != VSH_OK)
            violated("vsh_tables_build refused a layout's own size");
    }
    return built[layout];
}

static size_t scalar_size(vsh_scalar t) { return t == VSH_SCALAR_U16 || t == VSH_SCALAR_S16 ? 2u : 1u; }

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    input in = { data, size };
    vsh_volume vol;
    vsh_normalize_params np;
    size_t voxels = 0, map_len, i, mtable_bytes = 0, need = 0;
    uint8_t *map = NULL, *samples = NULL;
    uint32_t *words = NULL, *rgba = NULL, *mtable = NULL;
    const uint32_t flags = take(&in, 1);
    vsh_status st;

    memset(&vol, 0, sizeof vol);
    memset(&np, 0, sizeof np);
    vol.type = (vsh_scalar)(take(&in, 1) % 6u); /* 0 and 5: unknown */
    if (flags & 1u) {
        /* Huge dimensions: only the size checks may run, nothing may be written. */
        uint32_t out_word = GUARD;
        vol.nx = take(&in, 4);
        vol.ny = take(&in, 4);
        vol.nz = take(&in, 4);
        vol.data = &out_word;
        st = vsh_volume_voxels(&vol, &voxels);
        if (st == VSH_OK && (voxels != (size_t)vol.nx * vol.ny * vol.nz || voxels / vol.nx / vol.ny != vol.nz))
            violated("vsh_volume_voxels: a wrong count");
        np.weight_q8[0] = np.weight_q8[1] = np.weight_q8[2] = VSH_WEIGHT_ONE;
        st = vsh_normalize(&vol, &np, &out_word, 0);
        if (st == VSH_OK && voxels != 0)
            violated("vsh_normalize accepted an output of 0 words");
        check_guard(&out_word, "vsh_normalize wrote past an output of 0 words");
        return 0;
    }
    vol.nx = 1u + take(&in, 1) % 24u;
    vol.ny = 1u + take(&in, 1) % 24u;
    vol.nz = 1u + take(&in, 1) % 24u;
    np.classify_shift = take(&in, 1) % 18u;
    np.weight_q8[0] = (uint16_t)(take(&in, 2) % (VSH_WEIGHT_MAX + 2u));
    np.weight_q8[1] = (uint16_t)(take(&in, 2) % (VSH_WEIGHT_MAX + 2u));
    np.weight_q8[2] = (uint16_t)(take(&in, 2) % (VSH_WEIGHT_MAX + 2u));
    np.mag_shift = (uint8_t)(take(&in, 1) % 26u);

    st = vsh_volume_voxels(&vol, &voxels);
    if (vol.type == 0 || vol.type == 5) {
        if (st == VSH_OK)
            violated("vsh_volume_voxels accepted an unknown type");
        return 0;
    }
    if (st != VSH_OK || voxels != (size_t)vol.nx * vol.ny * vol.nz)
        violated("vsh_volume_voxels refused a small volume");

    samples = malloc(voxels * 2u);
    for (i = 0; i < voxels * scalar_size(vol.type); ++i)
        samples[i] = (uint8_t)take(&in, 1);
    vol.data = samples;

    map_len = 0; /* stays 0 when the query refuses the type or shift */
    (void)vsh_classify_map_length(vol.type, np.classify_shift, &map_len);
    const uint32_t n_materials = 1u + take(&in, 1);
    if (map_len > 0) {
        map = malloc(map_len);
        for (i = 0; i < map_len; ++i)
            map[i] = (uint8_t)(take(&in, 1) % n_materials);
    }
    np.classify = map;

    /* The whole volume, or a slab, into a buffer with a guard word after it. */
    {
        const uint32_t z0 = take(&in, 1) % (vol.nz + 1u), z1 = take(&in, 1) % (vol.nz + 2u);
        const int whole = (flags & 2u) == 0;
        /* a slab may reach one slice past the volume: the library must refuse it */
        const size_t want = whole ? voxels : (z1 > z0 ? (size_t)(z1 - z0) * vol.nx * vol.ny : 0);
        words = malloc(((want > voxels ? want : voxels) + 1u) * sizeof *words);
        const int params_ok = map != NULL && np.weight_q8[0] >= 1 && np.weight_q8[0] <= VSH_WEIGHT_MAX
                           && np.weight_q8[1] >= 1 && np.weight_q8[1] <= VSH_WEIGHT_MAX && np.weight_q8[2] >= 1
                           && np.weight_q8[2] <= VSH_WEIGHT_MAX && np.mag_shift <= 24;
        words[want] = GUARD;
        st = whole ? vsh_normalize(&vol, &np, words, want) : vsh_normalize_slab(&vol, &np, z0, z1, words, want);
        check_guard(&words[want], "vsh_normalize(_slab) wrote past its output");
        if (st == VSH_OK && !params_ok)
            violated("vsh_normalize accepted a bad classify map, weight or mag_shift");
        if (st == VSH_OK && !whole && !(z0 < z1 && z1 <= vol.nz))
            violated("vsh_normalize_slab accepted a bad slab");
        if (st != VSH_OK || !whole)
            goto done;
    }
    for (i = 0; i < voxels; ++i)
        if (vsh_voxel_material(words[i]) >= n_materials)
            violated("a voxel's material is not one the classify map gives");

    /* A material table, with a guard after it. */
    {
        vsh_material mats[256];
        uint32_t m;
        int in_range = 1;
        size_t tbytes = 0;
        for (m = 0; m < n_materials; ++m) {
            mats[m].ka = (vsh_uq15)take(&in, 2);
            mats[m].kd = (vsh_uq15)take(&in, 2);
            if (!(flags & 4u)) { /* mostly valid coefficients */
                mats[m].ka = (vsh_uq15)(mats[m].ka % (VSH_UQ15_ONE + 1u));
                mats[m].kd = (vsh_uq15)(mats[m].kd % (VSH_UQ15_ONE + 1u));
            }
            in_range = in_range && mats[m].ka <= VSH_UQ15_ONE && mats[m].kd <= VSH_UQ15_ONE;
            mats[m].r = (uint8_t)take(&in, 1);
            mats[m].g = (uint8_t)take(&in, 1);
            mats[m].b = (uint8_t)take(&in, 1);
            mats[m].a = (uint8_t)take(&in, 1);
        }
        if (vsh_material_table_size(n_materials, &tbytes) != VSH_OK)
            violated("vsh_material_table_size refused 1 .. 256 materials");
        mtable_bytes = tbytes;
        mtable = malloc(tbytes + 4u);
        mtable[tbytes / 4u] = GUARD;
        st = vsh_material_table_build(mats, n_materials, mtable, tbytes);
        check_guard(&mtable[tbytes / 4u], "vsh_material_table_build wrote past its table");
        if ((st == VSH_OK) != in_range)
            violated("vsh_material_table_build: the status does not follow the coefficients' range");
        if (st != VSH_OK)
            goto done;
    }

    /* A shader of a random kernel, layout and sides. */
    {
        static vsh_q14 lut[VSH_LUT_ENTRIES];
        vsh_shader_config cfg;
        vsh_shader shader;
        vsh_light light;
        const int32_t lx = (int32_t)take(&in, 4), ly = (int32_t)take(&in, 4), lz = (int32_t)take(&in, 4);
        uint32_t v;
        memset(&cfg, 0, sizeof cfg);
        cfg.kernel = (vsh_kernel)(take(&in, 1) % 6u);
        cfg.layout = (vsh_layout)(take(&in, 1) % 5u);
        cfg.tables = tables_of(cfg.layout);
        if (cfg.tables != NULL && vsh_tables_size(cfg.layout, &cfg.table_bytes) != VSH_OK)
            violated("vsh_tables_size refused a layout vsh_tables_build took");
        if (flags & 8u)
            cfg.table_bytes -= take(&in, 1) % 3u; /* maybe too small */
        cfg.lut = lut;
        cfg.lut_bytes = sizeof lut;
        cfg.materials = mtable;
        cfg.material_bytes = mtable_bytes;
        cfg.n_materials = n_materials;
        cfg.sides = (vsh_sides)(take(&in, 1) % 3u);
        if (vsh_shader_init(&shader, &cfg) != VSH_OK)
            goto done;
        if (cfg.sides > VSH_TWO_SIDED || vsh_tables_size(cfg.layout, &need) != VSH_OK || cfg.table_bytes < need)
            violated("vsh_shader_init accepted bad sides or short tables");
        st = vsh_light_from_vector(lx >> (take(&in, 1) % 32u), ly >> (take(&in, 1) % 32u), lz >> (take(&in, 1) % 32u), &light);
        if (st != VSH_OK)
            goto done;
        if (vsh_shader_set_light(&shader, light) != VSH_OK)
            violated("vsh_shader_set_light refused a light of vsh_light_from_vector");
        rgba = malloc((voxels + 1u) * sizeof *rgba);
        rgba[voxels] = GUARD;
        if (vsh_shade(&shader, words, rgba, voxels) != VSH_OK)
            violated("vsh_shade failed on an initialised shader with a light");
        check_guard(&rgba[voxels], "vsh_shade wrote past its output");
        for (i = 0; i < voxels; ++i) {
            const uint32_t row = vsh_voxel_material(words[i]) & shader.material_mask;
            const uint32_t *entries = mtable + (size_t)row * VSH_MATERIAL_ROW_WORDS;
            for (v = 0; v < VSH_NL_LEVELS && entries[v] != rgba[i]; ++v) {
            }
            if (v == VSH_NL_LEVELS)
                violated("vsh_shade wrote an RGBA word that is not in its material's row");
        }

        /* The renderer over the shaded voxels, from a random view. */
        {
            vsh_render_params rp;
            vsh_render_view view;
            vsh_render_source src;
            size_t ws = 0, img = 0;
            int a;
            memset(&rp, 0, sizeof rp);
            rp.nx = vol.nx;
            rp.ny = vol.ny;
            rp.nz = vol.nz;
            for (a = 0; a < 3; ++a) {
                rp.spacing[a] = (uint8_t)(take(&in, 1) % 18u);
                rp.dir[a] = (int32_t)(int16_t)take(&in, 2);
                rp.up[a] = (int32_t)(int16_t)take(&in, 2);
            }
            rp.width = take(&in, 1) % 80u;
            rp.height = take(&in, 1) % 80u;
            rp.ert_threshold = take(&in, 2);
            if (vsh_render_view_init(&view, &rp) != VSH_OK)
                goto done;
            if (vsh_render_workspace_size(&view, &ws) != VSH_OK || vsh_render_image_size(&view, &img) != VSH_OK)
                violated("a view from vsh_render_view_init has no workspace or image size");
            if (ws > (64u << 20))
                goto done;
            {
                uint32_t *work = malloc(ws + 4u);
                uint8_t *image = malloc(img + 1u);
                vsh_render_stats stats;
                ((uint8_t *)work)[ws] = 0x5A;
                image[img] = 0x5A;
                src.voxels = words;
                src.nx = vol.nx;
                src.ny = vol.ny;
                src.nz = vol.nz;
                src.shader = &shader;
                src.span = NULL;
                src.span_ctx = NULL;
                st = vsh_render(&view, vsh_render_shade_voxels, &src, work, ws, image, img, &stats);
                if (st != VSH_OK)
                    violated("vsh_render failed on a valid view, workspace and shader");
                if (((uint8_t *)work)[ws] != 0x5A)
                    violated("vsh_render wrote past its workspace");
                if (image[img] != 0x5A)
                    violated("vsh_render wrote past its image");
                /* The run-length path (rle.h) over the same view: classified by the shader's own
                 * per-material alpha (every material byte, through its mask), it must give the
                 * same image and the same samples, within its own workspace. */
                {
                    static uint8_t opacity[256 * 256];
                    uint32_t m, g;
                    size_t rb = 0, rws = 0;
                    vsh_rle_volume rle;
                    vsh_rle_stats rs;
                    for (m = 0; m < 256u; ++m)
                        for (g = 0; g < 256u; ++g)
                            opacity[m * 256u + g] = (uint8_t)(mtable[(size_t)(m & shader.material_mask) * VSH_MATERIAL_ROW_WORDS] >> 24);
                    /* two copies or all three (the y axis then reads x runs by y): the same image either way */
                    const uint32_t copies = (words[0] & 1u) ? VSH_RLE_ALL : VSH_RLE_BOTH;
                    if (vsh_rle_measure(words, voxels, vol.nx, vol.ny, vol.nz, opacity, 256, copies, &rb) != VSH_OK)
                        violated("vsh_rle_measure refused a valid volume");
                    if (vsh_render_rle_workspace_size(&view, &rws) != VSH_OK)
                        violated("a view from vsh_render_view_init has no run-length workspace size");
                    if (rws <= (64u << 20)) {
                        uint32_t *runs = malloc(rb + 4u), *rwork = malloc(rws + 4u);
                        uint8_t *rimage = malloc(img + 1u);
                        ((uint8_t *)rwork)[rws] = 0x5A;
                        rimage[img] = 0x5A;
                        if (vsh_rle_build(&rle, words, voxels, vol.nx, vol.ny, vol.nz, opacity, 256, copies, runs,
                                          rb) != VSH_OK)
                            violated("vsh_rle_build failed with the bytes vsh_rle_measure gave");
                        if (vsh_render_rle(&view, &rle, vsh_rle_span_shader, &shader, rwork, rws, rimage, img, &rs)
                            != VSH_OK)
                            violated("vsh_render_rle failed on a valid view, workspace and shader");
                        if (((uint8_t *)rwork)[rws] != 0x5A || rimage[img] != 0x5A)
                            violated("vsh_render_rle wrote past its workspace or image");
                        if (memcmp(image, rimage, img) != 0 || rs.samples != stats.samples)
                            violated("vsh_render_rle's image or samples differ from vsh_render's");
                        free(runs);
                        free(rwork);
                        free(rimage);
                    }
                }
                free(work);
                free(image);
            }
        }
    }

done:
    free(samples);
    free(map);
    free(words);
    free(rgba);
    free(mtable);
    return 0;
}
