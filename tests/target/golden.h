/* golden.h - the golden vectors the host computes and every MIPS target re-checks.
 *
 * gen_golden.c (host) fills these from deterministic pseudo-random inputs and
 * the host library's results; selftest.c (target) recomputes each result with
 * the target library and compares bits.
 */
#ifndef VSH_GOLDEN_H
#define VSH_GOLDEN_H

#include "volshade.h"

#define GOLDEN_TABLE_KERNELS 4 /* paper768, paper128, quarter, lut */
#define GOLDEN_LIGHTS 48
#define GOLDEN_VOXELS_PER_LIGHT 224
#define GOLDEN_TABLE_CASES (GOLDEN_LIGHTS * GOLDEN_VOXELS_PER_LIGHT)
#define GOLDEN_TRAD_CASES 4096
#define GOLDEN_ENCODE_CASES 4096
#define GOLDEN_MATERIALS 5
#define GOLDEN_NORM_NX 13
#define GOLDEN_NORM_NY 11
#define GOLDEN_NORM_NZ 7
#define GOLDEN_NORM_VOXELS (GOLDEN_NORM_NX * GOLDEN_NORM_NY * GOLDEN_NORM_NZ)

typedef struct golden_light {
    uint8_t phi, theta, sides, pad;
} golden_light;

typedef struct golden_trad_case {
    vsh_trad_voxel voxel;
    golden_light light;
    uint32_t rgba;
} golden_trad_case;

typedef struct golden_encode_case {
    int32_t g[3];
    uint32_t mag_shift;
    uint32_t expect; /* magnitude << 16 | phi << 8 | theta */
} golden_encode_case;

extern const vsh_material golden_materials[GOLDEN_MATERIALS];
/* FNV-1a of every layout's tables (vsh_tables_build) and of the ROM arrays. */
extern const uint32_t golden_table_fnv[VSH_LAYOUT_LAST + 1];
/* Table kernels: lights (each used for GOLDEN_VOXELS_PER_LIGHT voxels), voxels, results. */
extern const golden_light golden_lights[GOLDEN_LIGHTS];
extern const uint32_t golden_voxels[GOLDEN_TABLE_CASES];
extern const uint32_t golden_rgba[GOLDEN_TABLE_KERNELS][GOLDEN_TABLE_CASES];
extern const int16_t golden_nl[GOLDEN_TABLE_CASES];
extern const golden_trad_case golden_trad[GOLDEN_TRAD_CASES];
extern const golden_encode_case golden_encode[GOLDEN_ENCODE_CASES];
/* Integer normalization of a small s16 volume. */
extern const int16_t golden_norm_in[GOLDEN_NORM_VOXELS];
extern const uint8_t golden_norm_classify[4096];
extern const uint32_t golden_norm_out[GOLDEN_NORM_VOXELS];
/* Light from vector, and the light's Q1.14 vector. */
#define GOLDEN_LIGHT_VECTORS 256
extern const int32_t golden_light_in[GOLDEN_LIGHT_VECTORS][3];
extern const uint32_t golden_light_out[GOLDEN_LIGHT_VECTORS]; /* phi << 8 | theta, plus q14 FNV below */
extern const uint32_t golden_light_q14_fnv;

/* ---- the hard-case set (tests/test_hardcases*.c), re-checked bit for bit --
 *
 * Table shaders, in order: paper768, paper128, quarter, and the LUT built
 * from each of the three layouts.  Lights: phi {0, 1, 127, 128, 254, 255} x
 * theta {0, 1, 128, 254, 255} (poles, the theta seam, the equator), each
 * one-sided then two-sided; voxels: pole and seam normal codes, zero
 * gradients (magnitude 0, canonical and not), masked materials.  Case index
 * ((light * 2 + sides) * GOLDEN_HARD_VOXELS + voxel).  The same cases again
 * on the saturating tables (golden_sign_tables), whose F + G reaches +-2^15. */
