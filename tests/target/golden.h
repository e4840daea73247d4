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

#endif /* VSH_GOLDEN_H */
