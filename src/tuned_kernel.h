/* tuned_kernel.h - the tuned table-kernel loop (VSH_OPT_TUNED) and its branch-free tail, inline.
 *
 * Same bits as shade_word.h's reference tail, fewer instructions:
 *   - the clamp at 2^14 applied after the rounding half is added, once for
 *     both sides (the tables' own F + G never pass 2^14 + 1, so it is a branch
 *     never taken for them; tables with |E| <= 2^14 that do are still exact);
 *   - sides, the zero-gradient rule and max(0, .) folded into one mask:
 *     one-sided, x = raw + 2^(13-B), level = (x & ~(sign(x) | zero)) >> (14-B);
 *     two-sided, x = |raw| + 2^(13-B), level = (x & ~zero) >> (14-B);
 *   - the loop unrolled (by 4, 2 or 1, per kernel: whatever needs no register
 *     spill on MIPS I), the voxel words loaded first so the scheduler can fill
 *     each load-delay slot with another voxel's work.
 * Input raw: int32 Q1.14 F + G, |raw| <= 2^15 (|E| <= 2^14); output: the
 * material level 0 .. 2^B and the RGBA8 word; no value can overflow
 * (|x| <= 2^15 + 2^(13-B)).  Every access goes through
 * VSH_LD / VSH_ST, so the traced build sees the same loads and stores.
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

/* The RGBA8 word at `level` of the voxel's material row (row * (2^B + 1) by
 * shift and add). */
static inline uint32_t vshi_tuned_word(uint32_t level, uint32_t w, const uint32_t *materials, uint32_t mask)
{
    uint32_t row = (w >> VSH_VOXEL_MATERIAL_SHIFT) & mask;
    return VSH_LD(&materials[(row << VSH_OPT_NL_BITS) + row + level]);
}

/* The same word from the level's byte offset in the row (4 * level, as the
 * LUT's level table holds it): row * 4 * (2^B + 1) as (4 row << B) + 4 row. */
static inline uint32_t vshi_tuned_word_at(uint32_t level_bytes, uint32_t w, const uint32_t *materials, uint32_t mask)
{
    const uint32_t row4 = (w >> (VSH_VOXEL_MATERIAL_SHIFT - 2)) & (mask << 2);
    const unsigned char *base = (const unsigned char *)(const void *)materials;
    return VSH_LD((const uint32_t *)(const void *)(base + (row4 << VSH_OPT_NL_BITS) + row4 + level_bytes));
}

/* The traced build (VSH_TRACE_MEM) keeps one voxel per iteration: the same
 * loads and stores, reported voxel by voxel in the order the trace replay
 * (tests/test_tracemem.c, the cache profiler) expects; the other builds
 * unroll as asked. */
#if defined(VSH_TRACE_MEM)
#define VSHI_TUNED_UNROLL(u) 1
#else
#define VSHI_TUNED_UNROLL(u) (u)
#endif

/* Defines the static always-inline loop NAME(shader, in, out, n, two_sided):
 * SETUP declares what LEVEL(w) needs (from `s` and `two_sided`), LEVEL(w) is
 * the voxel's material level and WORD(level, w, materials, mask) its RGBA8
 * word.  UNROLL (1, 2 or 4, a constant) voxels per iteration, their words
 * loaded first, then the rest one by one; the loop ends on a pointer compare. */
#define VSHI_DEFINE_TUNED_LOOP(NAME, UNROLL, SETUP, LEVEL, WORD)                                      \
    static VSH_ALWAYS_INLINE void NAME(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n, \
                                       int two_sided)                                                 \
    {                                                                                                 \
        const uint32_t *materials = s->materials;                                                     \
        const uint32_t mask = s->material_mask;                                                       \
        const uint32_t *const end = in + n;                                                           \
        const uint32_t *const body_end = in + (n - n % VSHI_TUNED_UNROLL(UNROLL));                    \
        SETUP                                                                                         \
        (void)two_sided;                                                                              \
        if (VSHI_TUNED_UNROLL(UNROLL) == 4) {                                                         \
            for (; in != body_end; in += 4, out += 4) {                                               \
                const uint32_t w0 = VSH_LD(&in[0]), w1 = VSH_LD(&in[1]);                               \
                const uint32_t w2 = VSH_LD(&in[2]), w3 = VSH_LD(&in[3]);                               \
                const uint32_t c0 = WORD(LEVEL(w0), w0, materials, mask);                             \
                const uint32_t c1 = WORD(LEVEL(w1), w1, materials, mask);                             \
                const uint32_t c2 = WORD(LEVEL(w2), w2, materials, mask);                             \
                const uint32_t c3 = WORD(LEVEL(w3), w3, materials, mask);                             \
                VSH_ST(&out[0], c0);                                                                  \
                VSH_ST(&out[1], c1);                                                                  \
                VSH_ST(&out[2], c2);                                                                  \
                VSH_ST(&out[3], c3);                                                                  \
            }                                                                                         \
        } else if (VSHI_TUNED_UNROLL(UNROLL) == 2) {                                                  \
            for (; in != body_end; in += 2, out += 2) {                                               \
                const uint32_t w0 = VSH_LD(&in[0]), w1 = VSH_LD(&in[1]);                               \
                const uint32_t c0 = WORD(LEVEL(w0), w0, materials, mask);                             \
                const uint32_t c1 = WORD(LEVEL(w1), w1, materials, mask);                             \
                VSH_ST(&out[0], c0);                                                                  \
                VSH_ST(&out[1], c1);                                                                  \
            }                                                                                         \
        }                                                                                             \
        for (; in != end; ++in, ++out) {                                                              \
            const uint32_t w = VSH_LD(in);                                                            \
            VSH_ST(out, WORD(LEVEL(w), w, materials, mask));                                          \
        }                                                                                             \
    }

/* Defines the public kernel NAME over the loop LOOP, one instance per sidedness. */
#define VSHI_DEFINE_TUNED_KERNEL(NAME, LOOP)                                                   \
    void VSH_VARIANT(NAME)(const vsh_shader *s, const uint32_t *in, uint32_t *out, size_t n)  \
    {                                                                                         \
        if (s->sides == VSH_TWO_SIDED)                                                        \
            LOOP(s, in, out, n, 1);                                                           \
        else                                                                                  \
            LOOP(s, in, out, n, 0);                                                           \
    }

#endif /* VSH_TUNED_KERNEL_H */