#define GOLDEN_HARD_MATERIALS 8
#define GOLDEN_HARD_SHADERS 6
#define GOLDEN_HARD_LIGHTS 30
#define GOLDEN_HARD_VOXELS 128
#define GOLDEN_HARD_CASES (GOLDEN_HARD_LIGHTS * 2 * GOLDEN_HARD_VOXELS)
/* trad_fixed: 16 Q15 normals (zero, the poles, the axes, non-unit, -32768,
 * pole and seam code directions) x the hard lights x both sides */
#define GOLDEN_HARD_TRAD_NORMALS 16
#define GOLDEN_HARD_TRAD_CASES (GOLDEN_HARD_TRAD_NORMALS * GOLDEN_HARD_LIGHTS * 2)
/* gradients: [-3, 3]^3 at shifts 0 and 24, poles, seam, the encoder's limit,
 * the largest normalization gradient, tiny random */
#define GOLDEN_HARD_ENCODES 768
/* volumes: 0 beside 65535 (u16, s16), steps, constant, spike, one-LSB noise,
 * 1x1x1, 1xNxM, odd sizes */
#define GOLDEN_HARD_VOLUMES 10
#define GOLDEN_HARD_SAMPLES 1024
#define GOLDEN_HARD_SHAPES 14
#define GOLDEN_HARD_LIGHT_VECTORS 16

extern const vsh_material golden_hard_materials[GOLDEN_HARD_MATERIALS];
extern const uint32_t golden_hard_material_fnv; /* FNV-1a of their material table */
extern const golden_light golden_hard_lights[GOLDEN_HARD_LIGHTS];
extern const uint32_t golden_hard_voxels[GOLDEN_HARD_VOXELS];
/* N.L after sides (the same bits from every shader: gen_golden checks) and RGBA per shader */
extern const int16_t golden_hard_nl[GOLDEN_HARD_CASES];
extern const uint32_t golden_hard_rgba[GOLDEN_HARD_SHADERS][GOLDEN_HARD_CASES];
/* on the saturating tables: N.L and RGBA, the same from every shader */
extern const int16_t golden_hard_sat_nl[GOLDEN_HARD_CASES];
extern const uint32_t golden_hard_sat_rgba[GOLDEN_HARD_CASES];
extern const golden_trad_case golden_hard_trad[GOLDEN_HARD_TRAD_CASES];
extern const int16_t golden_hard_trad_nl[GOLDEN_HARD_TRAD_CASES];
extern const golden_encode_case golden_hard_encode[GOLDEN_HARD_ENCODES];

typedef struct golden_hard_volume {
    uint8_t type, classify_shift, mag_shift, pad;
    uint8_t weight[3], pad2;
    uint32_t nx, ny, nz;
    uint32_t first; /* its first sample in golden_hard_samples, first word in golden_hard_words */
} golden_hard_volume;
extern const golden_hard_volume golden_hard_volumes[GOLDEN_HARD_VOLUMES];
extern const int32_t golden_hard_samples[GOLDEN_HARD_SAMPLES]; /* in each type's own range */
extern const uint8_t golden_hard_classify[256];                /* classify_shift gives 256 entries */
extern const uint32_t golden_hard_words[GOLDEN_HARD_SAMPLES];

/* Shapes near and past the 32-bit limits, with the statuses a 32-bit size_t
 * must give (the host computes them in 128-bit arithmetic, independently of
 * the library): vsh_volume_voxels (and its count), and .vshn header parsing
 * of a file one word long (VSH_ERR_SIZE when the count fits). */
typedef struct golden_shape {
    uint32_t nx, ny, nz;
    int32_t volume_status, nvol_status;
    uint32_t voxels;
} golden_shape;
extern const golden_shape golden_hard_shapes[GOLDEN_HARD_SHAPES];

/* Lights from vectors at the poles and the seam, their codes and Q1.14 vectors. */
extern const int32_t golden_hard_light_in[GOLDEN_HARD_LIGHT_VECTORS][3];
extern const uint32_t golden_hard_light_out[GOLDEN_HARD_LIGHT_VECTORS];
extern const int16_t golden_hard_light_q14[GOLDEN_HARD_LIGHT_VECTORS][3];

