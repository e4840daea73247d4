/* trad.h - the traditional fixed-point shading baseline (trad_fixed).
 *
 * Each voxel carries its unit normal as three Q15 components.  Per voxel:
 *
 *   N.L    n (Q15) . l (Q1.14): 3 multiplications, products Q1.29 summed in
 *          int32 (|sum| < 3 * 2^29: no overflow for any input)
 *   sides  max(0, N.L) or |N.L|, clamped to 1.0 (2^29), then rounded to Q15
 *   RGB    c = KaC + KdC * N.L per channel: 3 multiplications, uint32, where
 *          KaC = Ka * colour (Q23) and KdC = Kd * colour (Q8, rounded) are
 *          precomputed per material; c is clamped to colour (I <= 1) and
 *          rounded to 8 bits.
 *
 * So 6 multiplications per voxel for RGB output - the paper's count for one
 * intensity channel is also 6 (3 + 2 + 1); with Ka*colour and Kd*colour
 * precomputed per material the RGB version needs no more.  A zero normal
 * gives N.L = 0: ambient only, as in the table kernels.
 */
#ifndef VSH_TRAD_H
#define VSH_TRAD_H

#include "volshade/light.h"
#include "volshade/material.h"
#include "volshade/shade.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vsh_trad_voxel {
    vsh_q15 n[3];      /* unit normal, or 0,0,0 for a zero gradient */
    uint8_t material;
    uint8_t magnitude; /* carried along; not used for shading */
} vsh_trad_voxel;

typedef struct vsh_trad_material {
    uint32_t ka_col[3];  /* Ka * colour, Q23 */
    uint32_t kd_col[3];  /* Kd * colour, Q8 */
    uint32_t limit[3];   /* colour, Q23 */
    uint32_t alpha;      /* alpha << 24 */
} vsh_trad_material;

/* Bytes for the precomputed materials (rows as in material.h: a power of two,
 * unused rows transparent black).  Errors: NULL, RANGE (n is 0 or > 256). */
vsh_status vsh_trad_materials_size(uint32_t n_materials, size_t *bytes);
/* Errors: NULL, RANGE (n is 0 or > 256, a Ka or Kd above 1), SIZE, ALIGN
 * (out not 4-byte aligned).  Nothing is written on an error. */
vsh_status vsh_trad_materials_build(const vsh_material *materials, uint32_t n_materials,
                                    vsh_trad_material *out, size_t bytes);

typedef struct vsh_trad_shader {
    vsh_q14 l[3];  /* light, Q1.14 */
    vsh_sides sides;
    const vsh_trad_material *materials;
    uint32_t material_mask;
} vsh_trad_shader;

/* Errors: NULL (shader, light, materials), RANGE (n_materials 0 or > 256,
 * sides), SIZE (bytes below vsh_trad_materials_size), ALIGN (materials not
 * 4-byte aligned).  Nothing is written on an error. */
vsh_status vsh_trad_shader_init(vsh_trad_shader *shader, const vsh_light *light, vsh_sides sides,
                                const vsh_trad_material *materials, size_t bytes, uint32_t n_materials);

/* The kernel (kernel_trad_fixed.c).  Errors: NULL (shader, voxels, rgba). */
vsh_status vsh_shade_trad_fixed(const vsh_trad_shader *shader, const vsh_trad_voxel *voxels,
                                uint32_t *rgba, size_t n);

/* N.L after sides and clamp, as Q1.14 (from the kernel's Q15 value).
 * Errors: NULL, ALIGN (voxels or nl not 2-byte aligned). */
vsh_status vsh_shade_nl_trad_fixed(const vsh_trad_shader *shader, const vsh_trad_voxel *voxels,
                                   vsh_q14 *nl, size_t n);

#ifdef __cplusplus
}
#endif

#endif /* VSH_TRAD_H */
