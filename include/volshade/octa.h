/* octa.h - the octahedral 16-bit normal code: encoder, decoder, per-light LUT.
 *
 * An alternative to the paper's spherical phi/theta code (voxel.h), for the
 * LUT kernel only (the F + G tables need the angle codes).  A voxel word keeps
 * material in bits 31-24 and magnitude in 23-16 (voxel.h, normalize.h); its
 * low 16 bits hold u in 15-8 and v in 7-0.
 *
 * The map.  A direction d = (x, y, z) is projected on the octahedron
 * |x| + |y| + |z| = 1, p = d / (|x| + |y| + |z|).  The upper hemisphere
 * (z >= 0) is (u, v) = (p_x, p_y); the lower one (z < 0) is folded over the
 * diagonals |u| + |v| = 1:  (u, v) = ((1 - |p_y|) sgn p_x, (1 - |p_x|) sgn p_y)
 * with sgn 0 = +1.  The whole sphere covers the square [-1, 1]^2; the map is
 * continuous across the equator (the diagonals).
 *
 * The codes are GRID POINTS, not cell centres: a byte U stands for
 * s = max(U, 1) - 128 in -127..127 and u = s / 127 (the "snorm8" grid).  So
 * u = 0, u = +-1, the poles (0x8080 is +z, 0xFFFF -z), the axes and the
 * equator are exactly representable.  Byte 0 repeats byte 1 and is never
 * produced; on the border of the square the two lower-hemisphere codes
 * (s_u, +-127) with s_u < 0 repeat (|s_u|, ...) and likewise for s_v (the
 * encoder takes sgn 0 = +1), and the four corners are all -z.
 *
 * Encoding is exact nearest-grid-point rounding on the map, per axis:
 *   |s_u| = round(127 a / L), a = |x| (z >= 0) or L - |y| (z < 0),
 *   |s_v| = round(127 b / L), b = |y| (z >= 0) or L - |x| (z < 0),
 *   L = |x| + |y| + |z|, rounded half up on the magnitude (so half away from
 *   zero after the sign), in uint32 only.  The division by L is done as a
 *   7-step shift-and-subtract (no DIV instruction, no 64-bit division, no
 *   multiplication): per voxel two of them, a 28-instruction MIPS I routine
 *   whose loop runs 7 times (about 50 instructions executed each).  The
 *   magnitude code adds three MULTU (|g|^2 in uint64).
 *   The rounded point may cross the equator diagonal; it then decodes to the
 *   neighbouring point of the other hemisphere, which is the same place on the
 *   sphere's map.
 *
 * A zero gradient gets magnitude 0 and code 0 (which decodes to -z but is
 * never produced for a non-zero gradient); the LUT kernel shades it with
 * N.L = 0, ambient only, exactly as for the spherical code.
 */
#ifndef VSH_OCTA_H
#define VSH_OCTA_H

#include "volshade/normalize.h"
#include "volshade/shade.h"
#include "volshade/types.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Code of the +z pole (u = v = 0) and of the zero gradient. */
#define VSH_OCTA_POLE_CODE 0x8080u
#define VSH_OCTA_ZERO_CODE 0x0000u
/* Grid points per half axis: u = s / 127. */
#define VSH_OCTA_STEPS 127

/* Magnitude code and octahedral code of the direction of g itself
 * (components in [-2^25, 2^25], as vsh_encode_gradient; vsh_octa_normalize
 * passes -g, the normal).
 *   magnitude  normalize.h's definition, round(|g| / 2^(mag_shift + 1)) half
 *              up, at least 1 for g != 0, saturating at 255: computed exactly
 *              (4|g|^2 in uint64, one 9-step integer square root).  It can
 *              differ by one code from vsh_encode_gradient's CORDIC estimate
 *              next to a tie, never otherwise.
 *   code16     u << 8 | v, as above; 0 for g = 0.
 * Errors: NULL (any pointer), RANGE (mag_shift > 24, a component outside
 * [-2^25, 2^25]).  On error nothing is written. */
vsh_status vsh_octa_encode_gradient(const int32_t g[3], uint32_t mag_shift, uint32_t *magnitude,
                                    uint32_t *code16);

/* The code's direction as a unit vector in Q1.14 (any 16-bit value; the high
 * bits of code16 are ignored).  Each component is round(2^14 c_i / |c|),
 * correctly rounded (half away from zero) from the code's exact integer
 * vector c (|c|_1 = 127), integer-only: error at most 1/2 LSB per component
 * against the exact unit vector, so | |n| - 2^14 | <= sqrt(3)/2 LSB and the
 * angle to the exact direction is at most 5.3e-5 rad (0.003 degrees). */
void vsh_octa_decode_q14(uint32_t code16, int32_t n[3]);

/* Fills lut (VSH_LUT_ENTRIES Q1.14 entries, `bytes` >= VSH_LUT_BYTES, 2-byte
 * aligned) with entry[code] = round(2^14 n(code) . l), clamped to
 * [-2^14, 2^14], signed (the kernel applies the sides and the zero-gradient
 * rule, shade.h), where n is the code's exact unit direction and l the
 * light's (the direction its phi/theta codes stand for, light.h).
 * Integer-only: l in Q2.30 from vsh_cos_q30, 1/|c| in Q30 per distinct |c|
 * (8,256 of them, a 24-step bisection each, 64-bit products), then two or
 * three 64-bit additions per entry.  Error against the exact value at most
 * 1/2 LSB + 0.002 LSB.  Errors: NULL, SIZE, ALIGN. */
vsh_status vsh_octa_lut_build(const vsh_light *light, vsh_q14 *lut, size_t bytes);

/* For a shader initialised with VSH_KERNEL_LUT (shade.h): sets the light and
 * builds the octahedral LUT into its lut, so vsh_shade, vsh_shade_nl and
 * vsh_kernel_lut shade octa-coded voxels unchanged.  A later
 * vsh_shader_set_light would rebuild the spherical LUT instead.  An attached
 * level table (vsh_shader_attach_lut_levels) is derived again from the new
 * LUT.  Errors: NULL (shader, or its lut), LAYOUT (a shader of a table kernel,
 * which reads the angle codes and cannot shade octa codes). */
vsh_status vsh_octa_shader_set_light(vsh_shader *shader, vsh_light light);

/* vsh_normalize_slab / vsh_normalize with the octahedral code in the low 16
 * bits (material and magnitude as normalize.h; the gradient and its walk are
 * the library's own).  Errors: as vsh_normalize_slab / vsh_normalize: NULL,
 * RANGE, SIZE, ALIGN (out not 4-byte aligned), OVERFLOW. */
vsh_status vsh_octa_normalize_slab(const vsh_volume *volume, const vsh_normalize_params *params,
                                   uint32_t z_begin, uint32_t z_end, uint32_t *out, size_t out_count);
vsh_status vsh_octa_normalize(const vsh_volume *volume, const vsh_normalize_params *params,
                              uint32_t *out, size_t out_count);

#ifdef __cplusplus
}
#endif

#endif /* VSH_OCTA_H */
