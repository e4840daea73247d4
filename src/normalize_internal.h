/* normalize_internal.h - the normalization walk shared by the integer and float encoders. */
#ifndef VSH_NORMALIZE_INTERNAL_H
#define VSH_NORMALIZE_INTERNAL_H

#include "volshade/normalize.h"

/* A gradient encoder: vsh_encode_gradient (integer) or vsh_encode_gradient_float. */
typedef vsh_status (*vshi_encoder)(const int32_t g[3], uint32_t mag_shift,
                                   uint32_t *magnitude, uint32_t *phi, uint32_t *theta);

/* vsh_normalize_slab with the given encoder. */
vsh_status vshi_normalize_slab_with(const vsh_volume *volume, const vsh_normalize_params *params,
                                    uint32_t z_begin, uint32_t z_end, uint32_t *out, size_t out_count,
                                    vshi_encoder encode);

/* The same with a choice of gradient filter (RANGE for an unknown one). */
vsh_status vshi_normalize_slab_filter(const vsh_volume *volume, const vsh_normalize_params *params,
                                      vsh_gradient_filter filter, uint32_t z_begin, uint32_t z_end, uint32_t *out,
                                      size_t out_count, vshi_encoder encode);

/* Checks volume and params as vsh_normalize does (out_count against the
 * whole volume); sets *count to the voxels. */
vsh_status vshi_check_normalize(const vsh_volume *volume, const vsh_normalize_params *params,
                                size_t out_count, size_t *count);

/* The scalar at linear index i, offset so the type's minimum is 0. */
int32_t vshi_sample(const vsh_volume *volume, size_t i);

/* The doubled, weighted gradient at (x, y, z), Q8, unchecked (vsh_gradient checks). */
void vshi_gradient_at(const vsh_volume *volume, const uint16_t weight_q8[3], uint32_t x, uint32_t y, uint32_t z,
                      int32_t g[3]);

/* The 3x3x3 Sobel gradient of normalize.h at (x, y, z), Q8, unchecked (gradient_sobel.c). */
void vshi_sobel_gradient_at(const vsh_volume *volume, const uint16_t weight_q8[3], uint32_t x, uint32_t y, uint32_t z,
                            int32_t g[3]);

/* The encoder's input from a Q8 gradient: g shifted right (rounded) by the
 * e in 0..8 that brings every |g_a| to <= 2^25 and mag_shift + 8 - e to <= 24;
 * returns that shift, mag_shift + 8 - e (normalize.h). */
uint32_t vshi_encoder_input(const int32_t g_q8[3], uint32_t mag_shift, int32_t g[3]);

/* The material of the voxel at linear index i. */
uint32_t vshi_classify(const vsh_volume *volume, const vsh_normalize_params *params, size_t i);

#endif /* VSH_NORMALIZE_INTERNAL_H */
