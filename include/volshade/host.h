/* host.h - the host-only float paths: float normalization and trad_float.
 *
 * These use float/double and libm, so they are built into the host library
 * only (build/host/libvolshade.a), never into the firmware library.
 */
#ifndef VSH_HOST_H
#define VSH_HOST_H

#include "volshade/normalize.h"
#include "volshade/trad.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The float encoder: the same codes as vsh_encode_gradient by definition
 * (voxel.h), computed with atan2/sqrt in double.  Zero gradient handled
 * before any atan2, so no undefined angle is ever formed.  Errors: as
 * vsh_encode_gradient (NULL, RANGE). */
vsh_status vsh_encode_gradient_float(const int32_t g[3], uint32_t mag_shift,
                                     uint32_t *magnitude, uint32_t *phi, uint32_t *theta);

/* vsh_normalize with the float encoder; its errors. */
vsh_status vsh_normalize_float(const vsh_volume *volume, const vsh_normalize_params *params,
                               uint32_t *out, size_t out_count);

/* Unit normal -grad f / |grad f| of each voxel's exact (unquantized)
 * gradient, for the traditional kernels: float, and rounded to Q15
 * (round(n * 32767)). */
typedef struct vsh_float_voxel {
    float n[3];        /* unit normal, or 0,0,0 for a zero gradient */
    uint8_t material;
    uint8_t magnitude;
} vsh_float_voxel;

/* Errors: those of vsh_normalize (NULL, RANGE, SIZE, ALIGN, OVERFLOW). */
vsh_status vsh_trad_voxels_float(const vsh_volume *volume, const vsh_normalize_params *params,
                                 vsh_float_voxel *out, size_t out_count);
vsh_status vsh_trad_voxels_q15(const vsh_volume *volume, const vsh_normalize_params *params,
                               vsh_trad_voxel *out, size_t out_count);

/* trad_float: N.L = n . l in float (3 multiplications), sides, clamp to 1,
 * channel = min(colour, KaC + KdC * N.L) (3 multiplications, KaC = Ka * colour
 * and KdC = Kd * colour precomputed per material), rounded to 8 bits. */
typedef struct vsh_trad_float_material {
    float ka_col[3], kd_col[3], limit[3];
    uint32_t alpha; /* alpha << 24 */
} vsh_trad_float_material;

typedef struct vsh_trad_float_shader {
    float l[3];
    vsh_sides sides;
    const vsh_trad_float_material *materials;
    uint32_t material_mask;
} vsh_trad_float_shader;

/* Size: NULL, RANGE (n 0 or above 256).  Build: NULL, RANGE (n, Ka, Kd), SIZE.
 * Shader: NULL, RANGE (n, sides), SIZE.  Shading: NULL. */
vsh_status vsh_trad_float_materials_size(uint32_t n_materials, size_t *bytes);
vsh_status vsh_trad_float_materials_build(const vsh_material *materials, uint32_t n_materials,
                                          vsh_trad_float_material *out, size_t bytes);
/* The light is the exact direction of its codes (double trig, rounded to float). */
vsh_status vsh_trad_float_shader_init(vsh_trad_float_shader *shader, const vsh_light *light, vsh_sides sides,
                                      const vsh_trad_float_material *materials, size_t bytes,
                                      uint32_t n_materials);
vsh_status vsh_shade_trad_float(const vsh_trad_float_shader *shader, const vsh_float_voxel *voxels,
                                uint32_t *rgba, size_t n);
vsh_status vsh_shade_nl_trad_float(const vsh_trad_float_shader *shader, const vsh_float_voxel *voxels,
                                   float *nl, size_t n);

#ifdef __cplusplus
}
#endif

#endif /* VSH_HOST_H */