/* The saturating tables of the hard-case set, laid out as tables.h describes
 * each layout, with E'(k, d) = 2^14 sign(cos(k pi/256)) in place of E(k, d)
 * (the same construction as tests/support/fixture.c, written again here for
 * the freestanding target). */
static inline vsh_q14 golden_sign_entry(int32_t k)
{
    uint32_t r = (uint32_t)k & 511u;
    if (r == 128u || r == 384u)
        return 0;
    return (vsh_q14)((r < 128u || r > 384u) ? 16384 : -16384);
}

static inline void golden_sign_tables(vsh_layout layout, vsh_q14 *t)
{
    uint32_t rows = layout == VSH_LAYOUT_PAPER768 ? VSH_PAPER768_ROWS
                  : layout == VSH_LAYOUT_PAPER128 ? VSH_PAPER128_ROWS : VSH_QUARTER_ROWS;
    uint32_t cols = layout == VSH_LAYOUT_PAPER768 ? VSH_PAPER768_COLS
                  : layout == VSH_LAYOUT_PAPER128 ? VSH_PAPER128_COLS : VSH_QUARTER_COLS;
    uint32_t halves = layout == VSH_LAYOUT_PAPER768 ? 2u : 1u; /* F, then G */
    int32_t k0 = layout == VSH_LAYOUT_PAPER768 ? -256 : 0;
    uint32_t h, r, c;
    for (h = 0; h < halves; ++h)
        for (r = 0; r < rows; ++r)
            for (c = 0; c < cols; ++c)
                *t++ = golden_sign_entry(k0 + (int32_t)r);
}

/* FNV-1a of a table's entries, each as its 16-bit pattern (endian-free). */
static inline uint32_t golden_fnv_q14(const vsh_q14 *t, size_t n)
{
    uint32_t h = VSH_FNV_OFFSET;
    size_t i;
    for (i = 0; i < n; ++i) {
        uint32_t w = (uint32_t)(uint16_t)t[i];
        h = vsh_fnv1a_words(h, &w, 1);
    }
    return h;
}

/* ---- renders (render.h): a 24^3 volume, four views, RGB8 images -----------
 *
 * The volume is computed here, in integers, so host and target build the same
 * samples: a soft ball (255 inside radius ~7.2, 0 beyond ~10.8 voxels) and a
 * box of value 200 off its side, so that no view is symmetric.  Both sides
 * normalize it (u8, map by value), shade with the quarter kernel or a shading
 * plan with an opacity ramp, and render; the target compares the view set-up,
 * the render statistics and every pixel with the host's. */
#define GOLDEN_RENDER_N 24
#define GOLDEN_RENDER_VOXELS (GOLDEN_RENDER_N * GOLDEN_RENDER_N * GOLDEN_RENDER_N)
#define GOLDEN_RENDER_VIEWS 4
#define GOLDEN_RENDER_MAX_W 48
#define GOLDEN_RENDER_MAX_H 48
#define GOLDEN_RENDER_IMAGE_BYTES (GOLDEN_RENDER_MAX_W * GOLDEN_RENDER_MAX_H * 3)
#define GOLDEN_RENDER_MATERIALS 3
#define GOLDEN_RENDER_LIGHT_PHI 60
#define GOLDEN_RENDER_LIGHT_THETA 40
#define GOLDEN_VIEW_WORDS 24
#define GOLDEN_RENDER_WORKSPACE 32768 /* bytes, at least vsh_render_workspace_bound(24, 24, 24) */
#define GOLDEN_PLAN_WORKSPACE 65536   /* bytes, at least the plan's vsh_plan_workspace_size */

typedef struct golden_render_view {
    int32_t dir[3], up[3];
    uint8_t spacing[3];
    uint8_t use_plan; /* 0: the quarter kernel (shade.h); 1: a shading plan with an opacity ramp */
    uint32_t width, height, ert_threshold;
} golden_render_view;

