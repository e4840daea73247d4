/* shade_word.h - the common tail of every table kernel, inline.
 *
 * From a voxel's raw F + G (int32, Q1.14) to its RGBA8 word:
 *   clamp to [-2^14, 2^14] and apply the sides (one: max(0, .); two: |.|),
 *   zero-gradient rule (magnitude code 0 -> N.L = 0),
 *   round to the nearest material level, (nl + 2^(13-B)) >> (14-B),
 *   read materials[(material & mask) * VSH_MATERIAL_ROW_WORDS + level] - the
 *   row offset is (row << B) + row, or row << (B + 1) with
 *   VSH_OPT_MATERIAL_STRIDE_POW2 = 1: no multiplication.
 * `two_sided` is a compile-time constant at every call (each kernel_*.c's
 * reference loop is inlined once per sidedness), so each instance carries no
 * branch on the sides.
 */
#ifndef VSH_SHADE_WORD_H
#define VSH_SHADE_WORD_H

#include "volshade/material.h"
#include "volshade/types.h"
#include "volshade/voxel.h"
#include "internal.h"

static inline int32_t vshi_sided_nl(int32_t nl, int two_sided)
{
    if (two_sided) {
        if (nl < 0)
            nl = -nl;
    } else if (nl < 0) {
        nl = 0;
    }
    return nl > VSH_Q14_ONE ? VSH_Q14_ONE : nl;
}

/* N.L after sides, clamp and the zero-gradient rule: 0 .. 2^14. */
static inline uint32_t vshi_voxel_nl(int32_t raw, uint32_t voxel, int two_sided)
{
    uint32_t nl = (uint32_t)vshi_sided_nl(raw, two_sided);
    uint32_t has_gradient = ((voxel >> VSH_VOXEL_MAGNITUDE_SHIFT) & VSH_VOXEL_FIELD_MASK) != 0u;
    return nl & (0u - has_gradient);
}

static inline uint32_t vshi_shade_word(uint32_t nl, uint32_t voxel, const uint32_t *materials, uint32_t mask)
{
    uint32_t level = (nl + (1u << (13 - VSH_OPT_NL_BITS))) >> (14 - VSH_OPT_NL_BITS);
    uint32_t row = (voxel >> VSH_VOXEL_MATERIAL_SHIFT) & mask;
    return VSH_LD(&materials[vshi_material_row_offset(row) + level]);
}

#endif /* VSH_SHADE_WORD_H */
