/* kernel_quarter.c - table shading kernel over one table Q[129][129], phi folded about pi/2 with
 * the sign applied and delta-theta folded about pi (33,282 bytes).
 *
 * in: packed voxels (voxel.h); tables: Q1.14 entries, |E| <= 2^14;
 * accumulator: F + G in int32 (cannot wrap: |F + G| <= 2^15), clamped to
 * [-2^14, 2^14]; out: RGBA8 words from the material table.  No
 * multiplication per voxel: VSH_MUL appears nowhere in the kernel.
 * vsh_kernel_quarter_ref is the reference loop (shade_word.h, table_index.h);
 * vsh_kernel_quarter is the tuned loop (tuned_kernel.h, tuned_index.h: the
 * row folds read from two constant 511-word tables below, the column fold
 * branch-free) when VSH_OPT_TUNED is 1, the reference loop again when it is
 * 0: same bits.
 */
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"
#include "table_index.h"
#include "tuned_index.h"
#include "tuned_kernel.h"

#define QUARTER_REF_SETUP                     \
    const vsh_q14 *tables = s->tables;        \
    const uint32_t pl = s->light.phi;         \
    const uint32_t tl = s->light.theta;
#define QUARTER_REF_NL vshi_nl_quarter(tables, pl, tl, vsh_voxel_phi(w), vsh_voxel_theta(w))

VSHI_DEFINE_KERNEL(vsh_kernel_quarter_ref, QUARTER_REF_SETUP, QUARTER_REF_NL)

#if VSH_OPT_TUNED
/* The tuned loop's row folds (tuned_index.h), constant for every light and table: entry i of
 * [0] folds row distance a = 128 - |i - 255| (F, i = pl - p + 255), of [1] a = |255 - i| - 128
 * (G, i = pl + p), each as the byte offset of row 128 - |a| (stride 129 entries of 2 bytes) in
 * bits 0..15 (at most 128 * 258 = 33,024) and bit 31 when a < 0.  Expanded by the preprocessor
 * from the formula, 2 x 511 words = 4,088 bytes of .rodata. */
#define QF_ABS(x) ((x) < 0 ? -(x) : (x))
#define QF_ENTRY(a) ((uint32_t)(128 - QF_ABS(a)) * 258u | ((a) < 0 ? 0x80000000u : 0u))
#define QF_F(i) QF_ENTRY(128 - QF_ABS((i) - 255))
#define QF_G(i) QF_ENTRY(QF_ABS(255 - (i)) - 128)
#define QF_R1(M, i) M(i)
#define QF_R2(M, i) QF_R1(M, i), QF_R1(M, (i) + 1)
#define QF_R4(M, i) QF_R2(M, i), QF_R2(M, (i) + 2)
#define QF_R8(M, i) QF_R4(M, i), QF_R4(M, (i) + 4)
#define QF_R16(M, i) QF_R8(M, i), QF_R8(M, (i) + 8)
#define QF_R32(M, i) QF_R16(M, i), QF_R16(M, (i) + 16)
#define QF_R64(M, i) QF_R32(M, i), QF_R32(M, (i) + 32)
#define QF_R128(M, i) QF_R64(M, i), QF_R64(M, (i) + 64)
#define QF_R256(M, i) QF_R128(M, i), QF_R128(M, (i) + 128)
#define QF_ALL(M) \
    QF_R256(M, 0), QF_R128(M, 256), QF_R64(M, 384), QF_R32(M, 448), QF_R16(M, 480), QF_R8(M, 496), \
        QF_R4(M, 504), QF_R2(M, 508), QF_R1(M, 510)

static const uint32_t quarter_fold_table[2][VSHI_QUARTER_FOLD_ENTRIES] = {{QF_ALL(QF_F)}, {QF_ALL(QF_G)}};

/* The kernel reads the fold tables' address through this volatile pointer, once per call: gcc
 * then keeps each per-call fold pointer in one register instead of re-adding the symbol's
 * address per voxel (with q256 below: 54.5 -> 52.5 instructions per voxel on MIPS I). */
static const uint32_t (*const volatile quarter_fold_rows)[VSHI_QUARTER_FOLD_ENTRIES] = quarter_fold_table;

#define QUARTER_SETUP                                                                          \
    vshi_quarter_folds folds;                                                                  \
    const uint32_t(*const rows)[VSHI_QUARTER_FOLD_ENTRIES] = quarter_fold_rows;                \
    folds.q = (const unsigned char *)(const void *)s->tables;                                  \
    folds.q256 = folds.q + 256;                                                                \
    folds.f = (const unsigned char *)(const void *)(rows[0] + s->light.phi + 255u);            \
    folds.g = (const unsigned char *)(const void *)(rows[1] + s->light.phi);                   \
    folds.tl2 = (uint32_t)s->light.theta << 1;
#define QUARTER_LEVEL(w) vshi_tuned_level(vshi_tuned_nl_quarter(&folds, (w)), (w), two_sided)
#ifndef QUARTER_UNROLL
#define QUARTER_UNROLL 2 /* voxels per iteration of the tuned loop */
#endif
VSHI_DEFINE_TUNED_LOOP(quarter_tuned, QUARTER_UNROLL, QUARTER_SETUP, QUARTER_LEVEL, vshi_tuned_word)
VSHI_DEFINE_TUNED_KERNEL(vsh_kernel_quarter, quarter_tuned)
#else
VSHI_DEFINE_KERNEL(vsh_kernel_quarter, QUARTER_REF_SETUP, QUARTER_REF_NL)
#endif
