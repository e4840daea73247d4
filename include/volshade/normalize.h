/* normalize.h - the paper's preprocessing: scalar volume -> normalized voxels.
 *
 * Integer-only (firmware).  For each voxel:
 *
 *   gradient  central differences g_a = w_a * (f(a+1) - f(a-1)) along each
 *             axis a, one-sided w_a * 2 * (f(a+1) - f(a)) (or f(a) - f(a-1))
 *             at the borders, 0 along an axis of size 1.  That is twice the
 *             gradient in scalar units per voxel, times a per-axis weight
 *             w_a, UQ8.8 (VSH_WEIGHT_ONE = 256 is 1.0), 1 .. 4096 (1/256 ..
 *             16.0): for voxel spacing s_a, w_a = 256 s_max / s_a rounded
 *             (CT 1:1:2 -> 512, 512, 256; 0.957:0.957:1.5 mm -> 401, 401,
 *             256).  g is Q8, exact in int32: |g_a| <= 4096 * 2 * 65535 < 2^30.
 *   or, by choice (vsh_gradient_filter, the *_filtered entry points), the
 *             3x3x3 Sobel filter: along axis a the same doubled difference
 *             at each of the 3 x 3 positions of the other two axes,
 *             weighted (1, 2, 1) x (1, 2, 1), summed and divided by their
 *             total 16, so a linear field gives exactly the central
 *             difference and noise is smoothed across the axis.  Beyond a
 *             border the border's sample is used; the difference itself is
 *             one-sided and doubled there as above.  g_a = round(w_a S_a /
 *             16), halves towards +infinity, formed as w_a q + (w_a r + 8) >> 4
 *             with S_a = 16 q + r: |S_a| < 16 * 2 * 65535 < 2^21, so no
 *             product leaves int32 and |g_a| < 2^30 as for central
 *             differences.  Cost: 27 samples read per voxel instead of 6.
 *   magnitude code = round(|g| / 2^(mag_shift + 9)), i.e. |grad f| / 2^mag_shift
 *             for weights 1.0, saturating at 255; a non-zero gradient gets at
 *             least 1, so 0 means a zero gradient (voxel.h).  The encoder
 *             takes |g_a| <= 2^25 and a shift <= 24: g is shifted right by
 *             the e in 0..8 that needs (rounded, halves away from zero) and
 *             encoded with mag_shift + 8 - e, so integer weights (multiples
 *             of 256) give exactly the codes of g / 256.
 *   phi, theta  the surface normal N = -grad f / |grad f|, coded as in
 *             voxel.h: the normal points from higher to lower values, out of
 *             a dense object, so a lit surface faces the light (integer
 *             CORDIC; agrees with the float encoder of host.h to one code).
 *   material  classify[(value - min_of_type) >> classify_shift], where
 *             min_of_type is 0 for unsigned and -2^(bits-1) for signed types.
 */
#ifndef VSH_NORMALIZE_H
#define VSH_NORMALIZE_H

#include "volshade/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum vsh_scalar {
    VSH_SCALAR_U8 = 1,
    VSH_SCALAR_S8 = 2,
    VSH_SCALAR_U16 = 3,
    VSH_SCALAR_S16 = 4
} vsh_scalar;

/* A scalar volume in memory: x fastest, then y, then z, no padding, the
 * target's byte order, aligned for its type. */
typedef struct vsh_volume {
    const void *data;
    vsh_scalar type;
    uint32_t nx, ny, nz;
} vsh_volume;

typedef struct vsh_normalize_params {
    const uint8_t *classify;  /* vsh_classify_map_length(type, classify_shift) entries */
    uint32_t classify_shift;  /* 0 .. bits of the type */
    uint16_t weight_q8[3];    /* gradient weights for x, y, z: UQ8.8, 1 .. 4096 */
    uint8_t mag_shift;        /* 0 .. 24 */
} vsh_normalize_params;

/* The gradient estimate (above): central differences, or the 3x3x3 Sobel filter. */
typedef enum vsh_gradient_filter {
    VSH_GRADIENT_CENTRAL = 0,
    VSH_GRADIENT_SOBEL = 1
} vsh_gradient_filter;

#define VSH_WEIGHT_ONE 256u   /* gradient weight 1.0 in UQ8.8 */
#define VSH_WEIGHT_MAX 4096u  /* 16.0 */
#define VSH_MAG_SHIFT_MAX 24u

/* Entries (= bytes) the classification map needs.  Errors: NULL, RANGE (an
 * unknown type or a shift larger than the type's bits). */
vsh_status vsh_classify_map_length(vsh_scalar type, uint32_t classify_shift, size_t *length);

/* nx * ny * nz, checked: Errors: NULL, RANGE (a zero dimension, unknown type),
 * OVERFLOW (the voxel count, or its byte count as uint32 words, does not fit
 * size_t on this target). */