static inline uint8_t golden_render_sample(uint32_t x, uint32_t y, uint32_t z)
{
    int32_t dx = 2 * (int32_t)x - 23, dy = 2 * (int32_t)y - 23, dz = 2 * (int32_t)z - 23;
    int32_t v = 464 - (dx * dx + dy * dy + dz * dz); /* 464 - |2p - 23|^2 */
    if (x >= 1u && x <= 5u && y >= 14u && y <= 20u && z >= 3u && z <= 9u)
        v = 200;
    return (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : v);
}

/* Material by value: air below 32, orange (alpha 90) below 160, white (opaque) above. */
static inline uint8_t golden_render_class(uint32_t value)
{
    return (uint8_t)(value < 32u ? 0u : value < 160u ? 1u : 2u);
}

/* The fields of a view, as words (int64 as two words, high first), for comparison. */
static inline void golden_view_words(const vsh_render_view *v, uint32_t w[GOLDEN_VIEW_WORDS])
{
    const int64_t q[6] = { v->warp_u0, v->warp_v0, v->warp_du_dx, v->warp_dv_dx, v->warp_du_dy, v->warp_dv_dy };
    int i;
    w[0] = (uint32_t)v->axis;
    w[1] = (uint32_t)v->axis_i;
    w[2] = (uint32_t)v->axis_j;
    w[3] = v->ni;
    w[4] = v->nj;
    w[5] = v->nk;
    w[6] = v->k_first;
    w[7] = (uint32_t)v->k_step;
    w[8] = (uint32_t)v->shear_i;
    w[9] = (uint32_t)v->shear_j;
    w[10] = (uint32_t)v->trans_i;
    w[11] = (uint32_t)v->trans_j;
    for (i = 0; i < 6; ++i) {
        w[12 + 2 * i] = (uint32_t)((uint64_t)q[i] >> 32);
        w[13 + 2 * i] = (uint32_t)(uint64_t)q[i];
    }
}

/* The span function of a shading plan, for vsh_render_source. */
static inline vsh_status golden_plan_span(const void *plan, const uint32_t *voxels, uint32_t *rgba, size_t n)
{
    return vsh_plan_shade((const vsh_plan *)plan, voxels, rgba, n);
}

extern const golden_render_view golden_render_views[GOLDEN_RENDER_VIEWS];
extern const vsh_scene_material golden_render_materials[GOLDEN_RENDER_MATERIALS];
extern const uint32_t golden_render_words_fnv;   /* FNV-1a of the normalized volume */
extern const uint32_t golden_render_view_words[GOLDEN_RENDER_VIEWS][GOLDEN_VIEW_WORDS];
extern const uint32_t golden_render_stats[GOLDEN_RENDER_VIEWS][4]; /* slices, samples, transparent, terminated (low words) */
extern const uint8_t golden_render_rgb[GOLDEN_RENDER_VIEWS][GOLDEN_RENDER_IMAGE_BYTES];

/* ---- the octahedral normal code (octa.h) ----------------------------------
 * The gradients of golden_encode and golden_hard_encode again, octa-coded
 * (magnitude << 16 | code); vsh_octa_decode_q14 of all 65,536 codes (FNV-1a
 * of the components as 32-bit words); the octa LUT of a few lights (FNV-1a
 * of every entry, and every 97th entry); and vsh_octa_normalize of the
 * golden normalization volume with check_normalize's parameters. */
#define GOLDEN_OCTA_LIGHTS 6
#define GOLDEN_OCTA_LUT_SAMPLES 676 /* entries 0, 97, 194, ... */
extern const uint32_t golden_octa_encode[GOLDEN_ENCODE_CASES];
extern const uint32_t golden_octa_hard_encode[GOLDEN_HARD_ENCODES];
extern const uint32_t golden_octa_decode_fnv;
extern const golden_light golden_octa_lights[GOLDEN_OCTA_LIGHTS];
extern const uint32_t golden_octa_lut_fnv[GOLDEN_OCTA_LIGHTS];
extern const int16_t golden_octa_lut_samples[GOLDEN_OCTA_LIGHTS][GOLDEN_OCTA_LUT_SAMPLES];
extern const uint32_t golden_octa_norm_out[GOLDEN_NORM_VOXELS];

#endif /* VSH_GOLDEN_H */
