/* kernel_paper128.c - table shading kernel over one table T[257][256], phi folded by evenness and
 * periodicity, G read as F shifted by pi in delta-theta (131,584 bytes).
 *
 * in: packed voxels (voxel.h); tables: Q1.14 entries, |E| <= 2^14;
 * accumulator: F + G in int32 (cannot wrap: |F + G| <= 2^15), clamped to
 * [-2^14, 2^14]; out: RGBA8 words from the material table.  No
 * multiplication per voxel: VSH_MUL appears nowhere in the kernel.
 * vsh_kernel_paper128_ref is the reference loop (shade_word.h, table_index.h);
 * vsh_kernel_paper128 is the tuned loop (tuned_kernel.h, tuned_index.h) when
 * VSH_OPT_TUNED is 1, the reference loop again when it is 0: same bits.
 */
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"
#include "table_index.h"
#include "tuned_index.h"
#include "tuned_kernel.h"

#define PAPER128_REF_SETUP                    \
    const vsh_q14 *tables = s->tables;        \
    const uint32_t pl = s->light.phi;         \
    const uint32_t tl = s->light.theta;
#define PAPER128_REF_NL vshi_nl_paper128(tables, pl, tl, vsh_voxel_phi(w), vsh_voxel_theta(w))

VSHI_DEFINE_KERNEL(vsh_kernel_paper128_ref, PAPER128_REF_SETUP, PAPER128_REF_NL)

#if VSH_OPT_TUNED
#define PAPER128_LEVEL(w) vshi_tuned_level(vshi_tuned_nl_paper128(&bases, (w)), (w), two_sided)
#ifndef PAPER128_UNROLL
#define PAPER128_UNROLL 2 /* voxels per iteration of the tuned loop */
#endif
VSHI_DEFINE_TUNED_LOOP(paper128_tuned, PAPER128_UNROLL, const vshi_tuned_bases bases = vshi_tuned_bases_of(s);, PAPER128_LEVEL, vshi_tuned_word)
VSHI_DEFINE_TUNED_KERNEL(vsh_kernel_paper128, paper128_tuned)
#else
VSHI_DEFINE_KERNEL(vsh_kernel_paper128, PAPER128_REF_SETUP, PAPER128_REF_NL)
#endif
