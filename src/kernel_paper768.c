/* kernel_paper768.c - table shading kernel over the paper's two unfolded tables F and G (786,432 bytes).
 *
 * in: packed voxels (voxel.h); tables: Q1.14 entries, |E| <= 2^14;
 * accumulator: F + G in int32 (cannot wrap: |F + G| <= 2^15), clamped to
 * [-2^14, 2^14]; out: RGBA8 words from the material table.  No
 * multiplication per voxel: VSH_MUL appears nowhere in the kernel.
 * vsh_kernel_paper768_ref is the reference loop (shade_word.h, table_index.h);
 * vsh_kernel_paper768 is the tuned loop (tuned_kernel.h, tuned_index.h) when
 * VSH_OPT_TUNED is 1, the reference loop again when it is 0: same bits.
 */
#include "volshade/shade.h"
#include "internal.h"
#include "shade_word.h"
#include "table_index.h"
#include "tuned_index.h"
#include "tuned_kernel.h"

#define PAPER768_REF_SETUP                    \
    const vsh_q14 *tables = s->tables;        \
    const uint32_t pl = s->light.phi;         \
    const uint32_t tl = s->light.theta;
#define PAPER768_REF_NL vshi_nl_paper768(tables, pl, tl, vsh_voxel_phi(w), vsh_voxel_theta(w))

VSHI_DEFINE_KERNEL(vsh_kernel_paper768_ref, PAPER768_REF_SETUP, PAPER768_REF_NL)

#if VSH_OPT_TUNED
#define PAPER768_LEVEL(w) vshi_tuned_level(vshi_tuned_nl_paper768(&bases, (w)), (w), two_sided)
#ifndef PAPER768_UNROLL
#define PAPER768_UNROLL 2 /* voxels per iteration of the tuned loop */
#endif
VSHI_DEFINE_TUNED_LOOP(paper768_tuned, PAPER768_UNROLL, const vshi_tuned_bases bases = vshi_tuned_bases_of(s);, PAPER768_LEVEL, vshi_tuned_word)
VSHI_DEFINE_TUNED_KERNEL(vsh_kernel_paper768, paper768_tuned)
#else
VSHI_DEFINE_KERNEL(vsh_kernel_paper768, PAPER768_REF_SETUP, PAPER768_REF_NL)
#endif
