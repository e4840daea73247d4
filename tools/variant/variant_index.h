/* variant_index.h - N.L from each table layout of one configuration: the index folding, inline.
 *
 * The A-bit form of src/table_index.h, shared by the kernels, the single-code
 * query and the LUT builder so all of them do the same arithmetic.  Inputs:
 * the light's codes (pl, tl) and a normal's (p, t), each < N = 2^A; output:
 * F + G in int32, Q1.Q, not yet clamped (|F + G| <= 2^Q + 1).  No
 * multiplication: the quarter row stride N/2 + 1 is (k << (A - 1)) + k.
 */
#ifndef VSHV_VARIANT_INDEX_H
#define VSHV_VARIANT_INDEX_H

#include "variant_config.h"

/* paper768: F rows k + N for k = pl - p in [-(N-1), N-1]; G rows k + N for
 * k = pl + p + 1 in [1, 2N - 1]; N delta-theta columns. */
static inline int32_t vshv_nl_paper768(const vshv_entry *tables, uint32_t pl, uint32_t tl, uint32_t p, uint32_t t)
{
    const vshv_entry *f = tables;
    const vshv_entry *g = tables + (size_t)3u * VSHV_N * VSHV_N;
    uint32_t d = (tl - t) & VSHV_CODE_MASK;
    return (int32_t)VSHV_LD(&f[((pl + VSHV_N - p) << VSHV_A) | d])
         + (int32_t)VSHV_LD(&g[((pl + p + 1u + VSHV_N) << VSHV_A) | d]);
}

/* paper128: T[k][d], k in [0, N]: |pl - p| for F; pl + p + 1 folded about pi
 * for G, whose delta-theta is shifted by pi (N/2 codes). */
static inline int32_t vshv_nl_paper128(const vshv_entry *tables, uint32_t pl, uint32_t tl, uint32_t p, uint32_t t)
{
    uint32_t d = (tl - t) & VSHV_CODE_MASK;
    uint32_t kf = pl >= p ? pl - p : p - pl;
    uint32_t s = pl + p + 1u;
    uint32_t kg = s <= VSHV_N ? s : 2u * VSHV_N - s;
    return (int32_t)VSHV_LD(&tables[(kf << VSHV_A) | d])
         + (int32_t)VSHV_LD(&tables[(kg << VSHV_A) | ((d + VSHV_HALF) & VSHV_CODE_MASK)]);
}

/* quarter: Q[k][d], k, d in [0, N/2]; k above N/2 reads row N - k negated. */
static inline int32_t vshv_quarter_term(const vshv_entry *tables, uint32_t k, uint32_t d)
{
    if (k <= VSHV_HALF)
        return (int32_t)VSHV_LD(&tables[(k << (VSHV_A - 1)) + k + d]);
    k = VSHV_N - k;
    return -(int32_t)VSHV_LD(&tables[(k << (VSHV_A - 1)) + k + d]);
}

static inline int32_t vshv_nl_quarter(const vshv_entry *tables, uint32_t pl, uint32_t tl, uint32_t p, uint32_t t)
{
    uint32_t d = (tl - t) & VSHV_CODE_MASK;
    uint32_t df = d <= VSHV_HALF ? d : VSHV_N - d;
    uint32_t dg = d >= VSHV_HALF ? d - VSHV_HALF : VSHV_HALF - d;
    uint32_t kf = pl >= p ? pl - p : p - pl;
    uint32_t s = pl + p + 1u;
    uint32_t kg = s <= VSHV_N ? s : 2u * VSHV_N - s;
    return vshv_quarter_term(tables, kf, df) + vshv_quarter_term(tables, kg, dg);
}

/* Any table layout (not LUT); 0 for another. */
static inline int32_t vshv_nl_layout(vshv_layout layout, const vshv_entry *tables, uint32_t pl, uint32_t tl,
                                     uint32_t p, uint32_t t)
{
    switch (layout) {
    case VSHV_LAYOUT_PAPER768: return vshv_nl_paper768(tables, pl, tl, p, t);
    case VSHV_LAYOUT_PAPER128: return vshv_nl_paper128(tables, pl, tl, p, t);
    case VSHV_LAYOUT_QUARTER: return vshv_nl_quarter(tables, pl, tl, p, t);
    case VSHV_LAYOUT_LUT: break;
    }
    return 0;
}

static inline int32_t vshv_clamp(int32_t v)
{
    if (v > VSHV_ONE)
        return VSHV_ONE;
    if (v < -VSHV_ONE)
        return -VSHV_ONE;
    return v;
}

/* After sides and clamp: 0 .. 2^Q. */
static inline int32_t vshv_sided(int32_t nl, int two_sided)
{
    if (nl < 0)
        nl = two_sided ? -nl : 0;
    return nl > VSHV_ONE ? VSHV_ONE : nl;
}

/* ... and the zero-gradient rule: magnitude code 0 -> N.L = 0. */
static inline uint32_t vshv_voxel_nl(int32_t raw, uint32_t voxel, int two_sided)
{
    uint32_t nl = (uint32_t)vshv_sided(raw, two_sided);
    uint32_t has_gradient = ((voxel >> VSHV_MAG_SHIFT) & VSHV_MAG_MAX) != 0u;
    return nl & (0u - has_gradient);
}

/* N.L (0 .. 2^Q) to the nearest of the material table's 2^B + 1 levels. */
static inline uint32_t vshv_level(uint32_t nl)
{
#if VSHV_Q > VSH_OPT_NL_BITS
    return (nl + (1u << (VSHV_Q - 1 - VSH_OPT_NL_BITS))) >> (VSHV_Q - VSH_OPT_NL_BITS);
#elif VSHV_Q == VSH_OPT_NL_BITS
    return nl;
#else
    return nl << (VSH_OPT_NL_BITS - VSHV_Q); /* exact: every Q1.6 value is a level */
#endif
}

static inline uint32_t vshv_shade_word(uint32_t nl, uint32_t voxel, const uint32_t *materials, uint32_t mask)
{
    uint32_t row = (voxel >> 24) & mask;
#if VSH_OPT_MATERIAL_STRIDE_POW2
    return VSHV_LD(&materials[(row << (VSH_OPT_NL_BITS + 1)) + vshv_level(nl)]); /* VSH_MATERIAL_ROW_WORDS = 2^(bits + 1) */
#else
    return VSHV_LD(&materials[(row << VSH_OPT_NL_BITS) + row + vshv_level(nl)]); /* VSH_MATERIAL_ROW_WORDS = 2^bits + 1 */
#endif
}

#endif /* VSHV_VARIANT_INDEX_H */
