/* transfer.h - transfer functions: piecewise-linear ramps -> classification map, materials, opacity table.
 *
 * Integer-only, freestanding, caller-owned memory.  A ramp is a list of
 * control points sorted by value (equal values allowed: a step), in the
 * stored sample's integer units (VSH_TF_VALUE_MIN .. VSH_TF_VALUE_MAX, the
 * union of the four scalar types' ranges).
 *
 *   opacity ramp   value -> alpha, UQ1.15 (0 .. VSH_UQ15_ONE = 1.0)
 *   colour ramp    value -> R, G, B (0 .. 255 each)
 *   gradient ramp  magnitude code (0 .. 255, voxel.h) -> factor, UQ1.15
 *
 * Evaluation at value v (vsh_tf_eval): below the first point the first
 * point's level, at or above the last point the last one's (saturation at
 * the ends); between points i and i+1 with x_i <= v < x_{i+1}
 *
 *   y = y_i + (y_{i+1} - y_i) (v - x_i) / (x_{i+1} - x_i)
 *
 * rounded to the nearest integer, an exact half away from y_i.  In uint32:
 * |dy| <= 2^15 and 0 <= v - x_i < dx <= 98303 < 2^17, so
 * |dy| (v - x_i) + dx/2 < 2^32.
 * A step (x_i = x_{i+1}) takes the later point's level at x_i itself.
 *
 * Classification (vsh_tf_classify): the values from lo to hi, the lowest and
 * highest control point of both ramps, are cut into n_materials - 2 bins of
 * equal width (one value per bin when there are fewer values): bin k holds v
 * with floor((v - lo) (n - 2) / span) = k, span = hi - lo + 1, and is
 * material k + 1.  Material 0 takes every value below lo, material n - 1
 * every value above hi.  A material's alpha and colour are the ramps at its
 * representative value: the midpoint (rounded down) of its bin's lowest and
 * highest value, lo - 1 and hi + 1 for the two outer ones.  Alpha is
 * converted to 8 bits as (alpha 255 + 2^14) >> 15 (1.0 -> 255).  The map
 * entry e covers the values min_of_type + (e << shift) .. + 2^shift - 1 and
 * gets the material of the value min_of_type + (e << shift) + (2^shift >> 1).
 * So a voxel's alpha differs from the ramp at its own value by at most the
 * ramp's change across one bin (and one map entry), plus half a level.
 *
 * Opacity table (vsh_tf_opacity_table): the layout of plan.h and rle.h, one
 * row of 256 bytes per material (rows = vsh_material_table_rows), gradient
 * ramp multiplied in as VolPack does:
 *
 *   table[m][g] = (alpha_m G(g) + 2^14) >> 15      (alpha_m 0..255, G UQ1.15)
 *
 * rows past the last material 0.  alpha_m * G <= 255 * 2^15 < 2^23.
 */
#ifndef VSH_TRANSFER_H
#define VSH_TRANSFER_H

#include "volshade/normalize.h"

#ifdef __cplusplus
extern "C" {
#endif

#define VSH_TF_VALUE_MIN (-32768)
#define VSH_TF_VALUE_MAX 65535
#define VSH_TF_MAX_POINTS 256u

/* One control point of an opacity or gradient ramp: level UQ1.15, 0 .. 32768. */
typedef struct vsh_tf_point {
    int32_t value;
    vsh_uq15 level;
} vsh_tf_point;

/* One control point of a colour ramp. */
typedef struct vsh_tf_colour_point {
    int32_t value;
    uint8_t r, g, b;
} vsh_tf_colour_point;

/* One material of a classification: its colour, 8-bit alpha and the value
 * it stands for. */
typedef struct vsh_tf_class {
    int32_t value;
    uint8_t r, g, b, a;
} vsh_tf_class;

/* The ramp's level at value.  Errors: NULL (points, level), RANGE (n is 0 or
 * above VSH_TF_MAX_POINTS, a value outside VSH_TF_VALUE_MIN .. MAX, points
 * out of order, a level above 1.0).  Nothing is written on an error. */
vsh_status vsh_tf_eval(const vsh_tf_point *points, uint32_t n, int32_t value, vsh_uq15 *level);

/* The colour ramp's R, G, B at value (rgb[3]).  Errors as vsh_tf_eval. */
vsh_status vsh_tf_colour_eval(const vsh_tf_colour_point *points, uint32_t n, int32_t value, uint8_t rgb[3]);

/* Fills the classification map (vsh_classify_map_length(type, shift)
 * entries, map_length at least that) and n_materials materials (2 .. 256)
 * from an opacity ramp and a colour ramp (colour NULL with n_colour 0: white).
 * Errors: NULL (opacity, map, materials, colour with n_colour > 0), RANGE
 * (either ramp as vsh_tf_eval, n_materials outside 2 .. 256, unknown type, a
 * shift above the type's bits), SIZE (map_length below the map's length).
 * Nothing is written on an error. */
vsh_status vsh_tf_classify(const vsh_tf_point *opacity, uint32_t n_opacity, const vsh_tf_colour_point *colour,
                           uint32_t n_colour, vsh_scalar type, uint32_t classify_shift, uint8_t *map,
                           size_t map_length, vsh_tf_class *materials, uint32_t n_materials);

/* Bytes of the opacity table for n materials: rows * 256.  Errors: NULL,
 * RANGE (n is 0 or above 256). */
vsh_status vsh_tf_opacity_table_size(uint32_t n_materials, size_t *bytes);

/* Fills the opacity table from the materials' 8-bit alphas and a gradient
 * ramp over magnitude codes (NULL with n_gradient 0: factor 1.0).  Errors:
 * NULL (alpha, table, gradient with n_gradient > 0), RANGE (n_materials 0
 * or above 256, the ramp as vsh_tf_eval), SIZE (bytes below the size).
 * Nothing is written on an error. */
vsh_status vsh_tf_opacity_table(const uint8_t *alpha, uint32_t n_materials, const vsh_tf_point *gradient,
                                uint32_t n_gradient, uint8_t *table, size_t bytes);

#ifdef __cplusplus
}
#endif

#endif /* VSH_TRANSFER_H */
