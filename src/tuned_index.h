/* tuned_index.h - raw F + G of one voxel word for the tuned table kernels (VSH_OPT_TUNED), inline.
 *
 * The same table entries as table_index.h, reached with fewer instructions:
 * the indices are byte offsets taken straight from the voxel word shifted
 * left once (w1 = w << 1 holds 2p at bits 9..16 and 2t at bits 1..8), the
 * delta-theta wrap is one mask of (2 tl - w1), and the light's part of every
 * row offset is folded into per-call base pointers (vshi_tuned_bases).
 * Output: F + G as int32, Q1.14, bit for bit table_index.h's; no
 * multiplication; every table read (quarter's fold words too) through VSH_LD.
 */
#ifndef VSH_TUNED_INDEX_H
#define VSH_TUNED_INDEX_H

#include "volshade/shade.h"
#include "volshade/tables.h"
#include "internal.h"

#define VSHI_PHI_BYTES_MASK 0x1FE00u /* 2p << 8: a 256-entry row of Q1.14 is 512 bytes */
#define VSHI_DTHETA_BYTES_MASK 0x1FEu /* 2d */

/* The light's share of the table addresses, computed once per kernel call. */
typedef struct vshi_tuned_bases {
    const unsigned char *f;  /* paper768: F row pl + 256; paper128: T */
    const unsigned char *g;  /* paper768: G row pl + 257; paper128: T row 256 */
    uint32_t pl9;            /* pl << 9 */
    uint32_t c9;             /* (255 - pl) << 9 */
    uint32_t tl2;            /* tl << 1 */
} vshi_tuned_bases;

static inline vshi_tuned_bases vshi_tuned_bases_of(const vsh_shader *s)
{
    const unsigned char *t = (const unsigned char *)(const void *)s->tables;
    const uint32_t pl = s->light.phi, tl = s->light.theta;
    vshi_tuned_bases b;
    b.f = t;
    b.g = t;
    if (s->layout == VSH_LAYOUT_PAPER768) {
        b.f = t + ((pl + 256u) << 9);
        b.g = t + ((size_t)VSH_PAPER768_ROWS * VSH_PAPER768_COLS * 2u) + ((pl + 257u) << 9);
    } else if (s->layout == VSH_LAYOUT_PAPER128) {
        b.g = t + (256u << 9);
    }
    b.pl9 = pl << 9;
    b.c9 = (255u - pl) << 9;
    b.tl2 = tl << 1;
    return b;
}

static inline int32_t vshi_q14_at(const unsigned char *p)
{
    return (int32_t)VSH_LD((const vsh_q14 *)(const void *)p);
}

static inline uint32_t vshi_abs_diff(uint32_t a, uint32_t b)
{
    int32_t d = (int32_t)a - (int32_t)b;
    int32_t sign = d >> 31;
    return (uint32_t)((d ^ sign) - sign);
}

/* paper768: F at row pl - p + 256, G at row pl + p + 257, column d = tl - t mod 256. */
static inline int32_t vshi_tuned_nl_paper768(const vshi_tuned_bases *b, uint32_t w)
{
    const uint32_t w1 = w << 1;
    const uint32_t p9 = w1 & VSHI_PHI_BYTES_MASK;
    const uint32_t d2 = (b->tl2 - w1) & VSHI_DTHETA_BYTES_MASK;
    const int32_t f = vshi_q14_at(b->f - p9 + d2); /* F, then G: the traced order */
    const int32_t g = vshi_q14_at(b->g + p9 + d2);
    return f + g;
}

/* paper128: F = T[|pl - p|][d]; G = T[256 - |255 - pl - p|][d + 128 mod 256]
 * (pl + p + 1 folded about 256, as table_index.h; d + 128 flips bit 8 of 2d). */
static inline int32_t vshi_tuned_nl_paper128(const vshi_tuned_bases *b, uint32_t w)
{
    const uint32_t w1 = w << 1;
    const uint32_t p9 = w1 & VSHI_PHI_BYTES_MASK;
    const uint32_t d2 = (b->tl2 - w1) & VSHI_DTHETA_BYTES_MASK;
    const int32_t f = vshi_q14_at(b->f + vshi_abs_diff(b->pl9, p9) + d2); /* F, then G: the traced order */
    const int32_t g = vshi_q14_at(b->g - vshi_abs_diff(b->c9, p9) + (d2 ^ 0x100u));
    return f + g;
}

