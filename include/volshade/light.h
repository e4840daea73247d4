/* light.h - a directional light, held as phi/theta codes.
 *
 * The table method indexes its tables with code differences, so the light
 * sits on the same code grid as the normals (voxel.h): its direction is
 * exactly the direction its codes stand for, and every kernel (table and
 * traditional) shades with that same direction.  Setting it from a vector
 * snaps the vector to the nearest grid direction (at most half a code step:
 * 0.35 degrees in phi, 0.70 degrees * sin(phi) in theta).
 */
#ifndef VSH_LIGHT_H
#define VSH_LIGHT_H

#include "volshade/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vsh_light {
    uint8_t phi;   /* polar code, as in voxel.h */
    uint8_t theta; /* azimuth code, as in voxel.h */
} vsh_light;

/* Light from codes.  Errors: NULL, RANGE (a code above 255); *light is
 * written only on success (likewise below). */
vsh_status vsh_light_from_codes(uint32_t phi, uint32_t theta, vsh_light *light);

/* Light towards the integer vector (x, y, z), any scale, each component in
 * [-2^24, 2^24].  Integer-only (the same encoder as the normalization).
 * Errors: NULL, ZERO (the zero vector), RANGE. */
vsh_status vsh_light_from_vector(int32_t x, int32_t y, int32_t z, vsh_light *light);

/* The light's unit direction in Q1.14 (rounded), integer-only - what the
 * traditional fixed-point kernel dots with.  Errors: NULL. */
vsh_status vsh_light_vector_q14(const vsh_light *light, vsh_q14 v[3]);

#ifdef __cplusplus
}
#endif

#endif /* VSH_LIGHT_H */
