/* voxel.h - the normalized voxel: one 32-bit word per voxel (paper section 4.2).
 *
 *   bit 31      24 23      16 15       8 7        0
 *      | material | magnitude |   phi    |  theta   |
 *
 * The layout is defined on the 32-bit value, not on bytes: pack and unpack
 * use shifts only, so a word means the same on big- and little-endian
 * targets.  (In memory the bytes of course follow the target's byte order;
 * the normalized-volume file format fixes one.)
 *
 * material   classification index, 0..255 (the caller's map decides it).
 * magnitude  gradient magnitude code: 0 means exactly zero gradient (flat
 *            region) and nothing else; a non-zero gradient gets 1..255
 *            (round(|grad f| / 2^mag_shift), at least 1, saturating at 255).
 * phi, theta  the direction of the surface normal N = -grad f / |grad f|
 *            (normalize.h): out of a dense object, towards lower values.
 * phi        polar angle from +z, 256 bins of width pi/256: code p covers
 *            [p, p+1) * pi/256 and stands for its centre (p + 1/2) * pi/256.
 *            The poles themselves are never a code centre, so no two codes
 *            coincide.
 * theta      azimuth from +x towards +y, 256 codes of width 2 pi/256: code t
 *            stands for t * 2 pi/256 and covers the half-open bin of that
 *            width centred on it; 255 and 0 are neighbours.
 *
 * Zero gradient: magnitude 0, phi 0, theta 0.  Every shading kernel gives such
 * a voxel N.L = 0, i.e. ambient light only; no direction is invented for it.
 *
 * The low 16 bits, (phi << 8) | theta, are the "normal code" (0..65535).
 */
#ifndef VSH_VOXEL_H
#define VSH_VOXEL_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define VSH_VOXEL_MATERIAL_SHIFT 24
#define VSH_VOXEL_MAGNITUDE_SHIFT 16
#define VSH_VOXEL_PHI_SHIFT 8
#define VSH_VOXEL_THETA_SHIFT 0
#define VSH_VOXEL_FIELD_MASK 0xFFu

/* Number of distinct normal codes (8 + 8 bits). */
#define VSH_NORMAL_CODES 65536u

static inline uint32_t vsh_voxel_pack(uint32_t material, uint32_t magnitude, uint32_t phi, uint32_t theta)
{
    return ((material & VSH_VOXEL_FIELD_MASK) << VSH_VOXEL_MATERIAL_SHIFT)
         | ((magnitude & VSH_VOXEL_FIELD_MASK) << VSH_VOXEL_MAGNITUDE_SHIFT)
         | ((phi & VSH_VOXEL_FIELD_MASK) << VSH_VOXEL_PHI_SHIFT)
         | ((theta & VSH_VOXEL_FIELD_MASK) << VSH_VOXEL_THETA_SHIFT);
}

static inline uint32_t vsh_voxel_material(uint32_t v)  { return (v >> VSH_VOXEL_MATERIAL_SHIFT) & VSH_VOXEL_FIELD_MASK; }
static inline uint32_t vsh_voxel_magnitude(uint32_t v) { return (v >> VSH_VOXEL_MAGNITUDE_SHIFT) & VSH_VOXEL_FIELD_MASK; }
static inline uint32_t vsh_voxel_phi(uint32_t v)       { return (v >> VSH_VOXEL_PHI_SHIFT) & VSH_VOXEL_FIELD_MASK; }
static inline uint32_t vsh_voxel_theta(uint32_t v)     { return (v >> VSH_VOXEL_THETA_SHIFT) & VSH_VOXEL_FIELD_MASK; }
static inline uint32_t vsh_voxel_normal_code(uint32_t v) { return v & 0xFFFFu; }

/* Shaded output: one RGBA8 word per voxel, R in bits 0..7, G 8..15, B 16..23,
 * A 24..31 (again defined on the value; on a little-endian host the bytes in
 * memory read R, G, B, A). */
static inline uint32_t vsh_rgba_pack(uint32_t r, uint32_t g, uint32_t b, uint32_t a)
{
    return (r & 0xFFu) | ((g & 0xFFu) << 8) | ((b & 0xFFu) << 16) | ((a & 0xFFu) << 24);
}
static inline uint32_t vsh_rgba_r(uint32_t c) { return c & 0xFFu; }
static inline uint32_t vsh_rgba_g(uint32_t c) { return (c >> 8) & 0xFFu; }
static inline uint32_t vsh_rgba_b(uint32_t c) { return (c >> 16) & 0xFFu; }
static inline uint32_t vsh_rgba_a(uint32_t c) { return (c >> 24) & 0xFFu; }

#ifdef __cplusplus
}
#endif

#endif /* VSH_VOXEL_H */
