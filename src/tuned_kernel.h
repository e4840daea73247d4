/* tuned_kernel.h - the tuned table kernels' branch-free per-voxel tail (VSH_OPT_TUNED), inline.
 *
 * Same bits as shade_word.h's reference tail, fewer instructions:
 *   - the clamp at 2^14 applied after the rounding half is added, once for
 *     both sides (the tables' own F + G never pass 2^14 + 1, so it is a branch
 *     never taken for them; tables with |E| <= 2^14 that do are still exact);
 *   - sides, the zero-gradient rule and max(0, .) folded into one mask:
 *     one-sided, x = raw + 2^(13-B), level = (x & ~(sign(x) | zero)) >> (14-B);
 *     two-sided, x = |raw| + 2^(13-B), level = (x & ~zero) >> (14-B);
 *   - each kernel's loop (kernel_*.c, one plain function per kernel) written
 *     out as a block of UNROLL voxels, their words loaded first so the
 *     scheduler can fill each load-delay slot with another voxel's work,
 *     then a tail loop of one voxel at a time; UNROLL is 4 (lut) or 2 (the
 *     others), or 1; docs/tuned-kernels.md counts the other choices.
 * Input raw: int32 Q1.14 F + G, |raw| <= 2^15 (|E| <= 2^14); output: the
 * material level 0 .. 2^B and the RGBA8 word; no value can overflow
 * (|x| <= 2^15 + 2^(13-B)).  Every access goes through
 * VSH_LD / VSH_ST, so the counted and traced builds (VSH_COUNT_MULS,
 * VSH_TRACE_MEM) are these loops as shipped - the same blocks and tail - and
 * the trace lists their loads and stores in source order.
 */
#ifndef VSH_TUNED_KERNEL_H
#define VSH_TUNED_KERNEL_H

#include "volshade/voxel.h"
#include "internal.h"

#define VSHI_TUNED_HALF_LEVEL (1 << (13 - VSH_OPT_NL_BITS))
#define VSHI_TUNED_LEVEL_SHIFT (14 - VSH_OPT_NL_BITS)
#define VSHI_TUNED_TOP (VSH_Q14_ONE + VSHI_TUNED_HALF_LEVEL) /* N.L 2^14 plus the rounding half */
#define VSHI_TUNED_MAGNITUDE_MASK (VSH_VOXEL_FIELD_MASK << VSH_VOXEL_MAGNITUDE_SHIFT)

/* All ones when the voxel has a gradient, 0 for a zero gradient (magnitude 0). */
static inline uint32_t vshi_gradient_mask(uint32_t w)
{
    return 0u - (uint32_t)((w & VSHI_TUNED_MAGNITUDE_MASK) != 0u);
}

/* The material level of raw F + G (see the header comment). */
static inline uint32_t vshi_tuned_level(int32_t raw, uint32_t w, int two_sided)
{
    uint32_t keep = vshi_gradient_mask(w);
    int32_t x;
    if (two_sided) {
        int32_t sign = raw >> 31;
        x = ((raw ^ sign) - sign) + VSHI_TUNED_HALF_LEVEL;
    } else {
        x = raw + VSHI_TUNED_HALF_LEVEL;
        keep &= ~(uint32_t)(x >> 31);
    }
    if (x > VSHI_TUNED_TOP) /* only a table whose F + G passes 2^14 gets here */
        x = VSHI_TUNED_TOP;
    return ((uint32_t)x & keep) >> VSHI_TUNED_LEVEL_SHIFT;
}

/* The same word from the level's byte offset in the row (4 * level, as the
 * LUT's level table holds it): the row's byte offset row * 4 * (2^B + 1) as
 * (4 row << B) + 4 row, or with VSH_OPT_MATERIAL_STRIDE_POW2 = 1 row << (B + 3)
 * as one shift and one mask of the voxel word. */
static inline uint32_t vshi_tuned_word_at(uint32_t level_bytes, uint32_t w, const uint32_t *materials, uint32_t mask)
{
    const unsigned char *base = (const unsigned char *)(const void *)materials;
#if VSH_OPT_MATERIAL_STRIDE_POW2
    const uint32_t row_bytes = (w >> (VSH_VOXEL_MATERIAL_SHIFT - 3 - VSH_OPT_NL_BITS)) & (mask << (3 + VSH_OPT_NL_BITS));
#else
    const uint32_t row4 = (w >> (VSH_VOXEL_MATERIAL_SHIFT - 2)) & (mask << 2);
    const uint32_t row_bytes = (row4 << VSH_OPT_NL_BITS) + row4;
#endif
    return VSH_LD((const uint32_t *)(const void *)(base + row_bytes + level_bytes));
}

/* The RGBA8 word at `level` of the voxel's material row (row *
 * VSH_MATERIAL_ROW_WORDS by shift and add, or one shift). */
static inline uint32_t vshi_tuned_word(uint32_t level, uint32_t w, const uint32_t *materials, uint32_t mask)
{
#if VSH_OPT_MATERIAL_STRIDE_POW2
    return vshi_tuned_word_at(level << 2, w, materials, mask); /* the row's byte offset: one shift, one mask */
#else
    uint32_t row = (w >> VSH_VOXEL_MATERIAL_SHIFT) & mask;
    return VSH_LD(&materials[vshi_material_row_offset(row) + level]);
#endif
}

#endif /* VSH_TUNED_KERNEL_H */
