/* tables.h - the N.L tables of the paper (eqs. 14-17) in several layouts.
 *
 * With phi and theta codes as in voxel.h (u = pi/256), for a normal (pN, tN)
 * and a light (pL, tL), d = (tL - tN) mod 256:
 *
 *   N.L = F(pL - pN, d) + G(pL + pN + 1, d)
 *   F(k, d) = cos(k u) cos^2(d u) = 1/2 cos(dphi) (1 + cos dtheta)   (eq. 15)
 *   G(k, d) = cos(k u) sin^2(d u) = F(k, d + 128)                     (eq. 16)
 *
 * Every entry of every layout is E(k, d) = round(2^14 cos(k u) cos^2(d u)),
 * Q1.14 (vsh_q14), rounded half away from zero from an integer-only cosine
 * (vsh_cos_q30, within 1.2 LSB of Q2.30).  That is the correctly rounded
 * value except where the exact one lies within 7e-5 LSB of a tie (one entry
 * value, 12762.49998 at k = 43, d = 26 and its mirrors, rounds up; the tests
 * measure this).  All layouts hold the same numbers and give the same N.L
 * bits; they differ only in how many bytes they take and how much index
 * arithmetic folds an index into them.  |E| <= 2^14, and N.L = F + G is summed
 * in 32 bits and clamped to [-2^14, 2^14] by the kernels.
 *
 * Layouts (caller-owned buffers of vsh_q14, 2-byte aligned):
 *
 *   PAPER768  the paper's section 5: F and G, each 768 rows (phi index
 *             k + 256 for k in [-256, 512), i.e. [-pi, 2pi)) of 256 delta-
 *             theta entries.  No folding.  786,432 bytes.
 *   PAPER128  the paper's symmetric reduction: one table T[257][256], k in
 *             [0, 256] (cos is even and 2pi-periodic), G read as F shifted
 *             by pi in delta-theta.  131,584 bytes (~128 KiB).
 *   QUARTER   also folds k about pi/2 (cos(pi - x) = -cos x, sign applied)
 *             and delta-theta about pi (cos^2 is even and pi-periodic):
 *             Q[129][129].  33,282 bytes.
 */
#ifndef VSH_TABLES_H
#define VSH_TABLES_H

#include "volshade/types.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum vsh_layout {
    VSH_LAYOUT_PAPER768 = 1,
    VSH_LAYOUT_PAPER128 = 2,
    VSH_LAYOUT_QUARTER = 3
} vsh_layout;
#define VSH_LAYOUT_FIRST VSH_LAYOUT_PAPER768
#define VSH_LAYOUT_LAST VSH_LAYOUT_QUARTER

#define VSH_PAPER768_ROWS 768u
#define VSH_PAPER768_COLS 256u
#define VSH_PAPER768_ENTRIES (2u * VSH_PAPER768_ROWS * VSH_PAPER768_COLS)
#define VSH_PAPER128_ROWS 257u
#define VSH_PAPER128_COLS 256u
#define VSH_PAPER128_ENTRIES (VSH_PAPER128_ROWS * VSH_PAPER128_COLS)
#define VSH_QUARTER_ROWS 129u
#define VSH_QUARTER_COLS 129u
#define VSH_QUARTER_ENTRIES (VSH_QUARTER_ROWS * VSH_QUARTER_COLS)

#define VSH_PAPER768_BYTES (VSH_PAPER768_ENTRIES * 2u) /* 786,432 */
#define VSH_PAPER128_BYTES (VSH_PAPER128_ENTRIES * 2u) /* 131,584 */
#define VSH_QUARTER_BYTES (VSH_QUARTER_ENTRIES * 2u)   /*  33,282 */

/* Bytes of a layout's tables (the VSH_*_BYTES above).  Errors: NULL, LAYOUT
 * (an unknown layout). */
vsh_status vsh_tables_size(vsh_layout layout, size_t *bytes);

/* "paper768", "paper128", "quarter"; NULL for an unknown layout. */
const char *vsh_layout_name(vsh_layout layout);

/* Fills buf (bytes >= vsh_tables_size(layout), 2-byte aligned) with the
 * layout's tables, integer-only.  Needs no other state; deterministic on every
 * target.  Errors: NULL (buf), LAYOUT (unknown layout), SIZE (bytes below
 * vsh_tables_size), ALIGN (buf not 2-byte aligned); nothing is written on an
 * error. */
vsh_status vsh_tables_build(vsh_layout layout, vsh_q14 *buf, size_t bytes);

/* One entry E(k, d) = round(2^14 cos(k pi/256) cos^2(d pi/256)), for any
 * integer k and d (both periodic).  Cannot fail. */
vsh_q14 vsh_table_entry(int32_t k, int32_t d);

/* cos(k pi / 512) in Q2.30 (2^30 = 1.0), integer-only, for any integer k.
 * Exactly even, 1024-periodic, and odd about k = 256 (cos(pi - x) = -cos x),
 * with cos(0) = 2^30 and cos(pi/2) = 0 exact.  Worst-case error against the
 * true cosine: stated and tested in tests/test_trig.c. */
int32_t vsh_cos_q30(int32_t k);

#ifdef __cplusplus
}
#endif

#endif /* VSH_TABLES_H */