vsh_status vsh_volume_voxels(const vsh_volume *volume, size_t *count);

/* The doubled, weighted central-difference gradient at (x, y, z), exact, Q8
 * (weights UQ8.8: 256 times the doubled gradient when every weight is 1.0).
 * Errors: NULL, RANGE (dimension, type, a coordinate outside the volume, a
 * weight outside 1..4096), OVERFLOW, ALIGN (16-bit samples not 2-byte aligned). */
vsh_status vsh_gradient(const vsh_volume *volume, const uint16_t weight_q8[3],
                        uint32_t x, uint32_t y, uint32_t z, int32_t g[3]);

/* vsh_gradient with a choice of filter (VSH_GRADIENT_CENTRAL is vsh_gradient).
 * Errors as vsh_gradient, and RANGE for an unknown filter. */
vsh_status vsh_gradient_filtered(const vsh_volume *volume, const uint16_t weight_q8[3], vsh_gradient_filter filter,
                                 uint32_t x, uint32_t y, uint32_t z, int32_t g[3]);

/* The encoder's input for a Q8 gradient of vsh_gradient (the step
 * vsh_normalize takes): g = g_q8 / 2^e rounded, halves away from zero, with
 * the least e in 0..8 that makes every |g_a| <= 2^25 and *encoder_shift =
 * mag_shift + 8 - e <= 24.  Pass g and *encoder_shift to vsh_encode_gradient
 * (with g negated for the normal).  Errors: NULL, RANGE (mag_shift above 24,
 * a component at or beyond 2^30); nothing is written on an error. */
vsh_status vsh_gradient_encoder_input(const int32_t g_q8[3], uint32_t mag_shift, int32_t g[3],
                                      uint32_t *encoder_shift);

/* Magnitude code of |g|, and the phi and theta codes of the direction of g
 * itself (components in [-2^25, 2^25]), integer-only; vsh_normalize passes
 * -g, the normal.  Errors: NULL (any pointer), RANGE (mag_shift above 24, a
 * component beyond 2^25); nothing is written on an error. */
vsh_status vsh_encode_gradient(const int32_t g[3], uint32_t mag_shift,
                               uint32_t *magnitude, uint32_t *phi, uint32_t *theta);

/* Normalizes slices z_begin .. z_end-1 (their gradient reads one slice of
 * halo on each side from the volume) into out, (z_end - z_begin) * nx * ny
 * words.  vsh_normalize does the whole volume.
 *
 * Streaming (a volume that is not all in memory): a vsh_volume may describe
 * only a window of slices of the real volume.  To normalize slices z0 .. z1-1
 * of a volume of nz slices, hold the window w0 = max(0, z0 - 1) .. w1 =
 * min(nz, z1 + 1) - the slab with its one-slice halo, clipped at the real
 * borders - pass it as a volume of w1 - w0 slices, and z_begin = z0 - w0,
 * z_end = z1 - w0.  A window edge is then a border only where the real
 * volume ends, so the words are bit-identical to vsh_normalize of the whole
 * volume (tests/test_slab.c checks every slab size and border).
 *
 * Errors: NULL (volume, its data, params, the map, out), RANGE (a zero
 * dimension, unknown type, classify_shift above the type's bits, a weight
 * outside 1..4096, mag_shift above 24, z_begin >= z_end or z_end > nz, or out
 * overlapping the samples), OVERFLOW (the voxel count), SIZE (out_count
 * below the slab's words), ALIGN (out not 4-byte aligned, 16-bit samples not
 * 2-byte aligned).  Nothing is written on an error. */
vsh_status vsh_normalize_slab(const vsh_volume *volume, const vsh_normalize_params *params,
                              uint32_t z_begin, uint32_t z_end, uint32_t *out, size_t out_count);
vsh_status vsh_normalize(const vsh_volume *volume, const vsh_normalize_params *params,
                         uint32_t *out, size_t out_count);

/* The same with a choice of gradient filter (VSH_GRADIENT_CENTRAL gives the
 * words of vsh_normalize_slab / vsh_normalize).  The Sobel filter reads the
 * same one-slice halo, so the streaming rule above holds unchanged.  Errors
 * as above, and RANGE for an unknown filter. */
vsh_status vsh_normalize_slab_filtered(const vsh_volume *volume, const vsh_normalize_params *params,
                                       vsh_gradient_filter filter, uint32_t z_begin, uint32_t z_end, uint32_t *out,
                                       size_t out_count);
vsh_status vsh_normalize_filtered(const vsh_volume *volume, const vsh_normalize_params *params,
                                  vsh_gradient_filter filter, uint32_t *out, size_t out_count);

#ifdef __cplusplus
}
#endif

#endif /* VSH_NORMALIZE_H */
