/* table_index.h - N.L from each table layout: the index folding, inline.
 *
 * Shared by the kernels, the shader's single-code query and the LUT builder,
 * so all of them do exactly the same arithmetic.  Table reads go through
 * VSH_LD, so the traced kernel build records them (internal.h).  Inputs: the light's codes
 * (pl, tl) and a normal code's (p, t); output: F + G as int32 (Q1.14, not yet
 * clamped; |F + G| <= 2^14 + 1 by construction of the entries).  No
 * multiplication: a row stride of 129 is (k << 7) + k.
 */
#ifndef VSH_TABLE_INDEX_H
#define VSH_TABLE_INDEX_H

#include "volshade/tables.h"
#include "internal.h"

/* paper768: F rows k + 256 for k = pl - p in [-255, 255]; G rows k + 256 for
 * k = pl + p + 1 in [1, 511]; 256 delta-theta columns, no folding. */
static inline int32_t vshi_nl_paper768(const vsh_q14 *tables, uint32_t pl, uint32_t tl, uint32_t p, uint32_t t)
{
    const vsh_q14 *f = tables;
    const vsh_q14 *g = tables + VSH_PAPER768_ROWS * VSH_PAPER768_COLS;
    uint32_t d = (tl - t) & 255u;
    return (int32_t)VSH_LD(&f[((pl + 256u - p) << 8) | d]) + (int32_t)VSH_LD(&g[((pl + p + 257u) << 8) | d]);
}

/* paper128: T[k][d] for k in [0, 256]: |pl - p| for F; pl + p + 1 folded
 * about pi (k -> 512 - k) for G, whose delta-theta is shifted by pi. */
static inline int32_t vshi_nl_paper128(const vsh_q14 *tables, uint32_t pl, uint32_t tl, uint32_t p, uint32_t t)
{
    uint32_t d = (tl - t) & 255u;
    uint32_t kf = pl >= p ? pl - p : p - pl;
    uint32_t s = pl + p + 1u;
    uint32_t kg = s <= 256u ? s : 512u - s;
    return (int32_t)VSH_LD(&tables[(kf << 8) | d]) + (int32_t)VSH_LD(&tables[(kg << 8) | ((d + 128u) & 255u)]);
}

/* quarter: Q[k][d] for k, d in [0, 128]; k above 128 reads row 256 - k with
 * the sign flipped; d folds to min(d, 256 - d) for F and |d - 128| for G. */
static inline int32_t vshi_quarter_term(const vsh_q14 *tables, uint32_t k, uint32_t d)
{
    if (k <= 128u)
        return (int32_t)VSH_LD(&tables[(k << 7) + k + d]);
    k = 256u - k;
    return -(int32_t)VSH_LD(&tables[(k << 7) + k + d]);
}

static inline int32_t vshi_nl_quarter(const vsh_q14 *tables, uint32_t pl, uint32_t tl, uint32_t p, uint32_t t)
{
    uint32_t d = (tl - t) & 255u;
    uint32_t df = d <= 128u ? d : 256u - d;
    uint32_t dg = d >= 128u ? d - 128u : 128u - d;
    uint32_t kf = pl >= p ? pl - p : p - pl;
    uint32_t s = pl + p + 1u;
    uint32_t kg = s <= 256u ? s : 512u - s;
    return vshi_quarter_term(tables, kf, df) + vshi_quarter_term(tables, kg, dg);
}

#endif /* VSH_TABLE_INDEX_H */