/* quarter: kf = |pl - p|, kg = 256 - |255 - pl - p| (unfolded rows), folded about row 128 with the
 * sign applied, and df = 128 - |128 - d|, dg = |d - 128|.  The row folds come from one constant
 * table of 767 words (3,068 bytes; what entry i is: vshi_quarter_fold_entry below, from which
 * tools/gentables writes the table at build time for kernel_quarter.c to include) read as two of
 * 511, folds_f and folds_g = folds_f + 256: a row's byte offset in bits 0..15, bit 31 when the
 * term is negated.  f = folds_f + pl + 255 and g = folds_g + pl are per-call pointers, so
 * F's fold is f[-p] and G's is g[p] (4p bytes away, 4p taken from the voxel word with one shift and
 * one mask): two loads replace the folding arithmetic.  Same entries,
 * same signs, same sum as table_index.h's vshi_nl_quarter, bit for bit, for any table. */
typedef struct vshi_quarter_folds {
    const unsigned char *q;  /* the quarter table Q[129][129] */
    const unsigned char *q256; /* q + 256: column 128 of row 0, where F's column 128 - |d - 128| counts from */
    const unsigned char *f;  /* folds_f + pl + 255, as a byte address */
    const unsigned char *g;  /* folds_g + pl, as a byte address */
    uint32_t tl2;            /* tl << 1 */
} vshi_quarter_folds;

#define VSHI_QUARTER_FOLD_ENTRIES 511u
#define VSHI_QUARTER_FOLD_TABLE_ENTRIES (2u * VSHI_QUARTER_FOLD_ENTRIES - 255u) /* 767: G's 511 start at F's 256 */
#define VSHI_QUARTER_FOLD_OFFSET_MASK 0xFFFFu

VSH_STATIC_ASSERT(VSH_QUARTER_COLS == 129u, quarter_fold_row_stride_is_258_bytes);

/* Entry i (0 .. 766) of the fold table: the one definition, which tools/gentables writes out.
 * Row distance a = 128 - |i - 255| for i <= 510 (folds_f) and a = |255 - (i - 256)| - 128 for
 * i >= 256 (folds_g = folds_f + 256; on 256 .. 510 both are 383 - i); the word is the byte offset
 * (row 128 - |a|) * 258, at most 128 * 258 = 33,024, with bit 31 set when a < 0. */
static inline uint32_t vshi_quarter_fold_entry(uint32_t i)
{
    const int32_t a = i <= 510u ? 128 - (int32_t)vshi_abs_diff(i, 255u) : (int32_t)i - 639;
    const uint32_t row = 128u - (uint32_t)(a < 0 ? -a : a);
    return ((row << 8) + (row << 1)) | (a < 0 ? 0x80000000u : 0u); /* row * 258: Q's row stride in bytes */
}

/* The signed term of `v`, the entry read at `fold`'s row. */
static inline int32_t vshi_quarter_fold_sign(int32_t v, uint32_t fold)
{
    const int32_t sign = (int32_t)fold >> 31;
    return (v ^ sign) - sign;
}

static inline int32_t vshi_tuned_nl_quarter(const vshi_quarter_folds *b, uint32_t w)
{
    const uint32_t p4 = (w >> 6) & 0x3FCu;                            /* 4p: a word per fold entry */
    const uint32_t d2 = (b->tl2 - (w << 1)) & VSHI_DTHETA_BYTES_MASK; /* 2d */
    const uint32_t dg2 = vshi_abs_diff(d2, 256u);                     /* 2 |d - 128|; F's column is 128 - that */
    /* F's fold, G's fold, F's entry, G's entry: the traced order */
    const uint32_t ff = VSH_LD((const uint32_t *)(const void *)(b->f - p4));
    const uint32_t fg = VSH_LD((const uint32_t *)(const void *)(b->g + p4));
    const int32_t vf = vshi_q14_at(b->q256 + (ff & VSHI_QUARTER_FOLD_OFFSET_MASK) - dg2);
    const int32_t vg = vshi_q14_at(b->q + (fg & VSHI_QUARTER_FOLD_OFFSET_MASK) + dg2);
    return vshi_quarter_fold_sign(vf, ff) + vshi_quarter_fold_sign(vg, fg);
}

#endif /* VSH_TUNED_INDEX_H */
